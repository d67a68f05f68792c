// Ashlar masonry (core/masonry.h, the CPU mirror of interior.frag's VITRAIL_MASONRY): the pattern
// keeps the material's area-mean reflectance, draws visible joints and blocks near, and fades to the
// mean far away. docs/interior.md "Masonry".
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "core/fidelity.h"
#include "core/masonry.h"

namespace vitrail::masonry {
namespace {

struct Stats {
  std::array<double, 3> mean{};
  double variance_y = 0, min_y = 1e30, max_y = 0;
};

// The factor sampled on an n × n grid (stratified, jittered by an irrational step) over a square of
// side `side` metres at (x0, y0), each sample with footprint f.
Stats sample(const Pattern& p, double x0, double y0, double side, int n, double f) {
  Stats s;
  double sum_y2 = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double ju = std::fmod((i * 7 + j * 13) * 0.6180339887, 1.0);
      const double jv = std::fmod((i * 11 + j * 5) * 0.7548776662, 1.0);
      const auto c = factor(p, x0 + side * (i + ju) / n, y0 + side * (j + jv) / n, f, f);
      for (int k = 0; k < 3; ++k) s.mean[k] += c[k];
      sum_y2 += c[1] * c[1];
      s.min_y = std::min(s.min_y, c[1]);
      s.max_y = std::max(s.max_y, c[1]);
    }
  const double count = static_cast<double>(n) * n;
  for (double& m : s.mean) m /= count;
  s.variance_y = sum_y2 / count - s.mean[1] * s.mean[1];
  return s;
}

TEST(Masonry, AreaMeanIsTheMaterialsReflectance) {
  // Near (1 mm footprint: sharp joints, full block variation) over 60 m × 60 m of each pattern: the
  // mean of the factor is 1 per channel to the sampling error of ~4 000 blocks (±8 % each: 0.2 %).
  for (const Pattern* p : {&kWall, &kFloor, &kVault}) {
    const Stats s = sample(*p, -23.4, 3.1, 60.0, 1200, 0.001);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(s.mean[k], 1.0, 0.003) << p->course_m << " channel " << k;
  }
}

TEST(Masonry, WithoutTheNormalisationTheMeanWouldBeLow) {
  // The normalisation is not a no-op: the joints' share times (1 − k) is what it restores.
  for (const Pattern* p : {&kWall, &kFloor, &kVault}) {
    const double s = stone_share(*p);
    EXPECT_GT(1.0 - s, 0.02);   // 10 mm joints on 0.35-1 m blocks: 2-5 % of the area
    EXPECT_LT(1.0 - s, 0.06);
    EXPECT_NEAR(stone_scale(*p) * (s + kMortarRatio * (1.0 - s)), 1.0, 1e-12);
    EXPECT_GT(stone_scale(*p), 1.005);
  }
}

TEST(Masonry, JointsAreExactlyTheirShareUnderAnyFootprint) {
  // The box-filtered pulse train integrates to the joint width per period for any footprint.
  for (double f : {0.0005, 0.004, 0.03, 0.2, 1.7}) {
    double sum = 0;
    constexpr int n = 200000;
    const double period = 0.65;
    for (int i = 0; i < n; ++i) sum += joint_coverage(-3.0 + 13.0 * period * (i + 0.5) / n, period, f);
    EXPECT_NEAR(sum / n, kJointM / period, 2e-4) << f;
  }
  EXPECT_NEAR(joint_coverage(0.0, 0.65, 0.0001), 1.0, 1e-9);   // on a joint
  EXPECT_NEAR(joint_coverage(0.2, 0.65, 0.0001), 0.0, 1e-9);   // inside a block
  EXPECT_NEAR(joint_coverage(0.0, 0.65, 0.02), 0.5, 1e-6);     // a footprint twice the joint
}

TEST(Masonry, NearTheJointsAndBlocksShow) {
  const Stats s = sample(kWall, 1.3, 0.7, 4.0, 400, 0.001);
  EXPECT_GT(std::sqrt(s.variance_y), 0.03);  // blocks ±8 % and joints
  // A joint pixel is the mortar: k of the stone (before the block's own ±8 %).
  const double joint = factor(kWall, 0.3, 0.0, 0.001, 0.001)[1];
  EXPECT_NEAR(joint, kMortarRatio * stone_scale(kWall), 1e-9);
  EXPECT_LT(s.min_y, 0.8);
  EXPECT_GT(s.max_y, 1.05);
  // The hue shift is there, and small: X/Y and Z/Y of a block differ by at most ±3 %.
  const auto c = factor(kWall, 0.2, 0.17, 0.001, 0.001);
  EXPECT_LE(std::abs(c[0] / c[1] - 1.0), kHueVariation + 1e-12);
  EXPECT_NEAR(c[0] / c[1] - 1.0, 1.0 - c[2] / c[1], 1e-12);
}

TEST(Masonry, FarAwayItFadesToTheMeanWithoutFlicker) {
  // A footprint of a whole course or more: every pixel is the mean, to the filter's exactness.
  for (const Pattern* p : {&kWall, &kFloor, &kVault}) {
    const Stats s = sample(*p, 5.0, -2.0, 40.0, 200, 3.0 * p->course_m);
    EXPECT_LT(s.max_y - s.min_y, 0.01) << p->course_m;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(s.mean[k], 1.0, 0.002);
  }
  // Between (a footprint of a tenth of a course): joints blurred, the mean still held.
  const Stats mid = sample(kWall, 5.0, -2.0, 40.0, 600, 0.035);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(mid.mean[k], 1.0, 0.003);
}

TEST(Masonry, OffInDraftOnOtherwise) {
  EXPECT_FALSE(Fidelity::preset_named("draft").masonry);
  EXPECT_TRUE(Fidelity::preset_named("balanced").masonry);
  EXPECT_TRUE(Fidelity::preset_named("reference").masonry);
  EXPECT_NE(Fidelity::preset_named("balanced").to_string().find("masonry=on"), std::string::npos);
}

}  // namespace
}  // namespace vitrail::masonry
