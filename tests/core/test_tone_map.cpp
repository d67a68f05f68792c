// The display transform (core/tone_map.h): the curve's values, its 8-bit range, monotonicity, and the
// hue of every bundled glass kept from 1e-3 to 1e3 × the exposure's saturation luminance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "core/glass.h"
#include "core/spectrum.h"
#include "core/tone_map.h"
#include "tests/support/glass_colour.h"

namespace vitrail {
namespace {

// Reinhard et al. 2002 eq. 4 with W = 16, written out independently of tone_map.cpp.
double reinhard(double x) { return x * (1 + x / 256.0) / (1 + x); }

TEST(ToneCurve, IsExtendedReinhardWithWhiteSixteen) {
  EXPECT_EQ(tone_curve(0.0), 0.0);
  EXPECT_EQ(tone_curve(-1.0), 0.0);
  EXPECT_EQ(tone_curve(std::numeric_limits<double>::quiet_NaN()), 0.0);
  for (double x : {1e-9, 1e-4, 0.104, 0.5, 1.0, 2.0, 7.5, 15.9})
    EXPECT_NEAR(tone_curve(x), reinhard(x), 1e-15 * std::max(1.0, x)) << x;
  EXPECT_NEAR(tone_curve(1.0), 0.501953125, 1e-15);  // L_max: (1 + 1/256) / 2
  EXPECT_DOUBLE_EQ(tone_curve(16.0), 1.0);
  EXPECT_DOUBLE_EQ(tone_curve(1e9), 1.0);
  EXPECT_NEAR(tone_curve(1e-12) / 1e-12, 1.0, 1e-12);  // no toe: slope 1 at black
}

TEST(ToneCurve, IsStrictlyIncreasingUpToWhiteAndInvertible) {
  double previous = 0;
  for (int i = -600; i <= 120; ++i) {  // 1e-6 .. 1e1.2 in steps of 1/100 decade
    const double x = std::pow(10.0, i / 100.0), y = tone_curve(x);
    EXPECT_GT(y, previous) << x;
    EXPECT_NEAR(tone_curve_inverse(y), x, 1e-12 * x) << x;
    previous = y;
  }
  EXPECT_EQ(tone_curve_inverse(0.0), 0.0);
  EXPECT_EQ(tone_curve_inverse(1.0), kToneWhite);
}

// 8 bits: code 1 where sRGB's linear segment reaches half a step, 255 where the encoding reaches 254.5.
TEST(ToneCurve, KeepsFiveDecadesOfLuminanceIn8Bits) {
  const double y1 = 0.5 / 255 / 12.92, y255 = std::pow((254.5 / 255 + 0.055) / 1.055, 2.4);
  const double x1 = tone_curve_inverse(y1), x255 = tone_curve_inverse(y255);
  EXPECT_NEAR(x1, 1.518e-4, 1e-7);
  EXPECT_NEAR(x255, 15.40, 0.01);
  EXPECT_GE(std::log10(x255 / x1), 5.0);
  const auto grey = [](double x) { return display_rgb8({x, x, x}, 1.0)[1]; };
  EXPECT_EQ(grey(x1 * 0.999), 0);
  EXPECT_EQ(grey(x1 * 1.001), 1);
  EXPECT_EQ(grey(x255 * 0.999), 254);
  EXPECT_EQ(grey(x255 * 1.001), 255);
  EXPECT_EQ(grey(1.0), 188);   // the saturation luminance of a linear display
  EXPECT_EQ(grey(10.0), 249);  // a decade above it still has its own code
  // The exposure scales: twice the luminance at twice L_max is the same pixel.
  EXPECT_EQ(display_rgb8({3, 2, 1}, 4.0), display_rgb8({6, 4, 2}, 8.0));
}

TEST(ToneMap, NeutralStaysNeutralAndBadPixelsStayPutOrBlack) {
  const Rgb g = tone_map({2, 2, 2}, 1.0);
  EXPECT_DOUBLE_EQ(g.r, reinhard(2.0));
  EXPECT_DOUBLE_EQ(g.g, g.r);
  EXPECT_DOUBLE_EQ(g.b, g.r);
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(display_rgb8({nan, nan, nan}, 1.0), (std::array<std::uint8_t, 3>{0, 0, 0}));
  EXPECT_EQ(display_rgb8({-1, -1, -1}, 1.0), (std::array<std::uint8_t, 3>{0, 0, 0}));
  EXPECT_EQ(display_rgb8({0.5, -inf, 0.5}, 1.0), display_rgb8({0.5, 0, 0.5}, 1.0));
  EXPECT_EQ(display_rgb8({inf, 0, 0}, 1.0), (std::array<std::uint8_t, 3>{255, 0, 0}));
  EXPECT_EQ(display_rgb8({1e30, 1e30, 1e30}, 1.0), (std::array<std::uint8_t, 3>{255, 255, 255}));
}

TEST(ToneMap, OutOfGamutColourGoesTowardItsGreyNotToZero) {
  // Cobalt blue's linear sRGB has a negative red: it is desaturated at constant luminance, so no
  // channel is negative and the luminance of the (uncompressed) colour is kept.
  const Rgb c{-0.02, 0.05, 0.9};
  const double y = kLuma[0] * c.r + kLuma[1] * c.g + kLuma[2] * c.b;
  const Rgb d = tone_map(c, 1e6);  // x ~ 1e-6: the curve is the identity to 1e-6
  EXPECT_EQ(d.r, 0.0);  // the negative channel lands exactly on the gamut's boundary
  EXPECT_GT(d.g, 0);
  EXPECT_NEAR((kLuma[0] * d.r + kLuma[1] * d.g + kLuma[2] * d.b) * 1e6, y, 1e-6 * y);
  EXPECT_NEAR((d.b - d.g) / (d.b - d.r), (c.b - c.g) / (c.b - c.r), 1e-12);  // along the line to the grey
}

TEST(ToneMap, ShaderDefinesCarryTheConstants) {
  const std::string d = tone_map_shader_defines();
  EXPECT_NE(d.find("#define VITRAIL_TONE_WHITE 16.0\n"), std::string::npos) << d;
  EXPECT_NE(d.find("#define VITRAIL_LUMA vec3(0.2126, 0.7152, 0.0722)\n"), std::string::npos) << d;
  // The luminance weights are the Y row of the IEC 61966-2-1 matrix that linear_srgb_to_xyz uses.
  EXPECT_NEAR(linear_srgb_to_xyz({1, 0, 0}).y, kLuma[0], 1e-12);
  EXPECT_NEAR(linear_srgb_to_xyz({0, 1, 0}).y, kLuma[1], 1e-12);
  EXPECT_NEAR(linear_srgb_to_xyz({0, 0, 1}).y, kLuma[2], 1e-12);
}

// ------------------------------------------------------------------------------- the bundled glasses

double hue_deg(const Lab& c) { return std::atan2(c.b, c.a) * 180.0 / std::numbers::pi; }
double hue_difference(double a, double b) {
  const double d = std::abs(a - b);
  return std::min(d, 360 - d);
}

struct Shown {
  Lab display, reference;  // the displayed colour, and the glass's own chromaticity at its luminance
  double y = 0;            // displayed luminance (display white = 1)
};

// The glass's colour at luminance k · L_max through `display`, in Lab relative to the display's white.
template <class Display>
Shown shown(const Xyz& glass, double k, Display display) {
  const Rgb rgb = xyz_to_linear_srgb(glass);
  const double s = k / glass.y;
  const Xyz d = linear_srgb_to_xyz(display(Rgb{rgb.r * s, rgb.g * s, rgb.b * s}));
  const Xyz white = linear_srgb_to_xyz({1, 1, 1});
  const Xyz ref{glass.x * d.y / glass.y, d.y, glass.z * d.y / glass.y};
  return {xyz_to_lab(d, white), xyz_to_lab(ref, white), d.y};
}

struct Bound {
  const char* id;
  double hue_deg, de00;
};
// Measured by tests/bench/tone_report (docs/accuracy.md "Display"), rounded up. Inside the sRGB gamut
// the curve keeps the chromaticity exactly; cobalt blue, copper ruby and pot-metal amber have a negative
// linear sRGB channel (manganese purple a slightly negative green), so their displayed colour is the
// gamut-mapped one: the same at every luminance, off by these amounts from the glass's own.
constexpr Bound kBounds[] = {{"chromium-green", 0.05, 0.05}, {"clear-float", 0.05, 0.05},  {"cobalt-blue", 2.0, 2.5},
                             {"copper-ruby", 7.5, 7.5},      {"iron-green-antique", 0.05, 0.05}, {"manganese-purple", 0.1, 0.3},
                             {"pot-metal-amber", 0.1, 6.5},  {"silver-stain-yellow", 0.05, 0.05}};

TEST(ToneMap, KeepsTheHueOfEveryBundledGlassFromAThousandthToAThousandTimesWhite) {
  const auto tone = [](const Rgb& c) { return tone_map(c, 1.0); };
  const auto clamp = [](const Rgb& c) {  // the rule before issue 12: per channel, saturating at L_max
    return Rgb{std::clamp(c.r, 0.0, 1.0), std::clamp(c.g, 0.0, 1.0), std::clamp(c.b, 0.0, 1.0)};
  };
  ASSERT_EQ(bundled_glasses().size(), std::size(kBounds));
  for (const Bound& bound : kBounds) {
    const Xyz c = testing::d65_through(find_glass(bound.id));
    const bool hued = [&] {
      const Lab l = xyz_to_lab(c, linear_srgb_to_xyz({1, 1, 1}));
      return std::hypot(l.a, l.b) > 5;  // clear float and the pale antique have no hue worth keeping
    }();
    double worst_h = 0, worst_e = 0, old_h = 0, old_e = 0, previous_y = 0;
    const double max_channel = [&] {
      const Rgb rgb = xyz_to_linear_srgb(c);
      return std::max({rgb.r, rgb.g, rgb.b}) / c.y;  // x of the largest channel at k = 1
    }();
    for (int i = -12; i <= 12; ++i) {
      const double k = std::pow(10.0, i / 4.0);
      const Shown s = shown(c, k, tone), o = shown(c, k, clamp);
      if (hued) {
        worst_h = std::max(worst_h, hue_difference(hue_deg(s.display), hue_deg(s.reference)));
        old_h = std::max(old_h, hue_difference(hue_deg(o.display), hue_deg(o.reference)));
      }
      worst_e = std::max(worst_e, ciede2000(s.display, s.reference));
      old_e = std::max(old_e, ciede2000(o.display, o.reference));
      // Monotone in luminance: strictly while the largest channel is below the curve's white.
      if (k * max_channel < kToneWhite) {
        EXPECT_GT(s.y, previous_y) << bound.id << " at " << k << " × L_max";
      } else {
        EXPECT_GE(s.y, previous_y * (1 - 1e-12)) << bound.id << " at " << k << " × L_max";
      }
      previous_y = s.y;
    }
    EXPECT_LE(worst_h, bound.hue_deg) << bound.id;
    EXPECT_LE(worst_e, bound.de00) << bound.id;
    // The old per-channel clamp fails these bounds for every glass but copper ruby, whose old error
    // (its negative channels clamped, then red clipped alone) leaves the hue at equal luminance close.
    if (std::string(bound.id) != "copper-ruby") {
      EXPECT_TRUE(old_h > bound.hue_deg || old_e > bound.de00) << bound.id;
    }
  }
}

}  // namespace
}  // namespace vitrail
