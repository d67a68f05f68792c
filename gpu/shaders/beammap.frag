#version 450 core
// vitrail: the beam map (beammap.vert): the pane's beam where the building's sun map shows nothing
// nearer the sun than the glass, with the slope-scaled bias of interior.frag's crossing test.
layout(std430, binding = 3) readonly buffer Beams { vec4 beam[]; };  // per pane, XYZ W m-2

layout(location = VITRAIL_LOC_BEAMMAP_SUN) uniform vec3 u_sun;
layout(location = VITRAIL_LOC_BEAMMAP_SUN_MATRIX) uniform mat4 u_sun_matrix;  // world -> sun map texture coordinates and depth
layout(location = VITRAIL_LOC_BEAMMAP_TEXEL_M) uniform float u_texel_m;
layout(location = VITRAIL_LOC_BEAMMAP_DEPTH_M) uniform float u_depth_m;
layout(binding = 1) uniform sampler2DShadow u_building_depth;

layout(location = 0) in vec3 v_world;
layout(location = 1) flat in vec3 v_normal;
layout(location = 2) flat in int v_pane;

layout(location = 0) out vec4 o_beam;

void main() {
  float dn = dot(u_sun, v_normal);
  if (dn <= 0.0) {
    o_beam = vec4(0.0);
    return;
  }
  float tan_w = min(sqrt(max(0.0, 1.0 - dn * dn)) / dn, 20.0);
  vec4 s = u_sun_matrix * vec4(v_world, 1.0);
  float lit = texture(u_building_depth, vec3(s.xy, s.z - (u_texel_m * (1.5 + 2.0 * tan_w) + 0.05) / u_depth_m));
  o_beam = vec4(beam[v_pane].xyz * lit, 1.0);
}
