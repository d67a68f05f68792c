#version 450 core
// vitrail: the interior (core/interior_geometry.h InteriorVertex, 40 bytes) through the camera, with
// the sky light of every window carried per vertex: E_sky = Σ_w L_w Ω⊥(vertex, w), the window's
// transmitted sky radiance (per frame) times its projected solid angle (once per scene).
// docs/interior.md.

layout(location = 0) in vec3 a_position;     // world ENU metres                       (offset 0)
layout(location = 1) in vec3 a_normal;       // unit, toward the room                  (offset 12)
layout(location = 2) in vec3 a_reflectance;  // per X, Y, Z                            (offset 24)
layout(location = 3) in int a_surface;       // kStoneSurface or kFloorSurface          (offset 36)

invariant gl_Position;  // the same depth in the depth pre-pass and the shading pass

layout(location = VITRAIL_LOC_INTERIOR_VIEW_PROJECTION) uniform mat4 u_view_projection;
layout(location = VITRAIL_LOC_INTERIOR_WINDOW_COUNT) uniform int u_window_count;

// gpu/interior_pass.cpp WindowData, std140 (the same bytes as std430 here), 96 bytes per window, in a
// uniform block: llvmpipe reads uniform blocks far faster than storage buffers in the per-pixel loop.
#ifndef MAX_WINDOWS
#define MAX_WINDOWS 64  // gpu/interior_pass.cpp kMaxWindows
#endif

struct WindowData {
  vec4 center_came;  // xyz: centre (m); w: half came width (m)
  vec4 n_lox;        // xyz: outward normal; w: outline bounds lo.x (m)
  vec4 u_loy;        // xyz: u; w: lo.y
  vec4 v_hix;        // xyz: v; w: hi.x
  vec4 sky_hiy;      // xyz: transmitted sky radiance, XYZ W m-2 sr-1 (per frame); w: hi.y
  ivec4 atlas;       // x: first cell, y: width, z: height (cells); w: unused
};
layout(std140, binding = 0) uniform Windows { WindowData windows[MAX_WINDOWS]; };
layout(std430, binding = 2) readonly buffer SkyFactors { float sky_factor[]; };  // vertex-major, sr

layout(location = 0) out vec3 v_world;
layout(location = 1) out vec3 v_normal;
layout(location = 2) flat out vec3 v_reflectance;
layout(location = 3) flat out int v_surface;
layout(location = 4) out vec3 v_sky;  // XYZ irradiance, W m-2

void main() {
  v_world = a_position;
  v_normal = a_normal;
  v_reflectance = a_reflectance;
  v_surface = a_surface;
  vec3 sky = vec3(0.0);
  for (int w = 0; w < u_window_count; ++w) sky += windows[w].sky_hiy.xyz * sky_factor[gl_VertexID * u_window_count + w];
  v_sky = sky;
  gl_Position = u_view_projection * vec4(a_position, 1.0);
}
