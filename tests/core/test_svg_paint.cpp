// SVG paint layers (core/svg_paint.h): colours → coverage and stain, exact-area rasterisation of fills
// and strokes, opacity and painter's order, fill-rule, the placement (a design SVG's axes, the PNG
// layer's texel order), the texel cap, the scene's `paint = "x.svg"` and the errors of broken drawings.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "core/error.h"
#include "core/paint.h"
#include "core/polygon.h"
#include "core/scene.h"
#include "core/svg_design.h"
#include "core/svg_paint.h"

namespace vitrail {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = std::numbers::pi;

// A 100 × 100 user-unit drawing over a 0.1 m square at 1 mm texels: one user unit is one texel.
PaintLayer raster(const std::string& body, glm::dvec2 lo = {-0.05, -0.05}, glm::dvec2 hi = {0.05, 0.05}) {
  const std::string text = "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 100 100\">" + body + "</svg>";
  return rasterise_svg_paint(parse_svg_paint(text, "t.svg", lo, hi, 0.001));
}

// Level 0's texel (column x, row y; row 0 the drawing's top).
double c_at(const PaintLayer& L, int x, int y) { return (L.texels[static_cast<std::size_t>(y * L.widths[0] + x)] & 0xffffu) / 65535.0; }
double s_at(const PaintLayer& L, int x, int y) { return (L.texels[static_cast<std::size_t>(y * L.widths[0] + x)] >> 16) / 65535.0; }
// Σ c over level 0, texels (the painted area where the paint is full).
double painted_area(const PaintLayer& L) { return L.mean_coverage * L.widths[0] * L.heights[0]; }

std::string error_of(const std::string& text) {
  try {
    parse_svg_paint(text, "bad.svg", {-0.05, -0.05}, {0.05, 0.05}, 0.001);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SvgPaint, BlackRectOverHalfTheExtentCoversThatHalf) {
  const PaintLayer L = raster(R"(<rect x="0" y="0" width="50" height="100" fill="black"/>)");
  ASSERT_EQ(L.widths[0], 100);
  ASSERT_EQ(L.heights[0], 100);
  for (int y : {0, 37, 99})
    for (int x : {0, 25, 49}) EXPECT_NEAR(c_at(L, x, y), 1.0, 1e-4) << x << "," << y;
  for (int y : {0, 37, 99})
    for (int x : {50, 75, 99}) EXPECT_NEAR(c_at(L, x, y), 0.0, 1e-4) << x << "," << y;
  EXPECT_NEAR(L.mean_coverage, 0.5, 0.01);  // within one texel row (1/100)
  EXPECT_NEAR(L.mean_stain, 0.0, 1e-9);
}

TEST(SvgPaint, AnEdgeInsideATexelCoversItByArea) {
  // The edge at x = 50.25: column 50 is a quarter covered (exact-area anti-aliasing, not a point sample).
  const PaintLayer L = raster(R"(<rect x="0" y="0" width="50.25" height="100"/>)");
  EXPECT_NEAR(c_at(L, 50, 40), 0.25, 0.005);
  EXPECT_NEAR(c_at(L, 51, 40), 0.0, 1e-4);
}

TEST(SvgPaint, GreyIsMattingAndYellowIsStain) {
  const PaintLayer grey = raster(R"svg(<rect width="100" height="100" fill="rgb(50%, 50%, 50%)"/>)svg");
  EXPECT_NEAR(c_at(grey, 30, 60), 0.5, 1e-4);
  EXPECT_NEAR(s_at(grey, 30, 60), 0.0, 1e-4);
  const PaintLayer yellow = raster(R"(<rect width="100" height="100" style="fill:#ffff00"/>)");
  EXPECT_NEAR(s_at(yellow, 30, 60), 1.0, 1e-4);
  EXPECT_NEAR(c_at(yellow, 30, 60), 0.0, 1e-4);
  // A darker amber: both, by the PNG rule (c = 1 − max, s = (min(R, G) − B)/max(R, G)).
  const PaintLayer amber = raster(R"(<rect width="100" height="100" fill="#cc9900"/>)");
  EXPECT_NEAR(c_at(amber, 10, 10), 1 - 0.8, 1e-4);
  EXPECT_NEAR(s_at(amber, 10, 10), 0.6 / 0.8, 1e-4);
}

TEST(SvgPaint, StrokeCoversWidthTimesLengthAndRoundCapsAddAQuarterPiWSquared) {
  const double w = 4, length = 60;
  const PaintLayer butt = raster(R"(<line x1="20" y1="30.5" x2="80" y2="30.5" stroke="black" stroke-width="4"/>)");
  EXPECT_NEAR(painted_area(butt), w * length, 1.0);
  const PaintLayer round = raster(R"(<line x1="20" y1="30.5" x2="80" y2="30.5" stroke="black" stroke-width="4" stroke-linecap="round"/>)");
  EXPECT_NEAR(painted_area(round), w * length + kPi * w * w / 4, 1.0);
  const PaintLayer square = raster(R"(<line x1="20" y1="30.5" x2="80" y2="30.5" stroke="#000" stroke-width="4" stroke-linecap="square"/>)");
  EXPECT_NEAR(painted_area(square), w * length + w * w, 1.0);
  // A diagonal trace (length 100, width 3) through many partly covered texels.
  const PaintLayer diagonal = raster(R"(<path d="M10 10 L90 70" fill="none" stroke="black" stroke-width="3"/>)");
  EXPECT_NEAR(painted_area(diagonal), 3 * 100.0, 1.0);
  // A stroked circle (r 30, width 2): the ring's area 2π r w; the fill is none.
  const PaintLayer ring = raster(R"(<circle cx="50" cy="50" r="30" fill="none" stroke="black" stroke-width="2"/>)");
  EXPECT_NEAR(painted_area(ring), 2 * kPi * 30 * 2, 1.0);
  EXPECT_NEAR(c_at(ring, 50, 50), 0.0, 1e-4);
}

TEST(SvgPaint, StrokeWidthScalesWithTheTransform) {
  const PaintLayer L = raster(R"svg(<g transform="scale(2)"><line x1="10" y1="15.25" x2="40" y2="15.25" stroke="black" stroke-width="2"/></g>)svg");
  EXPECT_NEAR(painted_area(L), 4 * 60.0, 1.0);
}

TEST(SvgPaint, OpacityScalesThePaintAndLaterShapesPaintOver) {
  for (const char* body : {R"(<rect width="100" height="100" fill="black" fill-opacity="0.5"/>)",
                           R"(<g opacity="50%"><rect width="100" height="100" fill="black"/></g>)",
                           R"(<rect width="100" height="100" style="fill:black;opacity:0.5"/>)"})
    EXPECT_NEAR(c_at(raster(body), 40, 40), 0.5, 1e-4) << body;
  // A white shape over a black one removes the paint there; a black one over it puts it back.
  const PaintLayer L = raster(R"(<rect width="100" height="100"/><rect x="20" y="20" width="20" height="20" fill="white"/>
                                  <rect x="25" y="25" width="5" height="5" fill="black"/>)");
  EXPECT_NEAR(c_at(L, 10, 10), 1.0, 1e-4);
  EXPECT_NEAR(c_at(L, 35, 35), 0.0, 1e-4);
  EXPECT_NEAR(c_at(L, 27, 27), 1.0, 1e-4);
  // Half-transparent yellow over black: source-over, c and s alike.
  const PaintLayer over = raster(R"(<rect width="100" height="100"/><rect width="100" height="100" fill="yellow" opacity="0.5"/>)");
  EXPECT_NEAR(c_at(over, 50, 50), 0.5, 1e-4);
  EXPECT_NEAR(s_at(over, 50, 50), 0.5, 1e-4);
  // The stroke paints over its own fill.
  const PaintLayer both = raster(R"(<rect x="20" y="20" width="60" height="60" fill="yellow" stroke="black" stroke-width="4"/>)");
  EXPECT_NEAR(s_at(both, 50, 50), 1.0, 1e-4);
  EXPECT_NEAR(c_at(both, 50, 50), 0.0, 1e-4);
  EXPECT_NEAR(c_at(both, 20, 50), 1.0, 1e-4);
  EXPECT_NEAR(s_at(both, 20, 50), 0.0, 1e-4);
}

TEST(SvgPaint, EvenOddMakesAHoleAndNonZeroDoesNot) {
  const std::string d = R"(d="M10 10 H90 V90 H10 Z M30 30 H70 V70 H30 Z")";
  const PaintLayer evenodd = raster("<path " + d + R"( fill-rule="evenodd"/>)");
  EXPECT_NEAR(c_at(evenodd, 50, 50), 0.0, 1e-4);
  EXPECT_NEAR(c_at(evenodd, 20, 50), 1.0, 1e-4);
  EXPECT_NEAR(painted_area(evenodd), 80 * 80 - 40 * 40, 0.5);
  const PaintLayer nonzero = raster("<path " + d + "/>");
  EXPECT_NEAR(c_at(nonzero, 50, 50), 1.0, 1e-4);
  // Inherited from a group.
  EXPECT_NEAR(c_at(raster(R"(<g fill-rule="evenodd"><path )" + d + "/></g>"), 50, 50), 0.0, 1e-4);
}

TEST(SvgPaint, TopLeftOfTheDrawingIsPlusUPlusVAsForADesign) {
  // Black in the drawing's top-left, stain in its bottom-right, on a window 0.1 m wide about (0.2, 1).
  const glm::dvec2 lo{0.15, 0.95}, hi{0.25, 1.05};
  const PaintLayer L = raster(R"(<rect width="10" height="10"/><rect x="90" y="90" width="10" height="10" fill="yellow"/>)", lo, hi);
  EXPECT_NEAR(L.sample({hi.x - 0.005, hi.y - 0.005}, 0).coverage, 1.0, 1e-3);  // the viewer's upper left
  EXPECT_NEAR(L.sample({lo.x + 0.005, hi.y - 0.005}, 0).coverage, 0.0, 1e-3);  // a flip of u would land here
  EXPECT_NEAR(L.sample({hi.x - 0.005, lo.y + 0.005}, 0).coverage, 0.0, 1e-3);  // a flip of v here
  EXPECT_NEAR(L.sample({lo.x + 0.005, lo.y + 0.005}, 0).stain, 1.0, 1e-3);
  EXPECT_NEAR(L.sample({hi.x - 0.005, hi.y - 0.005}, 0).stain, 0.0, 1e-3);
}

TEST(SvgPaint, ADesignAndItsPaintDrawingLineUp) {
  // The same off-centre shape as a design's pane and as paint: the pane's centroid is painted, the
  // mirror images of it are not.
  const std::string text = R"(<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 200 100" width="200mm" height="100mm">
    <rect width="200" height="100" fill="#2040a0"/><rect id="red" x="20" y="10" width="30" height="20" fill="#c02020"/></svg>)";
  const SvgDesign d = parse_svg_design(text, "d.svg", {});
  const auto red = std::find_if(d.panes.begin(), d.panes.end(), [](const DesignPane& p) { return p.id == "red"; });
  ASSERT_NE(red, d.panes.end());
  ASSERT_EQ(red->polygon.size(), 4u);
  glm::dvec2 centre{0};
  for (const glm::dvec2& q : red->polygon) centre += q / 4.0;
  const glm::dvec2 hi{d.width_m / 2, d.height_m / 2};
  const PaintLayer L = rasterise_svg_paint(parse_svg_paint(text, "d.svg", -hi, hi, 0.001));
  // The background rect paints a matt (c = 1 − 0.627 for #2040a0), the small one c = 1 − 0.753.
  EXPECT_NEAR(L.sample(centre, 0).coverage, 1 - 192 / 255.0, 1e-3);
  EXPECT_NEAR(L.sample({-centre.x, centre.y}, 0).coverage, 1 - 160 / 255.0, 1e-3);
  EXPECT_NEAR(L.sample({centre.x, -centre.y}, 0).coverage, 1 - 160 / 255.0, 1e-3);
}

TEST(SvgPaint, TexelsFollowTheResolutionAndTheCapCoarsensThem) {
  const std::string text = R"(<svg viewBox="0 0 10 10"><rect width="5" height="10"/></svg>)";
  const SvgPaintDrawing fine = parse_svg_paint(text, "t.svg", {0, 0}, {2, 6}, 0.001);
  EXPECT_EQ(fine.width, 2000);
  EXPECT_EQ(fine.height, 6000);
  EXPECT_FALSE(fine.coarsened);
  const SvgPaintDrawing coarse = parse_svg_paint(text, "t.svg", {0, 0}, {2, 6}, 0.004);
  EXPECT_EQ(coarse.width, 500);
  EXPECT_EQ(coarse.height, 1500);
  // 10 m × 10 m at 1 mm is 10^8 texels: coarsened uniformly until it fits.
  const SvgPaintDrawing capped = parse_svg_paint(text, "t.svg", {-5, -5}, {5, 5}, 0.001);
  EXPECT_TRUE(capped.coarsened);
  EXPECT_LE(static_cast<std::int64_t>(capped.width) * capped.height, kMaxPaintTexels);
  EXPECT_GT(static_cast<std::int64_t>(capped.width) * capped.height, kMaxPaintTexels * 99 / 100);
  EXPECT_EQ(capped.width, capped.height);
  EXPECT_NE(svg_paint_summary(capped).find("coarsened"), std::string::npos);
}

TEST(SvgPaint, BrokenDrawingsNameFileLineAndColumn) {
  const std::string head = "<svg viewBox=\"0 0 100 100\">\n";
  const std::pair<std::string, std::string> cases[] = {
      {head + "<rect width=\"10\" height=\"10\">\n</svg>", "bad.svg:3:3: XML: "},
      {"<svg>\n<rect width=\"10\" height=\"10\"/></svg>", "bad.svg:1:2: the paint drawing's <svg> has no viewBox"},
      {head + "<path d=\"M 10 10 L 20 Q\" stroke=\"black\"/></svg>", "bad.svg:2:23: path data: expected a lineto y at 'Q'"},
      {head + "<rect width=\"10\" height=\"10\" fill=\"blurple\"/></svg>", "bad.svg:2:36: fill 'blurple' is not a colour"},
      {head + "<line x2=\"10\" stroke=\"url(#g)\"/></svg>", "bad.svg:2:23: stroke 'url(#g)' is not a colour"},
      {head + "<rect width=\"10\" height=\"10\" opacity=\"half\"/></svg>", "bad.svg:2:39: opacity 'half' must be a number"},
      {head + "<rect width=\"10\" height=\"10\" stroke-linecap=\"pointy\"/></svg>", "bad.svg:2:46: stroke-linecap 'pointy'"},
      {head + "<g>\n  <text x=\"1\">Ave</text></g></svg>", "bad.svg:3:4: <text> is not painted"},
      {head + "<use href=\"#a\"/></svg>", "bad.svg:2:2: <use> is not supported"},
      {head + "<rect width=\"10\" height=\"10\" clip-path=\"url(#c)\"/></svg>", "bad.svg:2:41: clip-path is not painted"},
      {head + "<rect width=\"-1\" height=\"10\"/></svg>", "bad.svg:2:14: width must not be negative"},
      {head + "<polyline points=\"1 2 3\" stroke=\"black\"/></svg>", "bad.svg:2:19: points must be x,y pairs"},
      {head + "<rect width=\"10\" height=\"10\" transform=\"rotate(\"/></svg>", "bad.svg:2:41: transform: unclosed"},
      {head + "<line x2=\"10\" stroke=\"black\" stroke-width=\"1e300\"/></svg>", "bad.svg:2:2: the stroke is wider than any window"},
      {head + "<path d=\"M0 0 L1e300 0 1e300 1e300 Z\"/></svg>", "bad.svg:2:2: a point lies "},
  };
  for (const auto& [text, expect] : cases) {
    const std::string e = error_of(text);
    EXPECT_EQ(e.rfind(expect, 0), 0u) << "got: " << e << "\nexpected to start with: " << expect;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

std::string scene_text(const std::string& window_keys) {
  return "site = \"st-vitus\"\n\n[[window]]\nname = \"w\"\ncenter = [0, 0, 3]\nfacing_azimuth = 180\n"
         "layout = \"grid\"\nwidth = 1\nheight = 2\nrows = 1\ncolumns = 1\nglass = \"cobalt-blue\"\n" + window_keys;
}

struct TempDir {
  fs::path dir = fs::temp_directory_path() / ("vitrail_svg_paint_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
                                              ::testing::UnitTest::GetInstance()->current_test_info()->name());
  TempDir() { fs::create_directories(dir); }
  ~TempDir() { fs::remove_all(dir); }
  void write(const std::string& name, const std::string& bytes) const { std::ofstream(dir / name, std::ios::binary) << bytes; }
};

TEST(SvgPaint, SceneWithAnSvgPaintLayerLoadsAndRasterisesOverThePanes) {
  TempDir t;
  // The left half (seen from inside) traced black, over the grid window's 1 m × 2 m.
  t.write("x.svg", R"(<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 200"><rect width="50" height="200"/>
    <line x1="75" y1="0" x2="75" y2="200" stroke="yellow" stroke-width="10"/></svg>)");
  t.write("s.toml", scene_text("paint = \"x.svg\"\npaint_resolution_mm = 10\n"));
  const Scene s = load_scene(t.dir / "s.toml");
  ASSERT_TRUE(s.windows[0].paint);
  const PaintSource& src = *s.windows[0].paint;
  EXPECT_EQ(src.file().filename(), "x.svg");
  EXPECT_EQ(src.summary(), "SVG drawing, 1 fills and 1 strokes on 100 x 200 texels of 10.00 mm");
  const PaintLayer& L = src.layer();
  EXPECT_NEAR(L.mean_coverage, 0.5, 0.01);
  EXPECT_NEAR(L.mean_stain, 0.1, 0.01);
  EXPECT_NEAR(L.sample({0.3, 0.2}, 0).coverage, 1.0, 1e-3);  // u > 0: the viewer's left
  EXPECT_NEAR(L.sample({-0.3, 0.2}, 0).coverage, 0.0, 1e-3);
  EXPECT_NEAR(L.sample({-0.25, -0.9}, 0).stain, 1.0, 1e-3);
}

TEST(SvgPaint, SceneErrorsNameTheSceneOrTheDrawing) {
  TempDir t;
  const auto error = [&](const std::string& keys) {
    t.write("s.toml", scene_text(keys));
    try {
      load_scene(t.dir / "s.toml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  t.write("bad.svg", "<svg viewBox=\"0 0 1 1\">\n<circle r=\"x\"/></svg>");
  const std::string inside = error("paint = \"bad.svg\"\n");
  EXPECT_NE(inside.find("bad.svg:2:12: r 'x' must be a number"), std::string::npos) << inside;
  const std::string missing = error("paint = \"nope.svg\"\n");
  EXPECT_NE(missing.find("s.toml:13:9: paint = \"nope.svg\": '"), std::string::npos) << missing;
  EXPECT_NE(missing.find("not found or unreadable"), std::string::npos) << missing;
  const std::string jpeg = error("paint = \"x.jpg\"\n");
  EXPECT_NE(jpeg.find("must be a PNG image (greyscale or RGBA) or an SVG drawing"), std::string::npos) << jpeg;
  t.write("p.png", "");
  const std::string png_res = error("paint = \"p.png\"\npaint_resolution_mm = 2\n");
  EXPECT_NE(png_res.find("s.toml:14:"), std::string::npos) << png_res;
  EXPECT_NE(png_res.find("applies to an SVG paint layer"), std::string::npos) << png_res;
  t.write("ok.svg", "<svg viewBox=\"0 0 1 1\"/>");
  EXPECT_NE(error("paint = \"ok.svg\"\npaint_resolution_mm = 0\n").find("paint_resolution_mm must be in [0.1, 100] mm"), std::string::npos);
  EXPECT_NE(error("paint_resolution_mm = 2\n").find("without paint"), std::string::npos);
  EXPECT_EQ(error("paint = \"ok.svg\"\n"), "no error");
}

}  // namespace
}  // namespace vitrail
