#version 450 core
// vitrail: the window geometry of core/window_geometry.h (RenderVertex, 36 bytes) through the camera of
// CameraModel::view_projection(). The C++ side inserts shader_defines() and shader_constants()
// (gpu/shader_defines.h) after the #version line (the vertex stage uses only the uniform location, but
// both stages of a variant get the same text). docs/rendering.md.

layout(location = 0) in vec3 a_position;  // world ENU metres                        (offset 0)
layout(location = 1) in vec2 a_uv;        // window-local (u, v) metres              (offset 12)
layout(location = 2) in vec3 a_cap;       // came joint: centre (u, v), radius; 0 = none (offset 20)
layout(location = 3) in int a_surface;    // pane index, -2 came, -1 enclosure (glVertexAttribIPointer, offset 32)

layout(location = VITRAIL_LOC_GLASS_VIEW_PROJECTION) uniform mat4 u_view_projection;

layout(location = 0) out vec3 v_world;
layout(location = 1) out vec2 v_uv;
layout(location = 2) flat out vec3 v_cap;
layout(location = 3) flat out int v_surface;
layout(location = 4) out vec3 v_edge;     // pane triangles: distances to the triangle's three edges (a_cap)

void main() {
  v_world = a_position;
  v_uv = a_uv;
  v_cap = a_cap;
  v_edge = a_cap;
  v_surface = a_surface;
  gl_Position = u_view_projection * vec4(a_position, 1.0);
}
