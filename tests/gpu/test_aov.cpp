// The light's AOVs of a frame (direct, sky, bounce; docs/rendering.md "AOVs"): they add up to the
// frame's RGB on every pixel, direct is exactly 0 with the sun down and outside the pool, its size in
// the pool is the reference's direct irradiance, the renderers without AOVs draw none and the same
// picture, and the EXR layers round-trip. The GPU-vs-CPU agreement of the AOVs on the glass is in
// test_render.cpp (check(), LeadCoverageAndGlassTextureNearAndFar).
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <array>
#include <numbers>
#include <cstdlib>
#include <optional>
#include <cmath>
#include <filesystem>
#include <memory>
#include <fstream>
#include <iterator>
#include <string>

#include "app/image_io.h"
#include "core/chromatic_adaptation.h"
#include "core/exposure.h"
#include "core/tone_map.h"
#include "core/frame.h"
#include "core/haze.h"
#include "core/interior_light.h"
#include "core/render_cpu.h"
#include "gpu/context.h"
#include "gpu/renderer.h"
#include "tests/support/fixed_sun.h"

namespace vitrail::gpu {
namespace {

namespace fs = std::filesystem;
const fs::path kScenes = fs::path(VITRAIL_TESTS_DIR) / "scenes";
using test::sun_at;

class Aov : public ::testing::Test {
protected:
  static void SetUpTestSuite() { context_ = std::make_unique<GlContext>(GlContext::headless()); }
  static void TearDownTestSuite() { context_.reset(); }
  void SetUp() override { context_->make_current(); }
  static inline std::unique_ptr<GlContext> context_;
};

double luminance(const std::vector<float>& rgb, std::size_t k) {  // linear sRGB -> Y (W m-2 sr-1)
  return 0.2126 * rgb[3 * k] + 0.7152 * rgb[3 * k + 1] + 0.0722 * rgb[3 * k + 2];
}

// The worst |direct + sky + bounce − rgb| over the pixels with `surface` (all when `any`), relative to
// the pixel's largest RGB channel (1e-6 of the frame's largest where that is 0); `count` the pixels seen.
double worst_sum(const RenderedFrame& f, bool any, std::int32_t surface, std::size_t& count) {
  double frame_max = 0;
  for (float v : f.rgb) frame_max = std::max(frame_max, std::abs(static_cast<double>(v)));
  double worst = 0;
  count = 0;
  for (std::size_t k = 0; k < f.surface.size(); ++k) {
    if (!any && f.surface[k] != surface) continue;
    ++count;
    double scale = 1e-6 * frame_max;
    for (int c = 0; c < 3; ++c) scale = std::max(scale, std::abs(static_cast<double>(f.rgb[3 * k + static_cast<std::size_t>(c)])));
    for (int c = 0; c < 3; ++c) {
      const std::size_t j = 3 * k + static_cast<std::size_t>(c);
      const double sum = static_cast<double>(f.direct[j]) + f.sky[j] + f.bounce[j];
      const double err = std::abs(sum - f.rgb[j]);
      worst = std::max(worst, scale > 0 ? err / scale : err);
    }
  }
  return worst;
}

// The box room seen from above, its floor filling the view (as test_interior_gpu's FloorPool).
constexpr int kSize = 160;
const Camera kDown{{0, 0, 4.8}, {0, 0, 0}, 90};

TEST_F(Aov, SumIsTheFrameAndDirectIsThePool) {
  const Scene scene = load_scene(kScenes / "box_room.toml");
  const FramePipeline pipeline(scene);
  ASSERT_TRUE(pipeline.features().interior);
  Renderer renderer(scene, pipeline.features(), kSize, kSize, {}, /*aovs=*/true);
  renderer.set_camera(kDown);
  const Frame frame = pipeline.at(sun_at(180, 35));
  const InteriorLighting& light = *frame.lighting.interior;
  const RenderedFrame f = renderer.render(frame.lighting);
  ASSERT_EQ(f.direct.size(), f.rgb.size());
  ASSERT_EQ(f.sky.size(), f.rgb.size());
  ASSERT_EQ(f.bounce.size(), f.rgb.size());
  std::size_t floor = 0, stone = 0, all = 0;
  EXPECT_LE(worst_sum(f, false, kFloorSurface, floor), 1e-5);
  EXPECT_LE(worst_sum(f, true, 0, all), 1e-5);
  EXPECT_GT(floor, static_cast<std::size_t>(kSize * kSize / 2));
  {  // the scene's own view: the south wall round the window, the side walls and the vault
    Renderer side(scene, pipeline.features(), kSize, kSize, {}, /*aovs=*/true);
    const RenderedFrame g = side.render(frame.lighting);
    EXPECT_LE(worst_sum(g, false, kStoneSurface, stone), 1e-5);
    EXPECT_GT(stone, static_cast<std::size_t>(kSize * kSize / 4));
    EXPECT_LE(worst_sum(g, true, 0, all), 1e-5);
  }

  // Floor pixels well inside and well outside the pool, by the reference's share of the sun.
  const InteriorReference ref(scene);
  const CameraModel& camera = renderer.camera();
  const double beam = light.beam[0].y * light.sun.z;  // the pool's direct irradiance (Y) on the floor
  ASSERT_GT(beam, 0);
  std::size_t inside = 0, outside = 0;
  double worst_ratio = 0;
  for (int j = 0; j < kSize; ++j)
    for (int i = 0; i < kSize; ++i) {
      const std::size_t k = f.index(i, j);
      if (f.surface[k] != kFloorSurface || f.edge[k]) continue;
      const glm::dvec3 d = camera.ray(i, j);
      const glm::dvec3 p = camera.position + d * (-camera.position.z / d.z) + glm::dvec3(0, 0, 1e-3);
      const auto share = [&](glm::dvec3 q) { return ref.direct(q, {0, 0, 1}, light, 16).y / beam; };
      const double c = share(p);
      bool flat = true;  // the same share 0.3 m around: not near the pool's edge (penumbra ~6 cm here)
      for (int a = 0; a < 8 && flat; ++a)
        flat = std::abs(share(p + 0.3 * glm::dvec3(std::cos(a * 0.785398), std::sin(a * 0.785398), 0)) - c) < 1e-3;
      if (!flat) continue;
      const double sky = luminance(f.sky, k), bounce = luminance(f.bounce, k), direct = luminance(f.direct, k);
      EXPECT_GT(sky, 0) << i << "," << j;
      EXPECT_GT(bounce, 0) << i << "," << j;
      if (c > 0.999) {
        ++inside;
        EXPECT_GT(direct, 0) << i << "," << j;
        // direct / bounce = E_direct / E_interreflected (the same ρ/π): the direct AOV is the beam's light.
        const double ratio = (direct / bounce) / (ref.direct(p, {0, 0, 1}, light, 16).y / light.interreflected.y);
        worst_ratio = std::max(worst_ratio, std::abs(ratio - 1));
      } else if (c == 0) {
        ++outside;
        for (int ch = 0; ch < 3; ++ch) EXPECT_EQ(f.direct[3 * k + static_cast<std::size_t>(ch)], 0.0f) << i << "," << j;
      }
    }
  EXPECT_GT(inside, 200u);
  EXPECT_GT(outside, 200u);
  EXPECT_LE(worst_ratio, 0.02);  // the GPU's share of the sun within 0.02 of the reference's (test_interior_gpu)
}

// Textured glass (box_seedy: iron-green antique, n = 40, σ = 8.7°) spreads its pool by its lobe, on the
// GPU as in the reference (docs/interior.md "Textured glass": the lobe beam map blurred at the window's
// distance, the visibility from the sun-facing faces). The floor's direct irradiance from above: the
// GPU's direct AOV over ρ/π against InteriorReference::direct (64 lobe directions) at every other
// pixel, summed (a flux, both weighted alike by the pixels) and per pixel where the reference has at
// least a tenth of its largest. The sharp pool (the reference without the lobe) is the control: the
// GPU must be much nearer the spread one.
TEST_F(Aov, TexturedGlassSpreadsThePoolAsTheReferenceDoes) {
  const Scene scene = load_scene(kScenes / "box_seedy.toml");
  Scene sharp_scene = scene;
  sharp_scene.fidelity.lobe_spread = false;
  const FramePipeline pipeline(scene);
  Renderer renderer(scene, pipeline.features(), kSize, kSize, {}, /*aovs=*/true);
  ASSERT_NE(renderer.interior(), nullptr);
  ASSERT_TRUE(renderer.interior()->lobe());
  renderer.set_camera(kDown);
  const Frame frame = pipeline.at(sun_at(180, 35));
  const InteriorLighting& light = *frame.lighting.interior;
  const RenderedFrame f = renderer.render(frame.lighting);
  const InteriorReference ref(scene), sharp(sharp_scene);
  const CameraModel& camera = renderer.camera();
  const double rho = 0.3;  // the floor's paving
  std::vector<std::array<double, 3>> v;  // GPU, reference, sharp reference
  for (int j = 0; j < kSize; j += 2)
    for (int i = 0; i < kSize; i += 2) {
      const std::size_t k = f.index(i, j);
      if (f.surface[k] != kFloorSurface || f.edge[k]) continue;
      const glm::dvec3 d = camera.ray(i, j);
      const glm::dvec3 p = camera.position + d * (-camera.position.z / d.z) + glm::dvec3(0, 0, 1e-3);
      v.push_back({luminance(f.direct, k) * std::numbers::pi / rho, ref.direct(p, {0, 0, 1}, light, 4).y,
                   sharp.direct(p, {0, 0, 1}, light, 4).y});
    }
  ASSERT_GT(v.size(), static_cast<std::size_t>(kSize * kSize / 8));
  double largest = 0, sum[3] = {0, 0, 0};
  for (const auto& e : v) {
    largest = std::max(largest, e[1]);
    for (int c = 0; c < 3; ++c) sum[c] += e[static_cast<std::size_t>(c)];
  }
  ASSERT_GT(largest, 0);
  double err = 0, err_sharp = 0, norm = 0;
  for (const auto& e : v) {
    if (e[1] < 0.1 * largest && e[2] < 0.1 * largest) continue;
    err += std::abs(e[0] - e[1]);
    err_sharp += std::abs(e[0] - e[2]);
    norm += e[1];
  }
  std::printf("[ lobe     ] %zu floor points: GPU / reference flux %.3f (sharp reference %.3f); mean |GPU - reference| / mean "
              "reference %.3f, against the sharp pool %.3f\n",
              v.size(), sum[0] / sum[1], sum[2] / sum[1], err / norm, err_sharp / norm);
  EXPECT_NEAR(sum[0] / sum[1], 1.0, 0.05);  // measured 1.010
  EXPECT_LT(err / norm, 0.20);               // measured 0.146 (the sharp pool: 1.02)
  EXPECT_LT(err / norm, 0.5 * err_sharp / norm);
}

// The display's chromatic adaptation (core/chromatic_adaptation.h) on a room lit through cobalt blue
// glass: as measured the stone's PNG pixels are blue; adapted to the light on the stone alone they are
// close to grey (what 1 − D leaves); with the bright blue pane in view the eye adapts partly to its
// daylight (the mixed white) and the stone stays bluer, and write_png writes exactly that. A room seen
// from the scene's view.
TEST_F(Aov, AdaptationTurnsTheBlueRoomsStoneTowardGrey) {
  const Scene scene = load_scene(kScenes / "box_cobalt.toml");
  const FramePipeline pipeline(scene);
  Renderer renderer(scene, pipeline.features(), kSize, kSize);
  const Frame frame = pipeline.at(sun_at(180, 35));
  app::FrameImage image = app::frame_image(renderer.render(frame.lighting));
  const Adaptation room = frame_adaptation(
      frame.lighting.interior, in_view(image.rgb, image.surface, scene.interior->mean_reflectance), AdaptationMode::room);
  ASSERT_FALSE(room.identity());
  InView stone_only = in_view(image.rgb, image.surface, scene.interior->mean_reflectance);
  ASSERT_GT(stone_only.glass_luminance, 0.0);  // the pane is in view
  stone_only.glass_luminance = 0.0;
  const Adaptation to_stone = frame_adaptation(frame.lighting.interior, stone_only, AdaptationMode::room);
  const double ev100 = ev100_from_average_luminance(*app::image_key(image));
  const double l_max = saturation_luminance(ev100);
  // The blue-yellow spread of the stone's display pixels, (B − R) / (R + G + B), as measured and adapted.
  double measured = 0, adapted = 0, stone_adapted = 0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < image.surface.size(); ++k) {
    if (image.surface[k] != kStoneSurface && image.surface[k] != kFloorSurface) continue;
    const Rgb c{image.rgb[3 * k], image.rgb[3 * k + 1], image.rgb[3 * k + 2]};
    const auto a = display_rgb8(c, l_max), b = display_rgb8(room.apply(c), l_max), s = display_rgb8(to_stone.apply(c), l_max);
    if (a[0] + a[1] + a[2] < 30) continue;  // too dark to have a colour
    measured += (a[2] - a[0]) / double(a[0] + a[1] + a[2]);
    adapted += (b[2] - b[0]) / double(b[0] + b[1] + b[2]);
    stone_adapted += (s[2] - s[0]) / double(s[0] + s[1] + s[2]);
    ++n;
  }
  ASSERT_GT(n, static_cast<std::size_t>(kSize * kSize / 10));
  measured /= n;
  adapted /= n;
  stone_adapted /= n;
  std::printf("[ adapt    ] %zu stone pixels: (B - R) / (R + G + B) %.3f measured, %.3f adapted to the stone, %.3f to the mixed white\n",
              n, measured, stone_adapted, adapted);
  EXPECT_GT(measured, 0.3);                             // cobalt light: the stone is blue
  EXPECT_LT(std::abs(stone_adapted), 0.35 * measured);  // adapted to the stone alone: nearly grey
  EXPECT_LT(adapted, 0.9 * measured);                   // with the pane in view: less blue …
  EXPECT_GT(adapted, stone_adapted + 0.1);              // … but bluer than adapted to the stone alone
  // write_png writes the adapted pixels when the image carries the adaptation.
  const fs::path dir = fs::temp_directory_path() / ("vitrail_adapt_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  image.adaptation = room;
  app::write_png(dir / "room.png", image, ev100, "");
  image.adaptation = {};
  app::write_png(dir / "none.png", image, ev100, "");
  EXPECT_NE(fs::file_size(dir / "room.png"), 0u);
  const auto bytes = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_NE(bytes(dir / "room.png"), bytes(dir / "none.png"));
  fs::remove_all(dir);
}

TEST_F(Aov, NightHasNoDirectLight) {
  const Scene scene = load_scene(kScenes / "box_room.toml");
  const FramePipeline pipeline(scene);
  Renderer renderer(scene, pipeline.features(), kSize, kSize, {}, /*aovs=*/true);
  renderer.set_camera({{0, 3, 1.7}, {0, -5, 2}, 70});  // the window and the floor before it
  // Civil twilight: the sun below the horizon, the sky still lit.
  const Frame frame = pipeline.at(sun_at(180, -3));
  const RenderedFrame f = renderer.render(frame.lighting);
  EXPECT_TRUE(std::all_of(f.direct.begin(), f.direct.end(), [](float v) { return v == 0.0f; }));
  std::size_t all = 0;
  EXPECT_LE(worst_sum(f, true, 0, all), 1e-5);
  double sky = 0;
  for (float v : f.sky) sky = std::max(sky, static_cast<double>(v));
  const bool glass = std::any_of(f.surface.begin(), f.surface.end(), [](std::int32_t s) { return s >= 0; });
  EXPECT_TRUE(glass);
  EXPECT_GT(sky, 0);  // the twilight sky through the pane and on the stone: the sum test saw light
  // The CPU renderer (the windows) agrees: no direct light anywhere.
  const RenderedFrame cpu = render_cpu(scene, renderer.camera(), frame.lighting, pipeline.features(), true);
  EXPECT_TRUE(std::all_of(cpu.direct.begin(), cpu.direct.end(), [](float v) { return v == 0.0f; }));
}

TEST_F(Aov, WithoutAovsNothingMoreAndTheSamePicture) {
  const Scene scene = load_scene(kScenes / "box_room.toml");
  const FramePipeline pipeline(scene);
  Renderer plain(scene, pipeline.features(), kSize, kSize);
  Renderer with(scene, pipeline.features(), kSize, kSize, {}, /*aovs=*/true);
  EXPECT_FALSE(plain.framebuffer().aovs());
  EXPECT_TRUE(with.framebuffer().aovs());
  const Frame frame = pipeline.at(sun_at(170, 30));
  const RenderedFrame a = plain.render(frame.lighting), b = with.render(frame.lighting);
  EXPECT_TRUE(a.direct.empty() && a.sky.empty() && a.bounce.empty());
  EXPECT_EQ(a.surface, b.surface);
  double worst = 0, frame_max = 0;
  for (float v : a.rgb) frame_max = std::max(frame_max, static_cast<double>(v));
  for (std::size_t j = 0; j < a.rgb.size(); ++j) worst = std::max(worst, std::abs(static_cast<double>(a.rgb[j]) - b.rgb[j]));
  EXPECT_LE(worst, 1e-6 * frame_max);
  const RenderedFrame cpu = render_cpu(scene, plain.camera(), frame.lighting, pipeline.features());
  EXPECT_TRUE(cpu.direct.empty() && cpu.sky.empty() && cpu.bounce.empty());
  // A resized frame keeps its AOV attachments.
  with.resize(64, 48);
  EXPECT_TRUE(with.framebuffer().aovs());
  EXPECT_EQ(with.render(frame.lighting).direct.size(), 3u * 64 * 48);
}

TEST_F(Aov, ExrLayersRoundTrip) {
  const Scene scene = load_scene(kScenes / "box_room.toml");
  const FramePipeline pipeline(scene);
  Renderer renderer(scene, pipeline.features(), 320, 180, {}, /*aovs=*/true);  // the window and the pool before it
  const app::FrameImage image = app::frame_image(renderer.render(pipeline.at(sun_at(180, 35)).lighting));
  ASSERT_EQ(image.direct.size(), image.rgb.size());
  const fs::path dir = fs::temp_directory_path() / ("vitrail_test_aov_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  for (const bool half : {false, true}) {
    const fs::path path = dir / (half ? "half.exr" : "float.exr");
    app::write_exr(path, image, half);
    const app::FrameImage back = app::read_exr(path);
    EXPECT_EQ(back.surface, image.surface);
    for (const auto& [got, want] : {std::pair{&back.direct, &image.direct}, {&back.sky, &image.sky}, {&back.bounce, &image.bounce}}) {
      ASSERT_EQ(got->size(), want->size());
      double worst = 0;
      for (std::size_t j = 0; j < want->size(); ++j) {
        const double w = half ? std::clamp(static_cast<double>((*want)[j]), -65504.0, 65504.0) : (*want)[j];  // HALF's range
        worst = std::max(worst, std::abs((*got)[j] - w) / std::max(1e-3, std::abs(w)));
      }
      EXPECT_LE(worst, half ? 1e-3 : 0.0) << (half ? "half" : "float");  // half: 11 bits
    }
    bool lit = false;
    for (float v : back.direct) lit = lit || v > 0;
    EXPECT_TRUE(lit) << "the frame shows the pool";
  }
  // Each layer as a PNG through the frame's tone map and exposure (to look at; VITRAIL_TEST_KEEP=1 keeps
  // them): the beam's pool and the window's highlight show in direct, the glow of the sky in sky.
  const app::FrameImage back = app::read_exr(dir / "float.exr");
  const std::optional<double> key = app::image_key(back);
  ASSERT_TRUE(key.has_value());
  const double ev100 = ev100_from_average_luminance(*key);
  for (const auto& [name, layer] : {std::pair{"direct", &back.direct}, {"sky", &back.sky}, {"bounce", &back.bounce}}) {
    app::FrameImage view = back;
    view.rgb = *layer;
    EXPECT_FALSE(app::write_png(dir / (std::string(name) + ".png"), view, ev100, name)) << name << " is black";
  }
  // A frame without AOVs writes no layers and reads back none.
  app::FrameImage bare = image;
  bare.direct.clear();
  bare.sky.clear();
  bare.bounce.clear();
  app::write_exr(dir / "bare.exr", bare, false);
  const app::FrameImage none = app::read_exr(dir / "bare.exr");
  EXPECT_TRUE(none.direct.empty() && none.sky.empty() && none.bounce.empty());
  // One layer of the wrong size is the caller's bug.
  app::FrameImage broken = image;
  broken.sky.pop_back();
  EXPECT_THROW(app::write_exr(dir / "broken.exr", broken, false), std::invalid_argument);
  if (!std::getenv("VITRAIL_TEST_KEEP")) fs::remove_all(dir);
}

// The beam maps (haze's, and the lobe's with its mipmaps) are kept while the sun and the beams stay:
// a renderer that has drawn other instants and other cameras draws exactly what a new one draws.
TEST_F(Aov, KeptBeamMapsDrawWhatFreshOnesDraw) {
  const Scene scene = load_scene(kScenes / "box_seedy.toml");
  const FramePipeline pipeline(scene);
  const Frame a = pipeline.at(sun_at(180, 35)), b = pipeline.at(sun_at(200, 40));
  const Camera side{{-1.5, -1.5, 1.7}, {1, 1, 0.5}, 70};
  Renderer reused(scene, pipeline.features(), kSize, kSize);
  reused.set_haze(parse_haze("0.05"));
  ASSERT_TRUE(reused.interior() && reused.interior()->lobe());
  reused.set_camera(side);
  reused.render(a.lighting);
  reused.render(b.lighting);  // the sun moves: the maps are redrawn for b
  reused.set_camera(kDown);
  const RenderedFrame b_down = reused.render(b.lighting);  // the camera moves: b's maps are kept
  reused.render(a.lighting);
  const RenderedFrame a_down = reused.render(a.lighting);  // the same instant twice
  for (const auto& [frame, lighting] : {std::pair{&b_down, &b.lighting}, std::pair{&a_down, &a.lighting}}) {
    Renderer fresh(scene, pipeline.features(), kSize, kSize);
    fresh.set_haze(parse_haze("0.05"));
    fresh.set_camera(kDown);
    const RenderedFrame f = fresh.render(*lighting);
    EXPECT_EQ(f.rgb, frame->rgb);
  }
  // A sun that changes only its beams (the same direction, another hour's light) redraws them.
  Frame dimmer = a;
  for (Xyz& beam : dimmer.lighting.interior->beam) beam = {beam.x * 0.5, beam.y * 0.5, beam.z * 0.5};
  const RenderedFrame half = reused.render(dimmer.lighting);
  Renderer fresh(scene, pipeline.features(), kSize, kSize);
  fresh.set_haze(parse_haze("0.05"));
  fresh.set_camera(kDown);
  EXPECT_EQ(fresh.render(dimmer.lighting).rgb, half.rgb);
  EXPECT_NE(half.rgb, a_down.rgb);
}

}  // namespace
}  // namespace vitrail::gpu
