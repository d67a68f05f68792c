// Ashlar masonry on the GPU (interior.frag VITRAIL_MASONRY, core/masonry.h): the same frame with
// masonry on and off, whose ratio on the stone is the pattern's factor alone (the light is the same):
// its mean over a wall is 1 (the area-mean reflectance is the material's), near it varies (joints and
// blocks show), far away (a pixel over a course) every pixel is the mean. docs/interior.md "Masonry".
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "core/frame.h"
#include "core/interior_geometry.h"
#include "core/masonry.h"
#include "gpu/context.h"
#include "gpu/renderer.h"
#include "tests/support/fixed_sun.h"

namespace vitrail::gpu {
namespace {

const std::filesystem::path kScenes = std::filesystem::path(VITRAIL_TESTS_DIR) / "scenes";

class MasonryGpu : public ::testing::Test {
protected:
  static void SetUpTestSuite() { context_ = std::make_unique<GlContext>(GlContext::headless()); }
  static void TearDownTestSuite() { context_.reset(); }
  void SetUp() override { context_->make_current(); }
  static inline std::unique_ptr<GlContext> context_;
};

struct Ratio {
  double mean = 0, sd = 0, min = 1e30, max = 0;
  int count = 0;
};

// The ratio on/off of luminance over the pixels of one surface kind.
Ratio ratio(const RenderedFrame& on, const RenderedFrame& off, std::int32_t surface) {
  Ratio r;
  double sum = 0, sum2 = 0;
  for (std::size_t k = 0; k < on.luminance.size(); ++k) {
    if (off.surface[k] != surface || on.surface[k] != surface || off.luminance[k] <= 1e-6f) continue;
    const double q = on.luminance[k] / off.luminance[k];
    sum += q;
    sum2 += q * q;
    r.min = std::min(r.min, q);
    r.max = std::max(r.max, q);
    ++r.count;
  }
  r.mean = sum / r.count;
  r.sd = std::sqrt(std::max(0.0, sum2 / r.count - r.mean * r.mean));
  std::printf("surface %d: %d pixels, on/off mean %.5f sd %.4f min %.4f max %.4f\n", surface, r.count, r.mean, r.sd,
              r.min, r.max);
  return r;
}

struct Pair {
  RenderedFrame on, off;
};

Pair render_both(const Camera& camera, int w, int h) {
  Scene on = load_scene(kScenes / "box_room.toml");
  Scene off = on;
  on.fidelity.masonry = true;
  off.fidelity.masonry = false;
  const FramePipeline pipeline(on);
  const Frame frame = pipeline.at(test::sun_at(180, 30));
  Renderer a(on, pipeline.features(), w, h), b(off, pipeline.features(), w, h);
  a.set_camera(camera);
  b.set_camera(camera);
  return {a.render(frame.lighting), b.render(frame.lighting)};
}

// From the west wall's side of the room, looking east at the east wall (x = 5, 10 m × 5 m).
const Camera kEastWall{{-4.5, 0, 2.5}, {5, 0, 2.5}, 60};

TEST_F(MasonryGpu, NearTheWallShowsJointsAndBlocksAndKeepsTheMean) {
  const Pair p = render_both(kEastWall, 480, 360);  // 2.3 cm per pixel on the east wall
  const Ratio stone = ratio(p.on, p.off, kStoneSurface);
  ASSERT_GT(stone.count, 20000);
  EXPECT_NEAR(stone.mean, 1.0, 0.004);  // without the normalisation: 0.989
  EXPECT_GT(stone.sd, 0.03);  // blocks ±8 %, darker joints
  EXPECT_LT(stone.min, 0.93);  // a joint pixel: mortar is 0.75 of the stone
  EXPECT_GT(stone.max, 1.04);
  const Ratio floor = ratio(p.on, p.off, kFloorSurface);
  ASSERT_GT(floor.count, 1000);
  EXPECT_NEAR(floor.mean, 1.0, 0.006);  // without: 0.993 (fewer, larger stones: a wider sampling error)
  EXPECT_GT(floor.sd, 0.02);
}

TEST_F(MasonryGpu, FarAwayEveryPixelIsTheMean) {
  const Pair p = render_both(kEastWall, 24, 18);  // 46 cm per pixel: more than a course
  const Ratio stone = ratio(p.on, p.off, kStoneSurface);
  ASSERT_GT(stone.count, 100);
  EXPECT_NEAR(stone.mean, 1.0, 0.003);
  EXPECT_LT(stone.max - stone.min, 0.02);  // no flicker: joints and blocks filtered to their mean
}

}  // namespace
}  // namespace vitrail::gpu
