// core/glare.h: the eye's disability glare (CIE 146:2002, age-adjusted Stiles-Holladay) on a frame.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "core/glare.h"

using namespace vitrail;

namespace {

constexpr double kDeg = std::numbers::pi / 180;

struct Image {
  int w, h;
  std::vector<float> rgb;
  float& at(int x, int y, int c) { return rgb[(static_cast<std::size_t>(y) * w + x) * 3 + c]; }
};

Image black(int w, int h) { return {w, h, std::vector<float>(static_cast<std::size_t>(w) * h * 3, 0.0f)}; }

double sum(const Image& im, int c) {
  double s = 0;
  for (std::size_t i = c; i < im.rgb.size(); i += 3) s += im.rgb[i];
  return s;
}

}  // namespace

TEST(Glare, SpreadIsTheAgeAdjustedStilesHolladayEquation) {
  EXPECT_NEAR(glare_spread(1.0, 0.0), 10.0, 1e-12);
  EXPECT_NEAR(glare_spread(10.0, 70.0), 0.2, 1e-12);  // (1 + 1) 10 / 100
  EXPECT_NEAR(glare_spread(5.0, 25.0), 10 * (1 + std::pow(25.0 / 70, 4)) / 25, 1e-12);
  EXPECT_NEAR(pixel_pitch_deg(90, 2), 45.0, 1e-12);
  EXPECT_NEAR(pixel_pitch_deg(60, 720), std::atan(2 * std::tan(30 * kDeg) / 720) / kDeg, 1e-12);
}

TEST(Glare, ScattersTheEquationsShareOfTheLight) {
  // Octaves of equal share w = 2π c ln 2; six of them, 1° to 32°, hold the equation's 1°-30° and its
  // tails: 8.1 % of the light for a 25-year-old (∫ 10/θ² over 1°-30° alone is 6.6 %).
  const GlareKernel k = glare_kernel(0.1);
  ASSERT_EQ(k.octaves.size(), static_cast<std::size_t>(kGlareOctaves));
  const double c = 10 * (1 + std::pow(kGlareDefaultAge / 70, 4)) * kDeg * kDeg;
  EXPECT_NEAR(k.scattered, kGlareOctaves * 2 * std::numbers::pi * c * std::numbers::ln2, 1e-12);
  EXPECT_NEAR(k.scattered, 0.0809, 5e-4);
  for (const GlareOctave& o : k.octaves) {
    EXPECT_GE(o.sigma_px / std::ldexp(1.0, o.level), 1.0);     // a texel or more at its level
    EXPECT_LT(o.sigma_px / std::ldexp(1.0, o.level + 1), 1.0);  // the coarsest such level
  }
}

TEST(Glare, APointSourcesVeilFollowsTheEquationAndKeepsTheEnergy) {
  // One bright pixel in the middle of an 80° × 80° frame at 0.1° a pixel: the veil around it against
  // L_veil = 10 (1 + (A/70)⁴) E / θ², E = L ω the pixel's illuminance at the eye.
  const double pitch = 0.1;
  const int n = 801, mid = 400;
  Image im = black(n, n);
  const float source = 1e6f;
  for (int c = 0; c < 3; ++c) im.at(mid, mid, c) = source;
  const GlareKernel k = glare_kernel(pitch);
  apply_glare(im.rgb, n, n, k);
  const double e = source * std::pow(pitch * kDeg, 2);
  double worst = 0;
  for (double theta : {2.0, 3.0, 4.0, 6.0, 8.0, 11.0, 16.0}) {
    const int d = static_cast<int>(std::lround(theta / pitch));
    const int dd = static_cast<int>(std::lround(theta / pitch / std::sqrt(2.0)));
    for (auto [x, y] : {std::pair{mid + d, mid}, std::pair{mid, mid - d}, std::pair{mid + dd, mid + dd}}) {
      const double t = std::hypot(x - mid, y - mid) * pitch;
      const double ratio = im.at(x, y, 1) / (glare_spread(t) * e);
      worst = std::max(worst, std::abs(ratio - 1));
    }
  }
  EXPECT_LT(worst, 0.08) << "the octave sum's ripple, its sampling and its top end; measured 6.0 % (at 16°), 2°-11° 4.6 %";
  // The source keeps 1 − s of itself (and a little veil); the frame's sum is the source's, less the
  // Gaussians' share that falls outside the frame's ±40.05° (32°: 38 % of it, 0.5 % of the light).
  EXPECT_NEAR(im.at(mid, mid, 0) / source, 1 - k.scattered, 2e-3);
  double lost = 0;
  for (const GlareOctave& o : k.octaves) lost += o.weight * (1 - std::pow(std::erf((mid + 0.5) / (o.sigma_px * std::sqrt(2.0))), 2));
  EXPECT_GT(lost, 4e-3);
  EXPECT_NEAR(sum(im, 2) / source, 1.0 - lost, 1e-3);  // measured 5e-4
  // Past the equation's 30° the veil falls off faster than 1/θ².
  EXPECT_LT(im.at(mid + 390, mid, 1), glare_spread(39.0) * e);
}

TEST(Glare, IsLinearPerChannelAndLeavesBlackBlack) {
  Image im = black(200, 120);
  apply_glare(im.rgb, 200, 120, glare_kernel(0.08));
  EXPECT_EQ(sum(im, 0) + sum(im, 1) + sum(im, 2), 0.0);
  // A red window: its veil is red, and twice the window gives twice the veil.
  Image a = black(200, 120), b = black(200, 120);
  for (int y = 40; y < 80; ++y)
    for (int x = 90; x < 110; ++x) a.at(x, y, 0) = 100.0f, b.at(x, y, 0) = 200.0f;
  apply_glare(a.rgb, 200, 120, glare_kernel(0.08));
  apply_glare(b.rgb, 200, 120, glare_kernel(0.08));
  EXPECT_GT(a.at(20, 60, 0), 0.0f);
  EXPECT_EQ(a.at(20, 60, 1), 0.0f);
  EXPECT_EQ(a.at(20, 60, 2), 0.0f);
  EXPECT_NEAR(b.at(20, 60, 0), 2 * a.at(20, 60, 0), 1e-5 * b.at(20, 60, 0));
  // The stone beside the window gets more veil than the stone far from it.
  EXPECT_GT(a.at(80, 60, 0), 4 * a.at(10, 60, 0));
}

TEST(Glare, ANonFinitePixelSendsNoVeilAndANegativeOneNone) {
  Image im = black(64, 64);
  im.at(10, 10, 0) = std::numeric_limits<float>::quiet_NaN();
  im.at(50, 50, 1) = std::numeric_limits<float>::infinity();
  im.at(30, 30, 2) = -5.0f;
  apply_glare(im.rgb, 64, 64, glare_kernel(1.0));
  EXPECT_TRUE(std::isnan(im.at(10, 10, 0)));
  EXPECT_TRUE(std::isinf(im.at(50, 50, 1)));
  EXPECT_NEAR(im.at(30, 30, 2), -5.0f * (1 - glare_kernel(1.0).scattered), 1e-5);
  EXPECT_EQ(im.at(20, 20, 0) + im.at(20, 20, 1) + im.at(20, 20, 2), 0.0f);
}
