// The GPU stained-glass shader against the CPU reference renderer (docs/rendering.md): same surfaces
// off the edges, per-pixel relative error ≤ 1e-3, per-pane mean luminance relative error ≤ 1e-4; both
// optics models, rgb and 16-sample grids, the bundled cathedrals and the analytic scenes at dawn, noon,
// evening and with the sun behind the window.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/civil_time.h"
#include "core/data_path.h"
#include "core/frame.h"
#include "core/render_cpu.h"
#include "gpu/context.h"
#include "gpu/renderer.h"

namespace vitrail::gpu {
namespace {

constexpr int kWidth = 240, kHeight = 180;

class GpuVsCpu : public ::testing::Test {
protected:
  static void SetUpTestSuite() { context_ = std::make_unique<GlContext>(GlContext::headless()); }
  static void TearDownTestSuite() { context_.reset(); }
  void SetUp() override { context_->make_current(); }
  static inline std::unique_ptr<GlContext> context_;
};

struct Comparison {
  std::size_t compared = 0;  // non-edge pixels
  double worst_pixel = 0;    // relative error
  double worst_pane = 0;     // relative error of the per-pane mean luminance
  std::size_t surface_mismatches = 0;
  std::size_t lit = 0;         // compared pixels showing a pane with light
  std::size_t panes_compared = 0;
};

// docs/rendering.md: per channel |g − c| ≤ 1e-3 max(max channel of the CPU pixel, 1e-6 frame max).
Comparison compare(const RenderedFrame& cpu, RenderedFrame gpu, std::size_t panes) {
  Comparison c;
  double frame_max = 0;
  for (float v : cpu.rgb) frame_max = std::max(frame_max, std::abs(static_cast<double>(v)));
  for (std::size_t i = 0; i < cpu.surface.size(); ++i) {
    if (cpu.edge[i]) continue;
    ++c.compared;
    if (cpu.surface[i] != gpu.surface[i]) {
      ++c.surface_mismatches;
      continue;
    }
    if (cpu.surface[i] >= 0 && cpu.luminance[i] > 0) ++c.lit;
    double scale = 1e-6 * frame_max;
    for (int k = 0; k < 3; ++k) scale = std::max(scale, std::abs(static_cast<double>(cpu.rgb[3 * i + static_cast<std::size_t>(k)])));
    if (scale <= 0) {
      for (int k = 0; k < 3; ++k) c.worst_pixel = std::max(c.worst_pixel, std::abs(static_cast<double>(gpu.rgb[3 * i + static_cast<std::size_t>(k)])));
      continue;
    }
    for (int k = 0; k < 3; ++k) {
      const std::size_t j = 3 * i + static_cast<std::size_t>(k);
      c.worst_pixel = std::max(c.worst_pixel, std::abs(gpu.rgb[j] - cpu.rgb[j]) / scale);
    }
  }
  gpu.edge = cpu.edge;  // the same pixel set for both means
  const auto a = pane_statistics(cpu, panes), b = pane_statistics(gpu, panes);
  for (std::size_t p = 0; p < panes; ++p) {
    if (a[p].pixels == 0 || a[p].mean_luminance <= 0) continue;
    ++c.panes_compared;
    c.worst_pane = std::max(c.worst_pane, std::abs(b[p].mean_luminance - a[p].mean_luminance) / a[p].mean_luminance);
  }
  return c;
}

void check(const Scene& scene, const FrameOptions& options, const std::vector<Instant>& instants, const std::string& what,
           bool expect_light = true) {
  const FramePipeline pipeline(scene, options);
  RenderFeatures features = pipeline.features();
  features.interior = false;  // the windows alone: the interior is held to its reference in test_interior
  Renderer renderer(scene, features, kWidth, kHeight);
  for (Instant t : instants) {
    const Frame frame = pipeline.at(t);
    const RenderedFrame cpu = render_cpu(scene, renderer.camera(), frame.lighting, features);
    const RenderedFrame gpu = renderer.render(frame.lighting);
    const Comparison c = compare(cpu, gpu, scene.panes.size());
    const std::string where = what + " at " + format_iso8601(t, Zone::utc());
    EXPECT_GT(c.compared, static_cast<std::size_t>(kWidth * kHeight / 4)) << where;
    EXPECT_EQ(c.surface_mismatches, 0u) << where;
    EXPECT_LE(c.worst_pixel, 1e-3) << where;
    EXPECT_LE(c.worst_pane, 1e-4) << where;
    if (expect_light) {
      EXPECT_GT(c.lit, 200u) << where;  // the comparison must see lit glass, not only the dark interior
      EXPECT_GT(c.panes_compared, 3u) << where;
    }
  }
}

std::vector<Instant> day_instants(const Scene& scene, CivilDate d, std::initializer_list<const char*> clocks) {
  std::vector<Instant> out;
  const Zone zone = Zone::parse(scene.site.zone);
  for (const char* c : clocks) out.push_back(parse_iso8601(format_date(d) + "T" + c, zone));
  return out;
}

TEST_F(GpuVsCpu, BundledCathedralsFullOpticsSixteenSamples) {
  for (const char* name : {"st-vitus", "chartres", "sainte-chapelle"}) {
    const Scene scene = load_scene(data_dir() / "scenes" / (std::string(name) + ".toml"));
    FrameOptions o;
    o.optics = OpticsModel::full;
    o.spectral_samples = 16;
    check(scene, o, day_instants(scene, {2026, 6, 21}, {"06:00:00", "13:00:00", "19:30:00"}), name);
  }
}

TEST_F(GpuVsCpu, BundledCathedralsPaperOpticsRgb) {
  for (const char* name : {"st-vitus", "chartres", "sainte-chapelle"}) {
    const Scene scene = load_scene(data_dir() / "scenes" / (std::string(name) + ".toml"));
    FrameOptions o;
    o.optics = OpticsModel::paper;
    o.spectral_samples = 0;
    check(scene, o, day_instants(scene, {2026, 12, 21}, {"09:00:00", "12:00:00", "15:30:00"}), name);
  }
}

TEST_F(GpuVsCpu, AntiqueDetailAndSunBehindTheWindow) {
  const Scene scene = load_scene(std::filesystem::path(VITRAIL_TESTS_DIR) / "scenes" / "behind.toml");
  for (OpticsModel m : {OpticsModel::full, OpticsModel::paper}) {
    FrameOptions o;
    o.optics = m;
    o.spectral_samples = 16;
    check(scene, o, day_instants(scene, {2026, 6, 21}, {"12:00:00", "23:30:00"}), "behind", false);
  }
  const Scene chartres = load_scene(data_dir() / "scenes" / "chartres.toml");
  FrameOptions o;
  o.detail.thickness_variation = 0.1;
  o.detail.ripple_rad = 0.02;
  check(chartres, o, day_instants(chartres, {2026, 6, 21}, {"10:00:00"}), "chartres with antique detail");
}

TEST_F(GpuVsCpu, NightIsExactlyBlack) {
  const Scene scene = load_scene(data_dir() / "scenes" / "st-vitus.toml");
  const FramePipeline pipeline(scene);
  Renderer renderer(scene, pipeline.features(), kWidth, kHeight);  // with the interior: dark at night too
  const RenderedFrame f = renderer.render(pipeline.at(parse_iso8601("2026-12-21T00:00:00", Zone::parse(scene.site.zone))).lighting);
  EXPECT_TRUE(std::all_of(f.rgb.begin(), f.rgb.end(), [](float v) { return v == 0.0f; }));
  EXPECT_TRUE(std::all_of(f.luminance.begin(), f.luminance.end(), [](float v) { return v == 0.0f; }));
  EXPECT_TRUE(std::any_of(f.surface.begin(), f.surface.end(), [](std::int32_t s) { return s >= 0; }));  // panes are in view
}

}  // namespace
}  // namespace vitrail::gpu
