// vitrail: the procedural value noise of the antique-glass detail, bit for bit the integer hashing of
// core/pane_lighting.cpp (noise_hash, value_noise): lowbias32 (C. Wellons), lattice values k * 2^-23 - 1
// (exact in float), quintic fade. No #version line: the C++ side inserts this file after the #version
// line and the feature #defines of glass.frag (docs/rendering.md, "Shader sources").

// The ripple octave is VITRAIL_RIPPLE_OCTAVE (core kRippleOctave, gpu/shader_defines.h).

uint noise_hash(uint x) {
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}

float noise_lattice(ivec2 i, uint seed) {
  // int -> uint keeps the bit pattern, as static_cast<std::uint32_t> does in C++.
  uint h = noise_hash(uint(i.x) ^ noise_hash(uint(i.y) ^ noise_hash(seed)));
  return float(h >> 8u) * (1.0 / 8388608.0) - 1.0;
}

float value_noise(vec2 p, uint seed) {
  vec2 f = floor(p);
  vec2 t = p - f;
  vec2 w = t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
  ivec2 i = ivec2(f);
  float a = noise_lattice(i, seed);
  float b = noise_lattice(i + ivec2(1, 0), seed);
  float c = noise_lattice(i + ivec2(0, 1), seed);
  float d = noise_lattice(i + ivec2(1, 1), seed);
  float lo = a + (b - a) * w.x;
  float hi = c + (d - c) * w.x;
  return lo + (hi - lo) * w.y;
}
