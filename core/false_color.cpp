#include "core/false_color.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/exposure.h"
#include "core/text.h"
#include "core/tone_map.h"

namespace vitrail {

double FalseColorScale::min_cd_m2() const { return max_cd_m2 * std::pow(10.0, -decades); }

int FalseColorScale::band(double y) const {
  if (!(y > 0)) return -1;
  const double x = bands_per_decade * (std::log10(y) - std::log10(max_cd_m2) + decades);
  if (!(x >= 0)) return -1;
  if (x >= bands()) return bands();
  return static_cast<int>(std::floor(x));
}

double FalseColorScale::band_floor(int b) const {
  return max_cd_m2 * std::pow(10.0, static_cast<double>(b) / bands_per_decade - decades);
}

FalseColorScale false_color_scale_for_ev100(double ev100) {
  FalseColorScale s;
  const double top = saturation_luminance(ev100) * kToneWhite;
  s.max_cd_m2 = std::pow(10.0, std::ceil(std::log10(top) - 1e-9));
  return s;
}

FalseColorScale parse_false_color_range(std::string_view text) {
  const std::string shown = "--false-color-range '" + clip_for_message(text) + "'";
  const auto comma = text.find(',');
  const auto lo = comma == std::string_view::npos ? std::nullopt : parse_double(text.substr(0, comma));
  const auto hi = comma == std::string_view::npos ? std::nullopt : parse_double(text.substr(comma + 1));
  if (!lo || !hi) throw InputError(shown + ": expected MIN,MAX in cd/m2, e.g. 1,100000");
  if (!(*lo > 0) || !(*hi > *lo)) throw InputError(shown + ": expected 0 < MIN < MAX");
  const double decades = std::log10(*hi / *lo);
  const double whole = std::round(decades);
  if (std::abs(decades - whole) > 0.01 * std::max(1.0, whole) || whole < 1 || whole > 12)
    throw InputError(shown + ": MIN and MAX must be 1 to 12 whole decades apart (" + fixed(decades, 2) + " given)");
  FalseColorScale s;
  s.max_cd_m2 = *hi;
  s.decades = static_cast<int>(whole);
  s.bands_per_decade = s.decades <= 3 ? 4 : s.decades <= 6 ? 2 : 1;
  return s;
}

std::array<std::uint8_t, 3> turbo_rgb8(double t) {
  // R. Du's degree-5 fit of Turbo (Copyright 2019 Google LLC, Apache-2.0), gamma-encoded sRGB.
  static constexpr double kR[6] = {0.13572138, 4.61539260, -42.66032258, 132.13108234, -152.94239396, 59.28637943};
  static constexpr double kG[6] = {0.09140261, 2.19418839, 4.84296658, -14.18503333, 4.27729857, 2.82956604};
  static constexpr double kB[6] = {0.10667330, 12.64194608, -60.58204836, 110.36276771, -89.90310912, 27.34824973};
  const double x = std::clamp(std::isnan(t) ? 0.0 : t, 0.0, 1.0);
  const auto poly = [x](const double* c) {
    double v = 0;
    for (int i = 5; i >= 0; --i) v = v * x + c[i];
    return static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(v, 0.0, 1.0)));
  };
  return {poly(kR), poly(kG), poly(kB)};
}

std::array<std::uint8_t, 3> false_color_band_rgb8(int b, const FalseColorScale& s) {
  if (b < 0) return {0, 0, 0};
  if (b >= s.bands()) return {255, 255, 255};
  return turbo_rgb8((b + 0.5) / s.bands());
}

std::array<std::uint8_t, 3> false_color_rgb8(double y, const FalseColorScale& s) {
  return false_color_band_rgb8(s.band(y), s);
}

std::string false_color_shader_defines() {
  return "#define VITRAIL_FALSE_COLOR_MAX_BANDS " + std::to_string(kMaxFalseColorBands) + "\n";
}

}  // namespace vitrail
