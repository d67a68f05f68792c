#version 450 core
// vitrail: the beam map of the light shafts (gpu/interior_pass.h): every pane seen from the sun
// through the sun maps' orthographic projection, holding the irradiance its beam carries into the
// room (XYZ, W m-2) where the building outside does not shade it.
invariant gl_Position;

layout(location = 0) in vec3 a_position;  // world ENU metres
layout(location = 1) in vec3 a_normal;    // the window's outward normal
layout(location = 2) in int a_pane;       // index into Scene::panes

layout(location = VITRAIL_LOC_BEAMMAP_SUN_VIEW_PROJECTION) uniform mat4 u_sun_view_projection;

layout(location = 0) out vec3 v_world;
layout(location = 1) flat out vec3 v_normal;
layout(location = 2) flat out int v_pane;

void main() {
  v_world = a_position;
  v_normal = a_normal;
  v_pane = a_pane;
  gl_Position = u_sun_view_projection * vec4(a_position, 1.0);
}
