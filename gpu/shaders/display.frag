#version 450 core
// Display pass, fragment stage: a rendered frame (RGBA32F radiance, gpu/gl.h Framebuffer) on screen
// through core/tone_map.h's display transform, line for line in float, so the GUI's viewport shows the
// pixels `vitrail render --out x.png --exposure EV100` writes (within one 8-bit step: the unorm8
// conversion of the 8-bit window rounds to nearest, GL 4.5 §2.3.5.2). Its constants are not copied here:
// gpu/display.cpp inserts tone_map_shader_defines() (VITRAIL_TONE_WHITE, VITRAIL_LUMA) and
// false_color_shader_defines() (VITRAIL_FALSE_COLOR_MAX_BANDS) after #version, and shader_constants()
// (gpu/shader_defines.h: the uniform locations VITRAIL_LOC_DISPLAY_*).
// Texel (x, y) of the frame lands on window pixel u_origin + (x, y): both count rows bottom-up, no flip.

layout(binding = 0) uniform sampler2D u_frame;
layout(location = VITRAIL_LOC_DISPLAY_ORIGIN) uniform ivec2 u_origin;  // the viewport's lower-left corner, window pixels
layout(location = VITRAIL_LOC_DISPLAY_SCALE) uniform float u_scale;   // 683 lm/W / L_max: radiance → x of the curve
// False colour (core/false_color.h), when u_fc_bands > 0: band b = floor(u_fc_per_decade · (log10 Y −
// u_fc_log_min)) of the luminance Y = 683 lm/W · (VITRAIL_LUMA · radiance), coloured from u_fc_table,
// the CPU's 8-bit band colours; black below the scale, white above it.
layout(location = VITRAIL_LOC_DISPLAY_FC_BANDS) uniform int u_fc_bands;
layout(location = VITRAIL_LOC_DISPLAY_FC_LOG_MIN) uniform float u_fc_log_min;
layout(location = VITRAIL_LOC_DISPLAY_FC_PER_DECADE) uniform float u_fc_per_decade;
layout(location = VITRAIL_LOC_DISPLAY_FC_EFFICACY) uniform float u_fc_efficacy;  // 683 lm/W
#ifndef VITRAIL_FALSE_COLOR_MAX_BANDS
#define VITRAIL_FALSE_COLOR_MAX_BANDS 1  // compiled on its own (glslangValidator); gpu/display.cpp injects the size
#endif
layout(location = VITRAIL_LOC_DISPLAY_FC_TABLE) uniform vec3 u_fc_table[VITRAIL_FALSE_COLOR_MAX_BANDS];

// The eye's chromatic adaptation (core/chromatic_adaptation.h), before the tone curve, when u_adapted != 0.
layout(location = VITRAIL_LOC_DISPLAY_ADAPTED) uniform int u_adapted;
layout(location = VITRAIL_LOC_DISPLAY_ADAPT) uniform mat3 u_adapt;

layout(location = 0) out vec4 o_color;

float srgb_encode(float v) {
  v = clamp(v, 0.0, 1.0);
  return v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1.0 / 2.4) - 0.055;
}

#ifdef VITRAIL_TONE_WHITE
vec3 tone_map(vec3 c) {
  // NaN fails every comparison, so it becomes 0, as −inf does; +inf becomes 1e30.
  c = mix(vec3(0.0), clamp(c, vec3(-1e30), vec3(1e30)), greaterThan(c, vec3(-3.0e38)));
  const float y = dot(VITRAIL_LUMA, c);
  if (!(y > 0.0)) return vec3(0.0);
  const float lo = min(c.r, min(c.g, c.b));
  if (lo < 0.0) c = max(vec3(0.0), y + (y / (y - lo)) * (c - y));  // toward the grey of the same luminance
  const float m = max(c.r, max(c.g, c.b));
  const float w2 = VITRAIL_TONE_WHITE * VITRAIL_TONE_WHITE;
  return c * (m >= VITRAIL_TONE_WHITE ? 1.0 / m : (1.0 + m / w2) / (1.0 + m));
}
#else
// Only glslangValidator and the driver test compile the file on its own; drawn like this it is magenta.
vec3 tone_map(vec3 c) { return vec3(1.0, 0.0, 1.0); }
#endif

void main() {
  const vec3 rgb = texelFetch(u_frame, ivec2(gl_FragCoord.xy) - u_origin, 0).rgb;
  if (u_fc_bands > 0) {
#ifdef VITRAIL_LUMA
    const float y = u_fc_efficacy * dot(VITRAIL_LUMA, rgb);
#else
    const float y = 0.0;
#endif
    const float x = y > 0.0 ? u_fc_per_decade * (log2(y) * 0.30102999566 - u_fc_log_min) : -1.0;
    o_color = vec4(x < 0.0 ? vec3(0.0) : x >= float(u_fc_bands) ? vec3(1.0) : u_fc_table[clamp(int(floor(x)), 0, VITRAIL_FALSE_COLOR_MAX_BANDS - 1)], 1.0);
    return;
  }
  const vec3 d = tone_map((u_adapted != 0 ? u_adapt * rgb : rgb) * u_scale);
  o_color = vec4(srgb_encode(d.r), srgb_encode(d.g), srgb_encode(d.b), 1.0);
}
