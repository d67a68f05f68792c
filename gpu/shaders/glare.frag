#version 450 core
// The eye's disability glare (core/glare.h, gpu/glare_pass.h): core/glare.cpp's arithmetic in float,
// pass by pass, so the GUI's viewport shows the glare `vitrail render` writes into its PNG.
//   mode 0 (VITRAIL_GLARE_MODE, one program each): the pyramid's next level, the separable [1 3 3 1]/8 of the 4 × 4 texels about its centre;
//   mode 1: one pass of a level's Gaussian blur, along u_axis, u_radius taps each side;
//   mode 2: one step of the sum, coarse to fine: the coarser level's sum brought up by bilinear
//   interpolation, plus the octaves blurred at this level times their weights; at level 0 (u_final)
//   it is the veil, and the frame's finite channels keep (1 − s) of themselves and gain it.
// Positions are the CPU's: y counts rows down from the top, so a level of height H keeps its rows in GL
// row H − 1 − y; texels outside a level are black. Drawn with display.vert's one triangle.

layout(binding = 0) uniform sampler2D u_src;  // the level sampled (mode 0, 1), the coarser sum (mode 2)
layout(binding = 1) uniform sampler2D u_blurred[VITRAIL_GLARE_OCTAVES];  // mode 2: the octaves blurred at this level
layout(binding = 7) uniform sampler2D u_frame;  // mode 2 at level 0: the frame
#ifndef VITRAIL_GLARE_MODE
#define VITRAIL_GLARE_MODE 0  // gpu/glare_pass.cpp compiles one program per mode
#endif
layout(location = VITRAIL_LOC_GLARE_SRC_SIZE) uniform ivec2 u_src_size;
layout(location = VITRAIL_LOC_GLARE_DST_HEIGHT) uniform int u_dst_height;
layout(location = VITRAIL_LOC_GLARE_AXIS) uniform int u_axis;
layout(location = VITRAIL_LOC_GLARE_RADIUS) uniform int u_radius;
layout(location = VITRAIL_LOC_GLARE_KEEP) uniform float u_keep;
layout(location = VITRAIL_LOC_GLARE_OCTAVES) uniform int u_octaves;
layout(location = VITRAIL_LOC_GLARE_TAPS) uniform float u_taps[2 * VITRAIL_GLARE_MAX_RADIUS + 1];
layout(location = VITRAIL_LOC_GLARE_WEIGHT) uniform float u_weight[VITRAIL_GLARE_OCTAVES];
layout(location = VITRAIL_LOC_GLARE_COARSER) uniform int u_coarser;  // mode 2: 1 when there is a coarser sum
layout(location = VITRAIL_LOC_GLARE_FINAL) uniform int u_final;      // mode 2: 1 at level 0

layout(location = 0) out vec4 o_color;

// A texel of the sampled level at the CPU's (x, y): 0 outside, and 0 for what sends no veil (negative,
// NaN and infinite channels: NaN fails every comparison).
vec3 src_at(int x, int y) {
  if (x < 0 || y < 0 || x >= u_src_size.x || y >= u_src_size.y) return vec3(0.0);
  const vec3 v = texelFetch(u_src, ivec2(x, u_src_size.y - 1 - y), 0).rgb;
  vec3 r;
  for (int c = 0; c < 3; ++c) r[c] = v[c] > 0.0 && v[c] < 3.0e38 ? v[c] : 0.0;
  return r;
}

void main() {
  const int x = int(gl_FragCoord.x), y = u_dst_height - 1 - int(gl_FragCoord.y);
#if VITRAIL_GLARE_MODE == 0
  {
    const float w[4] = float[4](0.125, 0.375, 0.375, 0.125);
    vec3 s = vec3(0.0);
    for (int j = 0; j < 4; ++j) {
      vec3 row = vec3(0.0);
      for (int i = 0; i < 4; ++i) row += w[i] * src_at(2 * x - 1 + i, 2 * y - 1 + j);
      s += w[j] * row;
    }
    o_color = vec4(s, 1.0);
  }
#elif VITRAIL_GLARE_MODE == 1
  {
    vec3 s = vec3(0.0);
    for (int i = -u_radius; i <= u_radius; ++i)
      s += u_taps[i + u_radius] * (u_axis == 0 ? src_at(x + i, y) : src_at(x, y + i));
    o_color = vec4(s, 1.0);
  }
#else
  {
    vec3 v = vec3(0.0);
    if (u_coarser != 0) {
      const float fy = (float(y) + 0.5) * 0.5 - 0.5, fx = (float(x) + 0.5) * 0.5 - 0.5;
      const int y0 = int(floor(fy)), x0 = int(floor(fx));
      const float ty = fy - float(y0), tx = fx - float(x0);
      const vec3 v00 = src_at(x0, y0), v10 = src_at(x0 + 1, y0), v01 = src_at(x0, y0 + 1), v11 = src_at(x0 + 1, y0 + 1);
      const vec3 a = v00 + tx * (v10 - v00), b = v01 + tx * (v11 - v01);
      v = a + ty * (b - a);
    }
    // The octaves blurred here have this level's size: their texel is this fragment's.
    for (int k = 0; k < u_octaves; ++k) v += u_weight[k] * texelFetch(u_blurred[k], ivec2(gl_FragCoord.xy), 0).rgb;
    if (u_final != 0) {
      const vec3 f = texelFetch(u_frame, ivec2(gl_FragCoord.xy), 0).rgb;
      // A finite channel keeps 1 − s of itself and gains the veil; a non-finite one is left as it is.
      v = mix(f, u_keep * f + v, lessThan(abs(f), vec3(3.0e38)));
    }
    o_color = vec4(v, 1.0);
  }
#endif
}
