#version 450 core
// Pass-through fragment stage: writes one flat value to each of the frame's three attachments, the
// layout every vitrail frame shader uses (gpu/gl.h, Framebuffer):
//   0: RGBA32F linear colour   1: R32I pane id (-1 = none)   2: R32F sunlit fraction

layout(location = VITRAIL_LOC_PASSTHROUGH_COLOR) uniform vec4 u_color;
layout(location = VITRAIL_LOC_PASSTHROUGH_PANE) uniform int u_pane;
layout(location = VITRAIL_LOC_PASSTHROUGH_SUNLIT) uniform float u_sunlit;

layout(location = 0) out vec4 o_color;
layout(location = 1) out int o_pane;
layout(location = 2) out float o_sunlit;

void main() {
  o_color = u_color;
  o_pane = u_pane;
  o_sunlit = u_sunlit;
}
