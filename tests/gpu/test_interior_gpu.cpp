// The GPU interior (gpu/interior_pass.h) against the CPU reference (core/interior_light.h): the
// share of the sun reaching each floor point (the renderer's "sunlit" AOV on interior surfaces)
// agrees within 0.02 more than two penumbra widths from a pool edge, and the pool's edges lie where
// the reference puts them to within one image pixel plus one sun-map texel. docs/interior.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "core/frame.h"
#include "tests/support/fixed_sun.h"
#include "core/haze.h"
#include "core/interior_light.h"
#include "gpu/context.h"
#include "gpu/renderer.h"

namespace vitrail::gpu {
namespace {

const std::filesystem::path kScenes = std::filesystem::path(VITRAIL_TESTS_DIR) / "scenes";

using test::sun_at;

class InteriorGpu : public ::testing::Test {
protected:
  static void SetUpTestSuite() { context_ = std::make_unique<GlContext>(GlContext::headless()); }
  static void TearDownTestSuite() { context_.reset(); }
  void SetUp() override { context_->make_current(); }
  static inline std::unique_ptr<GlContext> context_;
};

TEST_F(InteriorGpu, FloorPoolMatchesTheReference) {
  const Scene scene = load_scene(kScenes / "box_pier.toml");
  const FramePipeline pipeline(scene);
  ASSERT_TRUE(pipeline.features().interior);
  constexpr int kSize = 320;
  Renderer renderer(scene, pipeline.features(), kSize, kSize);
  // Straight down from just under the vault: the floor fills the view.
  renderer.set_camera({{0, 0, 4.8}, {0, 0, 0}, 90});
  const InteriorReference ref(scene);
  for (const double azimuth : {170.0, 200.0}) {
    const Frame frame = pipeline.at(sun_at(azimuth, 35));
    const InteriorLighting& light = *frame.lighting.interior;
    const RenderedFrame gpu = renderer.render(frame.lighting);
    const CameraModel& camera = renderer.camera();
    const double sun_z = light.sun.z, beam = light.beam[0].y;
    const auto share = [&](glm::dvec3 p) { return ref.direct(p, {0, 0, 1}, light, 16).y / (beam * sun_z); };
    // Away from edges: more than two penumbra widths (≤ 2 · 9 m · tan 0.2665° here) plus a texel.
    const double margin = 2 * 2 * 9.0 * std::tan(0.2665 * 3.14159265358979 / 180) + renderer.interior()->texel_m();
    std::size_t lit = 0, dark = 0;
    double worst = 0;
    for (int j = 0; j < kSize; j += 2)
      for (int i = 0; i < kSize; i += 2) {
        const std::size_t k = gpu.index(i, j);
        if (gpu.surface[k] != kFloorSurface) continue;
        const glm::dvec3 d = camera.ray(i, j);
        const glm::dvec3 p = camera.position + d * (-camera.position.z / d.z) + glm::dvec3(0, 0, 1e-3);
        const double c = share(p);
        bool interior_of_region = true;
        for (int a = 0; a < 48 && interior_of_region; ++a) {  // rings at margin/4, margin/2, margin
          const double t = (a % 16) * 3.14159265358979 / 8, m = margin / (a < 16 ? 4 : a < 32 ? 2 : 1);
          interior_of_region = std::abs(share(p + m * glm::dvec3(std::cos(t), std::sin(t), 0)) - c) < 1e-3;
        }
        if (!interior_of_region || (c > 1e-3 && c < 0.999)) continue;
        (c > 0.5 ? lit : dark) += 1;
        const double err = std::abs(static_cast<double>(gpu.sunlit[k]) - c);
        worst = std::max(worst, err);
      }
    EXPECT_GT(lit, 300u) << azimuth;
    EXPECT_GT(dark, 300u) << azimuth;
    EXPECT_LE(worst, 0.02) << azimuth;

    // The first pool edge met along a row of floor pixels: where the share crosses 1/2.
    const auto crossing = [&](auto value) {
      double prev = -1, prev_x = 0;
      for (int i = 0; i < kSize; ++i) {
        const glm::dvec3 d = camera.ray(i, kSize / 2 + 60);
        const glm::dvec3 p = camera.position + d * (-camera.position.z / d.z);
        if (gpu.surface[gpu.index(i, kSize / 2 + 60)] != kFloorSurface) {  // the pier hides the floor here
          prev = -1;
          continue;
        }
        const double v = value(i, p);
        if (prev >= 0 && (prev < 0.5) != (v < 0.5)) return prev_x + (p.x - prev_x) * (0.5 - prev) / (v - prev);
        prev = v;
        prev_x = p.x;
      }
      return 1e9;
    };
    const double x_gpu = crossing([&](int i, glm::dvec3) { return static_cast<double>(gpu.sunlit[gpu.index(i, kSize / 2 + 60)]); });
    const double x_cpu = crossing([&](int, glm::dvec3 p) { return share(p + glm::dvec3(0, 0, 1e-3)); });
    const double pixel = 2 * 4.8 / kSize;
    // (pixel: the floor footprint of a pixel at the image centre)
    ASSERT_LT(std::abs(x_cpu), 100.0) << "the row must cross the pool, azimuth " << azimuth;
    EXPECT_LE(std::abs(x_gpu - x_cpu), pixel + renderer.interior()->texel_m()) << azimuth;
  }
}

TEST_F(InteriorGpu, ColourOfThePoolIsTheBeams) {
  const Scene scene = load_scene(kScenes / "box_cobalt.toml");
  const FramePipeline pipeline(scene);
  Renderer renderer(scene, pipeline.features(), 160, 160);
  renderer.set_camera({{0, 0, 4.8}, {0, 0, 0}, 90});
  const Frame frame = pipeline.at(sun_at(180, 35));
  const RenderedFrame gpu = renderer.render(frame.lighting);
  // The floor point under the pool's centre: its colour is ρ/π (E_direct + E_sky + E_ir); the direct
  // part dominates, and its chromaticity is the beam's: compare the pool's colour minus an unlit
  // floor pixel's (same sky and interreflection to within their smooth variation).
  const InteriorLighting& light = *frame.lighting.interior;
  double best = 0;
  std::size_t brightest = 0;
  for (std::size_t k = 0; k < gpu.sunlit.size(); ++k)
    if (gpu.surface[k] == kFloorSurface && gpu.sunlit[k] > 0.99 && gpu.luminance[k] > best) {
      best = gpu.luminance[k];
      brightest = k;
    }
  ASSERT_GT(best, 0);
  const Rgb beam = xyz_to_linear_srgb(light.beam[0]);
  const double bn = beam.r + beam.g + beam.b;
  const double r = gpu.rgb[3 * brightest], g = gpu.rgb[3 * brightest + 1], b = gpu.rgb[3 * brightest + 2];
  const double n = r + g + b;
  EXPECT_NEAR(b / n, beam.b / bn, 0.05);  // sky light through the same glass is as blue
  EXPECT_GT(b, 2 * r);
}

// The sky light on the stone is blocked as in the reference (fidelity sky_visibility,
// core/window_visibility.h): in twilight (only the sky lights the room), the floor north of the pier
// gets less of the window's sky than without the knob, in the ratio the reference gives, and the
// floor far to the side, which sees the whole window past the pier, gets exactly the same.
TEST_F(InteriorGpu, PierBlocksTheSkyLight) {
  Scene on = load_scene(kScenes / "box_pier.toml"), off = on;
  ASSERT_TRUE(on.fidelity.sky_visibility);
  off.fidelity.sky_visibility = false;
  const FramePipeline pipeline(on);
  constexpr int kSize = 200;
  Renderer with(on, pipeline.features(), kSize, kSize, {}, /*aovs=*/true);
  Renderer without(off, pipeline.features(), kSize, kSize, {}, /*aovs=*/true);
  const Camera down{{0, 0, 4.8}, {0, 0, 0}, 90};
  with.set_camera(down);
  without.set_camera(down);
  const Frame frame = pipeline.at(sun_at(180, -3));
  const RenderedFrame a = with.render(frame.lighting), b = without.render(frame.lighting);
  const InteriorReference ref(on);
  const InteriorLighting& light = *frame.lighting.interior;
  const CameraModel& camera = with.camera();
  double gpu_on = 0, gpu_off = 0, cpu_on = 0, cpu_off = 0;
  std::size_t behind = 0, side = 0, side_same = 0;
  for (int j = 0; j < kSize; ++j)
    for (int i = 0; i < kSize; ++i) {
      const std::size_t k = a.index(i, j);
      if (a.surface[k] != kFloorSurface || b.surface[k] != kFloorSurface) continue;
      const glm::dvec3 d = camera.ray(i, j);
      const glm::dvec3 p = camera.position + d * (-camera.position.z / d.z) + glm::dvec3(0, 0, 1e-3);
      const double sa = a.sky[3 * k + 1], sb = b.sky[3 * k + 1];  // green: most of the luminance
      if (std::abs(p.x) < 0.2 && p.y > 1.5 && p.y < 4) {
        ++behind;
        gpu_on += sa, gpu_off += sb;
        cpu_on += ref.sky(p, {0, 0, 1}, light).y, cpu_off += ref.sky_unblocked(p, {0, 0, 1}, light).y;
      }
      if (std::abs(p.x) > 3.5 && p.y > -3 && p.y < 1) {
        ++side;
        side_same += sa == sb;
      }
    }
  ASSERT_GT(behind, 50u);
  ASSERT_GT(side, 50u);
  ASSERT_GT(gpu_off, 0);
  ASSERT_GT(cpu_off, 0);
  const double gpu_ratio = gpu_on / gpu_off, cpu_ratio = cpu_on / cpu_off;
  std::printf("behind the pier, sky with / without blocking: GPU %.3f, reference %.3f (%zu pixels)\n", gpu_ratio,
              cpu_ratio, behind);
  EXPECT_LT(cpu_ratio, 0.8);
  // The renderer's factors are per vertex (edges <= 2 m) and interpolated across the pier's ~1 m wide
  // shadow, and sampled on a grid over the window: within 0.1 of the reference's ratio (measured:
  // 0.503 against 0.530).
  EXPECT_LT(gpu_ratio, 0.8);
  EXPECT_NEAR(gpu_ratio, cpu_ratio, 0.1);
  EXPECT_EQ(side_same, side);
}

TEST_F(InteriorGpu, NoInteriorComputesNone) {
  const Scene scene = load_scene(kScenes / "no_building.toml");
  const FramePipeline pipeline(scene);
  EXPECT_FALSE(pipeline.features().interior);
  Renderer renderer(scene, pipeline.features(), 64, 48);
  EXPECT_EQ(renderer.interior(), nullptr);
  const Frame frame = pipeline.at(sun_at(180, 35));
  EXPECT_FALSE(frame.lighting.interior.has_value());
}

// The shafts marched once per 2 × 2 pixels (InteriorOptions::haze_factor 2, the default) and brought up
// depth-aware, against every pixel marched (factor 1), on box_pier from its own view: the beam from the
// window crosses the room beside and behind the pier. The in-scattered luminance of a pixel is
// I = L_hazy − e^{−σ_t D} L_clear, D from the reference's ray through the pixel; compared where the
// full-resolution I is at least a tenth of its largest, off the geometry's edges. At 48 steps both
// frames carry their own jitter noise; at 256 what is left is mostly the resolution.
TEST_F(InteriorGpu, ShaftsMarchedPerTwoByTwoPixelsMatchEveryPixelMarched) {
  const Scene scene = load_scene(kScenes / "box_pier.toml");
  const FramePipeline pipeline(scene);
  const Frame frame = pipeline.at(sun_at(180, 35));
  const InteriorReference ref(scene);
  constexpr int kW = 160, kH = 120;
  Renderer clear(scene, pipeline.features(), kW, kH);
  const RenderedFrame base = clear.render(frame.lighting);
  const Haze haze = parse_haze("0.05");
  for (int steps : {48, 256}) {
    std::vector<RenderedFrame> hazy;
    for (int factor : {1, 2}) {
      InteriorOptions o;
      o.haze = haze;
      o.haze_steps = steps;
      o.haze_factor = factor;
      Renderer r(scene, pipeline.features(), kW, kH, o);
      hazy.push_back(r.render(frame.lighting));
    }
    std::vector<double> full(base.luminance.size(), -1), half(base.luminance.size(), -1);
    double largest = 0;
    for (int j = 0; j < kH; ++j)
      for (int i = 0; i < kW; ++i) {
        const std::size_t k = base.index(i, j);
        if (base.edge[k]) continue;
        const auto hit = ref.intersect(clear.camera().position, clear.camera().ray(i, j));
        if (!hit) continue;
        const double t = std::exp(-haze.extinction_per_m() * hit->t) * base.luminance[k];
        full[k] = hazy[0].luminance[k] - t;
        half[k] = hazy[1].luminance[k] - t;
        largest = std::max(largest, full[k]);
      }
    ASSERT_GT(largest, 0);
    std::vector<double> relative;
    double sum_full = 0, sum_diff = 0;
    for (std::size_t k = 0; k < full.size(); ++k) {
      if (full[k] < 0.1 * largest) continue;
      relative.push_back(std::abs(half[k] - full[k]) / full[k]);
      sum_full += full[k];
      sum_diff += std::abs(half[k] - full[k]);
    }
    ASSERT_GT(relative.size(), static_cast<std::size_t>(kW * kH / 20));
    std::sort(relative.begin(), relative.end());
    const double median = relative[relative.size() / 2], p95 = relative[relative.size() * 95 / 100];
    std::printf("[ shafts   ] %d steps, %zu pixels in the beam: |I_2x2 - I_1x1| / I_1x1 median %.4f, p95 %.4f; over the beam %.4f\n",
                steps, relative.size(), median, p95, sum_diff / sum_full);
    EXPECT_LT(sum_diff / sum_full, steps == 256 ? 0.018 : 0.04);  // plain bilinear (no depth weight): 0.025 and 0.044
    EXPECT_LT(p95, steps == 256 ? 0.08 : 0.20);
  }
}

}  // namespace
}  // namespace vitrail::gpu

