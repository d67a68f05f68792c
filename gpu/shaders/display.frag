#version 450 core
// Display pass, fragment stage: a rendered frame (RGBA32F radiance, gpu/gl.h Framebuffer) on screen,
// exposed and sRGB-encoded exactly as app/image_io's display_value() writes a PNG:
//   round(255 · srgb_encode(clamp(683 · rgb · 2^ev, 0, 1))), NaN and negatives 0,
// so the GUI's viewport shows the pixels `vitrail render --out x.png --exposure ev` writes (the unorm8
// conversion of the 8-bit window rounds to nearest, GL 4.5 §2.3.5.2). Texel (x, y) of the frame lands on
// window pixel u_origin + (x, y): both count rows bottom-up, so no flip.

layout(binding = 0) uniform sampler2D u_frame;
layout(location = 0) uniform ivec2 u_origin;  // the viewport's lower-left corner, window pixels
layout(location = 1) uniform float u_scale;   // 683 lm/W · 2^ev

layout(location = 0) out vec4 o_color;

float srgb_encode(float v) {
  return v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1.0 / 2.4) - 0.055;
}

float display(float radiance) {
  const float v = radiance * u_scale;
  // NaN fails every comparison: !(v > 0) catches it with the negatives.
  return !(v > 0.0) ? 0.0 : srgb_encode(min(v, 1.0));
}

void main() {
  const vec3 rgb = texelFetch(u_frame, ivec2(gl_FragCoord.xy) - u_origin, 0).rgb;
  o_color = vec4(display(rgb.r), display(rgb.g), display(rgb.b), 1.0);
}
