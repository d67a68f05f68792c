#version 450 core
// vitrail: the interior's sun maps (gpu/interior_pass.h): opaque geometry seen from the sun through an
// orthographic projection, depth only. Location 0 is the position of either vertex format
// (InteriorVertex or the building's float3).
layout(location = 0) in vec3 a_position;  // world ENU metres
invariant gl_Position;  // the same depth in the depth pre-pass and the shading pass

layout(location = VITRAIL_LOC_SUNMAP_SUN_VIEW_PROJECTION) uniform mat4 u_sun_view_projection;

void main() { gl_Position = u_sun_view_projection * vec4(a_position, 1.0); }