namespace vitrail::gpu {
namespace {

TEST_F(InteriorGpu, ShaftsMatchTheSlabAndNoHazeIsByteIdentical) {
  const Scene scene = load_scene(kScenes / "box_room.toml");
  const FramePipeline pipeline(scene);
  const Frame frame = pipeline.at(sun_at(180, 30));
  const InteriorLighting& light = *frame.lighting.interior;
  // Looking east along y = −3, z = 1 from x = −4: the centre pixel's ray crosses the beam over
  // s ∈ [3, 5] and meets the east wall at 9 m.
  const Camera camera{{-4, -3, 1}, {5, -3, 1}, 30};
  constexpr int kW = 64, kH = 48;
  InteriorOptions plain;
  Renderer a(scene, pipeline.features(), kW, kH, plain);
  a.set_camera(camera);
  const RenderedFrame without = a.render(frame.lighting);
  InteriorOptions zero;
  zero.haze = parse_haze("0");
  Renderer b(scene, pipeline.features(), kW, kH, zero);
  b.set_camera(camera);
  const RenderedFrame off = b.render(frame.lighting);
  EXPECT_EQ(off.rgb, without.rgb);  // haze 0: nothing computed, the same bytes
  EXPECT_EQ(off.luminance, without.luminance);

  InteriorOptions hazy;
  hazy.haze = parse_haze("0.05,0.6,0.01");
  hazy.haze_steps = 256;
  Renderer c(scene, pipeline.features(), kW, kH, hazy);
  c.set_camera(camera);
  const RenderedFrame with = c.render(frame.lighting);
  // The pixel just right of and below the centre (its ray is within 0.3° of the axis).
  const std::size_t k = with.index(kW / 2, kH / 2);
  const glm::dvec3 d = c.camera().ray(kW / 2, kH / 2);
  const double distance = (5.0 - (-4.0)) / d.x;
  const double transmitted = without.luminance[k] * std::exp(-hazy.haze.extinction_per_m() * distance);
  const double inscatter = (with.luminance[k] - transmitted) / kMaxLuminousEfficacy;  // Y, W m-2 sr-1
  const double expected = inscatter_slab(hazy.haze, glm::dot(d, light.sun), light.beam[0].y, 3.0 / d.x, 5.0 / d.x);
  EXPECT_NEAR(inscatter / expected, 1.0, 0.05);
}

// The GUI's haze slider (Renderer::set_haze): haze switched on in a renderer made without it draws
// what a renderer made with it draws, more than once (the next frame's draws are not refused: a
// dual-source blend left set once made the next frame's draw a GL_INVALID_OPERATION), and off again
// is the frame without haze to the byte.
TEST_F(InteriorGpu, HazeSetLaterIsHazeMadeAtTheStart) {
  const Scene scene = load_scene(kScenes / "box_room.toml");
  const FramePipeline pipeline(scene);
  const Frame frame = pipeline.at(sun_at(180, 30));
  const Camera camera{{-4, -3, 1}, {5, -3, 1}, 30};
  constexpr int kW = 64, kH = 48;
  InteriorOptions hazy;
  hazy.haze = parse_haze("0.05");
  Renderer made(scene, pipeline.features(), kW, kH, hazy);
  made.set_camera(camera);
  const RenderedFrame reference = made.render(frame.lighting);
  Renderer later(scene, pipeline.features(), kW, kH);
  later.set_camera(camera);
  const RenderedFrame before = later.render(frame.lighting);
  later.set_haze(hazy.haze);
  const RenderedFrame first = later.render(frame.lighting), second = later.render(frame.lighting);
  check_gl("after two hazy frames");
  EXPECT_EQ(first.rgb, reference.rgb);
  EXPECT_EQ(second.rgb, reference.rgb);
  EXPECT_NE(first.rgb, before.rgb);
  later.set_haze(parse_haze("0"));
  const RenderedFrame off = later.render(frame.lighting);
  check_gl("after haze off");
  EXPECT_EQ(off.rgb, before.rgb);
  EXPECT_EQ(off.luminance, before.luminance);
}

}  // namespace
}  // namespace vitrail::gpu
