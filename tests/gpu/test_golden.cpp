// Golden frames (tests/golden/README.md): the renderer against EXRs it wrote before, with the
// documented tolerance. A failure means the image changed: intended changes regenerate the files.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <memory>

#include "app/image_io.h"
#include "core/civil_time.h"
#include "core/data_path.h"
#include "core/frame.h"
#include "core/render_cpu.h"
#include "core/spectrum.h"
#include "core/text.h"
#include "gpu/context.h"
#include "gpu/renderer.h"

namespace vitrail::gpu {
namespace {

struct Golden {
  const char* file;
  const char* scene;
  const char* local_time;
  OpticsModel optics;
  std::optional<int> samples;
  const char* view = "default";  ///< render --view (the scene's [camera] by default)
};

TEST(Golden, FramesMatchTheirGoldenFiles) {
  const Golden cases[] = {
      {"chartres-2026-06-21T10.exr", "chartres", "2026-06-21T10:00:00", OpticsModel::full, std::nullopt, "west"},
      {"sainte-chapelle-2026-12-21T12-paper-rgb.exr", "sainte-chapelle", "2026-12-21T12:00:00", OpticsModel::paper, 0},
  };
  const GlContext context = GlContext::headless();
  for (const Golden& g : cases) {
    const app::FrameImage golden = app::read_exr(std::filesystem::path(VITRAIL_TESTS_DIR) / "golden" / g.file);
    Scene scene = load_scene(data_dir() / "scenes" / (std::string(g.scene) + ".toml"));
    scene.interior.reset();  // as `render --no-interior` (regenerate.sh): no room light on the lead either
    scene.camera = view_camera(scene, g.view);
    FrameOptions o;
    o.optics = g.optics;
    o.spectral_samples = g.samples;
    const FramePipeline pipeline(scene, o);
    RenderFeatures features = pipeline.features();
    features.interior = false;  // the windows alone: the interior is held to its reference in test_interior
    const Frame frame = pipeline.at(parse_iso8601(g.local_time, Zone::parse(scene.site.zone)));
    Renderer renderer(scene, features, golden.width, golden.height);
    const RenderedFrame now = renderer.render(frame.lighting);
    const RenderedFrame cpu = render_cpu(scene, renderer.camera(), frame.lighting, features);
    ASSERT_EQ(now.width, golden.width);
    EXPECT_NEAR(frame.sun.azimuth_deg, *parse_double(golden.metadata.at("vitrail:sun_azimuth")), 1e-3) << g.file;
    EXPECT_NEAR(frame.sun.elevation_deg, *parse_double(golden.metadata.at("vitrail:sun_elevation")), 1e-3) << g.file;
    double frame_max = 0;
    for (float v : golden.rgb) frame_max = std::max(frame_max, static_cast<double>(v));
    std::size_t compared = 0, lit = 0;
    for (std::size_t i = 0; i < now.surface.size(); ++i) {
      if (cpu.edge[i]) continue;
      ++compared;
      const int pane = now.surface[i] >= 0 ? now.surface[i] : -1;
      ASSERT_EQ(pane, golden.pane[i]) << g.file << " pixel " << i;
      double scale = 1e-6 * frame_max;
      for (int k = 0; k < 3; ++k) scale = std::max(scale, static_cast<double>(golden.rgb[3 * i + static_cast<std::size_t>(k)]));
      lit += golden.rgb[3 * i + 1] > 0 ? 1 : 0;
      for (int k = 0; k < 3; ++k) {
        const std::size_t j = 3 * i + static_cast<std::size_t>(k);
        ASSERT_LE(std::abs(kMaxLuminousEfficacy * now.rgb[j] - golden.rgb[j]), 1e-3 * scale + 1e-30) << g.file << " pixel " << i;
      }
    }
    EXPECT_GT(compared, golden.rgb.size() / 3 / 2) << g.file;
    EXPECT_GT(lit, 50u) << g.file;
  }
}

}  // namespace
}  // namespace vitrail::gpu
