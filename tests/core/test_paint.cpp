// The painted detail (core/paint.h): the layer's sampling and pyramid, the grisaille and silver-stain
// transmission through frame_lighting() and render_cpu(), and the scene file's paint key.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>

#include "core/data_path.h"
#include "core/error.h"
#include "core/optics.h"
#include "core/paint.h"
#include "core/pane_lighting.h"
#include "core/render_cpu.h"
#include "core/scene.h"
#include "core/spectrum.h"

namespace vitrail {
namespace {

std::shared_ptr<const PaintSource> uniform_layer(double c, double s, glm::dvec2 lo = {-1, -1}, glm::dvec2 hi = {1, 1}) {
  return std::make_shared<const PaintSource>(make_paint_layer(4, 4, std::vector<double>(16, c), std::vector<double>(16, s), lo, hi));
}

TEST(Paint, UniformLayerSamplesItsValueInsideAndNothingOutside) {
  const PaintLayer L = make_paint_layer(8, 6, std::vector<double>(48, 0.25), std::vector<double>(48, 0.5), {-1, -2}, {3, 1});
  for (double omega : {0.0, 0.01, 0.5, 10.0}) {
    const PaintSample p = L.sample({0.3, -0.7}, omega);
    EXPECT_NEAR(p.coverage, 0.25, 1e-4) << omega;  // 16-bit quantisation and the pyramid's round trip
    EXPECT_NEAR(p.stain, 0.5, 1e-4) << omega;
  }
  EXPECT_EQ(L.sample({3.01, 0}, 0).coverage, 0.0);
  EXPECT_EQ(L.sample({0, -2.01}, 0).stain, 0.0);
  EXPECT_EQ(L.levels(), 4);  // 8x6, 4x3, 2x2, 1x1
}

TEST(Paint, ImageIsSeenFromInsideColumnZeroAtPlusU) {
  // Only column 0 (and row 0) painted: it lies at u = hi.x (the viewer's left from inside), v = hi.y.
  std::vector<double> c(100, 0.0), s(100, 0.0);
  for (int k = 0; k < 10; ++k) c[static_cast<std::size_t>(k * 10)] = 1.0;  // column 0
  for (int k = 0; k < 10; ++k) s[static_cast<std::size_t>(k)] = 1.0;       // row 0
  const PaintLayer L = make_paint_layer(10, 10, c, s, {0, 0}, {1, 1});
  EXPECT_NEAR(L.sample({0.97, 0.5}, 0).coverage, 1.0, 1e-4);
  EXPECT_NEAR(L.sample({0.03, 0.5}, 0).coverage, 0.0, 1e-4);
  EXPECT_NEAR(L.sample({0.5, 0.97}, 0).stain, 1.0, 1e-4);
  EXPECT_NEAR(L.sample({0.5, 0.03}, 0).stain, 0.0, 1e-4);
}

TEST(Paint, PyramidAveragesTransmittanceNotDensity) {
  // A checker of full trace and bare glass seen from far transmits half the light, (1 + 10^-3)/2:
  // its coverage there is −log10 of that over kTraceDensity (0.1), not the mean coverage 0.5.
  std::vector<double> c(4), s(4, 0.0);
  c = {1, 0, 0, 1};
  const PaintLayer L = make_paint_layer(2, 2, c, s, {0, 0}, {1, 1});
  ASSERT_EQ(L.levels(), 2);
  const double expected = -std::log10((1 + std::pow(10.0, -kTraceDensity)) / 2) / kTraceDensity;
  EXPECT_NEAR(L.sample({0.5, 0.5}, 10.0).coverage, expected, 2e-5);
  EXPECT_NEAR(L.sample({0.5, 0.5}, 0.0).coverage, 0.5, 2e-5);  // bilinear at the centre of level 0
}

TEST(Paint, GrisailleIsNearNeutralAndSlightlyBrown) {
  const double blue = grisaille_transmittance(450, 0.3), red = grisaille_transmittance(650, 0.3);
  EXPECT_GT(red, blue);                     // warm: the blue is absorbed more
  EXPECT_LT(red / blue, 2.0);               // but near-neutral
  EXPECT_NEAR(grisaille_transmittance(550, 1.0), 1e-3, 1e-12);
  EXPECT_LT(stain_transmittance(410), 0.2);  // the Ag plasmon band
  EXPECT_GT(stain_transmittance(600), 0.95);
}

Scene one_pane(const char* glass) {
  Scene s;
  s.site.name = "test";
  s.site.observer.latitude_deg = 50;
  Window w;
  w.name = "w";
  w.center = {0, 0, 3};
  w.came_width_mm = 0;
  w.frame = WindowFrame::from(180, 90);
  w.panes = {0};
  s.windows = {w};
  s.panes = {Pane{"w/p", glass, {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}, 0}};
  s.camera.position = w.center - 4.0 * w.frame.n;
  s.camera.look_at = w.center;
  s.camera.fov_deg = 30;
  s.fidelity.texture = false;
  return s;
}

// Sun down, sky light only (D65, the sky without a spectral shape): the pane's light is
// D65(λ) T_h(λ) /π; painted, its luminance is exactly Y(D65 T_h t)/Y(D65 T_h) of the spectral filter t.
Rgb centre_pixel(const Scene& s, const WavelengthGrid& grid, double* luminance) {
  const SceneOptics optics(s, grid, OpticsModel::full);
  Daylight night;
  night.sun = glm::normalize(glm::dvec3{0, -1, -0.2});
  PaneVisibility v;
  v.sky_view = 0.5;
  v.sky_illuminance_lux = 10000;
  const FrameLighting light = frame_lighting(optics, night, std::vector<PaneVisibility>{v});
  const CameraModel cam = CameraModel::from(s.camera, 21, 21);
  RenderFeatures f = render_features(s, {});
  const RenderedFrame frame = render_cpu(s, cam, light, f);
  const std::size_t k = frame.index(10, 10);
  EXPECT_EQ(frame.surface[k], 0);
  *luminance = frame.luminance[k];
  return {frame.rgb[3 * k], frame.rgb[3 * k + 1], frame.rgb[3 * k + 2]};
}

TEST(Paint, FullTraceAndStainTransmitTheirSpectralFilter) {
  const WavelengthGrid grid = WavelengthGrid::sampled(16);
  for (const char* glass : {"cobalt-blue", "pot-metal-amber", "clear-float"}) {
    Scene s = one_pane(glass);
    double bare = 0, traced = 0, stained = 0;
    centre_pixel(s, grid, &bare);
    s.windows[0].paint = uniform_layer(1.0, 0.0);
    centre_pixel(s, grid, &traced);
    s.windows[0].paint = uniform_layer(0.0, 1.0);
    centre_pixel(s, grid, &stained);
    // The expected ratios from the spectra directly.
    const SceneOptics optics(s, grid, OpticsModel::full);
    const auto th = optics.hemispherical_transmittance(0);
    const auto d65 = grid.project([](double nm) { return cie_d65().at(nm); });
    const auto trace = grid.project([](double nm) { return grisaille_transmittance(nm, 1.0); });
    const auto stain = grid.project([](double nm) { return stain_transmittance(nm); });
    std::vector<double> a(grid.size()), b(grid.size()), c(grid.size());
    for (std::size_t i = 0; i < grid.size(); ++i) {
      a[i] = d65[i] * th[i];
      b[i] = a[i] * trace[i];
      c[i] = a[i] * stain[i];
    }
    const double y = grid.to_xyz(a).y;
    ASSERT_GT(bare, 0) << glass;
    EXPECT_NEAR(traced / bare, grid.to_xyz(b).y / y, 2e-5 * grid.to_xyz(b).y / y + 1e-9) << glass;
    EXPECT_NEAR(stained / bare, grid.to_xyz(c).y / y, 1e-5) << glass;
    EXPECT_LT(traced / bare, 2e-3) << glass;  // a trace line is near-opaque
  }
}

TEST(Paint, SilverStainOnBlueGlassGivesGreenAndOnClearGivesYellow) {
  const WavelengthGrid grid = WavelengthGrid::sampled(16);
  double l = 0;
  Scene blue = one_pane("cobalt-blue");
  const Rgb b0 = centre_pixel(blue, grid, &l);
  blue.windows[0].paint = uniform_layer(0.0, 1.0);
  const Rgb b1 = centre_pixel(blue, grid, &l);
  std::printf("blue %.4f %.4f %.4f -> stained %.4f %.4f %.4f\n", b0.r, b0.g, b0.b, b1.r, b1.g, b1.b);
  EXPECT_GT(b0.b, b0.g);  // blue before
  EXPECT_GT(b1.g, b1.b);  // green after: the stain takes the blue, the glass the red
  Scene clear = one_pane("clear-float");
  clear.windows[0].paint = uniform_layer(0.0, 1.0);
  const Rgb c1 = centre_pixel(clear, grid, &l);
  EXPECT_GT(c1.r, 2 * c1.b);
  EXPECT_GT(c1.g, 2 * c1.b);
  // Half strength lies between.
  blue.windows[0].paint = uniform_layer(0.0, 0.5);
  const Rgb bh = centre_pixel(blue, grid, &l);
  EXPECT_LT(bh.b, b0.b);
  EXPECT_GT(bh.b, b1.b);
}

TEST(Paint, FidelityKnobTurnsItOff) {
  Scene s = one_pane("clear-float");
  s.windows[0].paint = uniform_layer(0.5, 0.0);
  EXPECT_TRUE(render_features(s, {}).paint);
  double on = 0, off = 0;
  centre_pixel(s, WavelengthGrid::sampled(16), &on);
  s.fidelity.paint = false;
  EXPECT_FALSE(render_features(s, {}).paint);
  centre_pixel(s, WavelengthGrid::sampled(16), &off);
  EXPECT_LT(on, 0.1 * off);  // density 1.5: 3 % transmitted
  EXPECT_FALSE(Fidelity::preset_named("draft").paint);
  EXPECT_TRUE(Fidelity::preset_named("balanced").paint);
}

namespace fs = std::filesystem;

std::string scene_error(const std::string& paint_line, const std::string& file_name, const std::string& bytes) {
  const fs::path dir = fs::temp_directory_path() / ("vitrail_paint_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                                    "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::create_directories(dir);
  if (!file_name.empty()) std::ofstream(dir / file_name, std::ios::binary) << bytes;
  const std::string text = "site = \"st-vitus\"\n\n[[window]]\nname = \"w\"\ncenter = [0, 0, 3]\nfacing_azimuth = 180\n"
                           "layout = \"grid\"\nwidth = 1\nheight = 1\nglass = \"cobalt-blue\"\n" + paint_line + "\n";
  std::ofstream(dir / "s.toml") << text;
  std::string out = "no error";
  try {
    load_scene(dir / "s.toml");
  } catch (const InputError& e) {
    out = e.what();
  }
  fs::remove_all(dir);
  return out;
}

TEST(Paint, BadPaintFilesNameTheSceneLineFieldAndPath) {
  const std::string missing = scene_error("paint = \"nope.png\"", "", "");
  EXPECT_NE(missing.find("s.toml:11:"), std::string::npos) << missing;
  EXPECT_NE(missing.find("paint = \"nope.png\""), std::string::npos) << missing;
  EXPECT_NE(missing.find("not found"), std::string::npos) << missing;
  const std::string garbage = scene_error("paint = \"bad.png\"", "bad.png", "this is not a png");
  EXPECT_NE(garbage.find("s.toml:11:"), std::string::npos) << garbage;
  EXPECT_NE(garbage.find("not a PNG"), std::string::npos) << garbage;
  const std::string svg = scene_error("paint = \"p.svg\"", "p.svg", "<svg/>");  // read as a drawing (core/svg_paint.h)
  EXPECT_NE(svg.find("p.svg:1:2: the paint drawing's <svg> has no viewBox"), std::string::npos) << svg;
  const std::string tiff = scene_error("paint = \"p.tif\"", "p.tif", "II*");
  EXPECT_NE(tiff.find("must be a PNG image (greyscale or RGBA) or an SVG drawing"), std::string::npos) << tiff;
  const std::string type = scene_error("paint = 3", "", "");
  EXPECT_NE(type.find("'paint' must be a string"), std::string::npos) << type;
}

TEST(Paint, BundledScenesArePainted) {
  for (const char* id : {"st-vitus", "chartres", "sainte-chapelle"}) {
    const Scene s = load_scene(data_dir() / "scenes" / (std::string(id) + ".toml"));
    int painted = 0;
    for (const Window& w : s.windows)
      if (w.paint) {
        ++painted;
        EXPECT_GT(w.paint->layer().mean_coverage, 0.02) << w.name;
        EXPECT_LT(w.paint->layer().mean_coverage, 0.3) << w.name;  // detail, not a dark veil
      }
    EXPECT_EQ(painted, static_cast<int>(s.windows.size())) << id;
  }
}

}  // namespace
}  // namespace vitrail
