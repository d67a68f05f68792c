#include "core/tone_map.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace vitrail {

namespace {

constexpr double kHuge = 1e30;

// NaN and −inf → 0, +inf → 1e30, so one bad pixel stays one pixel; the GLSL has the same comparison
// (NaN fails it) because GLSL's isnan() may be compiled away.
double finite(double v) { return v > -3.0e38 ? std::clamp(v, -kHuge, kHuge) : 0.0; }

// f(x)/x, the factor the colour is scaled by: written without the division so that it stays exact for
// the smallest x (f(x)/x → 1).
double curve_ratio(double m) {
  constexpr double w2 = kToneWhite * kToneWhite;
  return m >= kToneWhite ? 1.0 / m : (1.0 + m / w2) / (1.0 + m);
}

}  // namespace

double tone_curve(double x) {
  if (!(x > 0)) return 0.0;
  return x >= kToneWhite ? 1.0 : x * curve_ratio(x);
}

double tone_curve_inverse(double y) {
  if (!(y > 0)) return 0.0;
  if (y >= 1) return kToneWhite;
  constexpr double w2 = kToneWhite * kToneWhite;
  // The positive root of x²/W² + (1 − y) x − y = 0, as 2y / (…) so that it keeps its digits for small y.
  const double b = 1.0 - y;
  return 2.0 * y / (b + std::sqrt(b * b + 4.0 * y / w2));
}

Rgb tone_map(const Rgb& photometric, double l_max) {
  const double s = 1.0 / l_max;
  double c[3] = {finite(photometric.r) * s, finite(photometric.g) * s, finite(photometric.b) * s};
  const double y = kLuma[0] * c[0] + kLuma[1] * c[1] + kLuma[2] * c[2];
  if (!(y > 0)) return {};
  const double lo = std::min({c[0], c[1], c[2]});
  if (lo < 0) {
    const double t = y / (y - lo);  // in (0, 1): y > 0 > lo
    for (double& v : c) v = std::max(0.0, y + t * (v - y));
  }
  const double m = std::max({c[0], c[1], c[2]});
  const double k = curve_ratio(m);
  return {c[0] * k, c[1] * k, c[2] * k};
}

std::array<std::uint8_t, 3> display_rgb8(const Rgb& photometric, double l_max) {
  const Rgb d = tone_map(photometric, l_max);
  const auto code = [](double v) { return static_cast<std::uint8_t>(std::lround(255.0 * srgb_encode(v))); };
  return {code(d.r), code(d.g), code(d.b)};
}

std::string tone_map_shader_defines() {
  // %.9g: 9 significant digits round-trip any float; the ".0" guard keeps an integral value a float literal.
  const auto literal = [](double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    std::string s = buf;
    if (s.find_first_of(".e") == std::string::npos) s += ".0";
    return s;
  };
  return "#define VITRAIL_TONE_WHITE " + literal(kToneWhite) + "\n#define VITRAIL_LUMA vec3(" + literal(kLuma[0]) +
         ", " + literal(kLuma[1]) + ", " + literal(kLuma[2]) + ")\n";
}

}  // namespace vitrail
