// SVG window designs (core/svg_design.h, core/svg_path.h): the corpus in tests/data/svg/ with known
// pane counts, areas and glasses; the error corpus tests/data/svg/bad/ (each file's first line says the
// error it must give); export → import round trips; the bundled windows' adjacency rule.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
// GCC 12's libstdc++ <regex> trips -Wmaybe-uninitialized inside std::function at -O1 with the
// sanitizers (the asan preset), a known false positive in the library's own code, not in this file.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <regex>
#pragma GCC diagnostic pop
#include <sstream>

#include "core/data_path.h"
#include "core/error.h"
#include "core/glass.h"
#include "core/scene.h"
#include "core/glass_colour.h"
#include "core/svg_design.h"
#include "core/svg_export.h"
#include "core/svg_path.h"
#include "core/windows.h"

namespace vitrail {
namespace {

namespace fs = std::filesystem;
const fs::path kSvg = fs::path(VITRAIL_TESTS_DIR) / "data" / "svg";
constexpr double kPi = std::numbers::pi;

SvgDesign load(const std::string& name, const SvgOptions& o = {}) { return load_svg_design(kSvg / name, o); }

const DesignPane& pane(const SvgDesign& d, const std::string& id) {
  for (const DesignPane& p : d.panes)
    if (p.id == id) return p;
  ADD_FAILURE() << "no pane " << id;
  static const DesignPane none;
  return none;
}

// One viewBox unit = 1 mm, the given chord error (m).
SvgOptions in_mm(double chord_error_m = 0.001) {
  SvgOptions o;
  o.unit_m = 0.001;
  o.chord_error_m = chord_error_m;
  return o;
}

double area(const Polygon& p) { return std::abs(signed_area(p)); }
double total_area(const SvgDesign& d) {
  double a = 0;
  for (const DesignPane& p : d.panes) a += area(p.polygon);
  return a;
}

void expect_valid(const SvgDesign& d) {
  for (const DesignPane& p : d.panes) EXPECT_FALSE(polygon_problem(p.polygon)) << p.id << ": " << *polygon_problem(p.polygon);
}

TEST(SvgDesign, RectsWithNamedAndNearestGlassSeenFromInside) {
  const SvgDesign d = load("basic.svg");
  ASSERT_EQ(d.panes.size(), 2u);
  EXPECT_EQ(d.panes[0].id, "left");
  EXPECT_EQ(d.panes[1].id, "right");
  EXPECT_NEAR(area(d.panes[0].polygon), 1.0, 1e-12);
  EXPECT_NEAR(area(d.panes[1].polygon), 1.0, 1e-12);
  EXPECT_EQ(d.panes[0].glass, "cobalt-blue");
  EXPECT_EQ(d.panes[1].glass, "copper-ruby");  // #a01018, a ruby red: the nearest transmitted colour
  // The SVG is the window seen from inside: its left half (x < 500) is the +u half, its top is +v.
  EXPECT_NEAR(centroid(d.panes[0].polygon).x, 0.25, 1e-12);
  EXPECT_NEAR(centroid(d.panes[1].polygon).x, -0.25, 1e-12);
  EXPECT_NEAR(d.width_m, 1.0, 1e-12);
  EXPECT_NEAR(d.height_m, 2.0, 1e-12);
  EXPECT_NEAR(*d.panes[0].came_width_mm, 8.0, 1e-12);
  EXPECT_NEAR(*d.panes[1].came_width_mm, 12.0, 1e-12);
  ASSERT_EQ(d.colours.size(), 2u);
  EXPECT_EQ(d.colours[0].source, "data-glass");
  EXPECT_EQ(d.colours[1].source, "nearest");
  EXPECT_EQ(d.colours[1].fill, "#a01018");
  EXPECT_GT(d.colours[1].delta_e, 0.0);
  EXPECT_EQ(d.colours[1].panes, 1);
}

TEST(SvgDesign, LaterShapesPaintOverEarlierOnesAndHolesAreCut) {
  const SvgDesign d = load("overlap.svg", in_mm());
  // The ground keeps a square with a round hole, cut into two hole-free panes; the disc is whole.
  ASSERT_EQ(d.panes.size(), 3u);
  EXPECT_EQ(d.panes[0].id, "ground.1");
  EXPECT_EQ(d.panes[1].id, "ground.2");
  EXPECT_EQ(d.panes[2].id, "disc");
  EXPECT_EQ(d.holes_split, 1);
  expect_valid(d);
  const Polygon& disc = pane(d, "disc").polygon;
  // Chord error: every vertex on the circle, every chord's midpoint within 1 mm of it.
  double worst = 0;
  for (std::size_t i = 0; i < disc.size(); ++i) {
    EXPECT_NEAR(std::hypot(disc[i].x, disc[i].y), 0.25, 1e-12);
    const glm::dvec2 m = (disc[i] + disc[(i + 1) % disc.size()]) / 2.0;
    worst = std::max(worst, 0.25 - std::hypot(m.x, m.y));
  }
  EXPECT_LE(worst, 0.001);
  EXPECT_GT(worst, 0.0003);  // not needlessly fine either
  EXPECT_NEAR(area(disc), kPi * 0.0625, 2 * kPi * 0.25 * 0.001);
  EXPECT_NEAR(total_area(d), 1.0, 3e-8);  // the pieces tile the square (to the 10 nm grid along the disc)
  EXPECT_EQ(pane(d, "ground.1").glass, "cobalt-blue");
  EXPECT_EQ(pane(d, "disc").glass, "copper-ruby");
}

TEST(SvgDesign, ChordErrorKnobBoundsTheFlattening) {
  const SvgDesign fine = load("overlap.svg", in_mm(1e-4));
  const SvgDesign coarse = load("overlap.svg", in_mm(1e-2));
  const Polygon& f = pane(fine, "disc").polygon;
  const Polygon& c = pane(coarse, "disc").polygon;
  EXPECT_GT(f.size(), 3 * c.size());
  for (const Polygon* p : {&f, &c}) {
    const double tol = p == &f ? 1e-4 : 1e-2;
    for (std::size_t i = 0; i < p->size(); ++i) {
      const glm::dvec2 m = ((*p)[i] + (*p)[(i + 1) % p->size()]) / 2.0;
      EXPECT_LE(0.25 - std::hypot(m.x, m.y), tol);
    }
  }
}

TEST(SvgDesign, FillRuleGivesHoles) {
  const SvgDesign d = load("fill_rule.svg", in_mm());
  double frame = 0, solid = 0;
  int frame_pieces = 0;
  for (const DesignPane& p : d.panes) {
    if (p.id.rfind("frame.", 0) == 0) frame += area(p.polygon), ++frame_pieces;
    if (p.id == "solid") solid = area(p.polygon);
  }
  EXPECT_EQ(frame_pieces, 2);
  EXPECT_NEAR(frame, 0.75, 1e-9);
  EXPECT_NEAR(solid, 1.0, 1e-12);
  expect_valid(d);
}

TEST(SvgDesign, GroupAndShapeTransformsApply) {
  const SvgDesign d = load("transforms.svg");
  ASSERT_EQ(d.panes.size(), 5u);
  EXPECT_NEAR(area(pane(d, "moved").polygon), 0.01, 1e-12);
  EXPECT_NEAR(area(pane(d, "turned").polygon), 0.01, 1e-12);
  EXPECT_NEAR(area(pane(d, "skewed").polygon), 0.01, 1e-12);
  EXPECT_NEAR(area(pane(d, "scaled").polygon), 0.06, 1e-12);
  EXPECT_NEAR(area(pane(d, "tri").polygon), 0.005, 1e-12);
  // moved: user (150, 150) → u = −(150 − 500) mm, v = −(150 − 500) mm.
  EXPECT_NEAR(centroid(pane(d, "moved").polygon).x, 0.35, 1e-12);
  EXPECT_NEAR(centroid(pane(d, "moved").polygon).y, 0.35, 1e-12);
  // turned: (250, 50) rotated 45° about (50, 50) is (50 + 200/√2, 50 + 200/√2), then +100.
  const double t = 150 + 200 / std::sqrt(2.0);
  EXPECT_NEAR(centroid(pane(d, "turned").polygon).x, -(t - 500) / 1000, 1e-12);
  EXPECT_NEAR(centroid(pane(d, "turned").polygon).y, -(t - 500) / 1000, 1e-12);
  // skewX(30): the top edge (y = 0) stays, the bottom edge shifts by 100 tan 30°.
  EXPECT_NEAR(centroid(pane(d, "skewed").polygon).x, -(150 + 50 * std::tan(kPi / 6) - 500) / 1000, 1e-12);
  for (const DesignPane& p : d.panes) EXPECT_EQ(p.glass, "cobalt-blue");  // inherited data-glass
}

TEST(SvgDesign, CurvesAndArcsRelativeAndAbsolute) {
  const double tol = 0.001;
  const SvgDesign d = load("curves.svg");
  ASSERT_EQ(d.panes.size(), 5u);
  expect_valid(d);
  const double r = 0.2;
  const double disc = area(pane(d, "disc").polygon);
  EXPECT_LE(disc, kPi * r * r);
  EXPECT_GE(disc, kPi * r * r - 2 * kPi * r * tol);
  // S reflects the previous control point: the lens is symmetric about x = 750 (u = 0.25).
  EXPECT_NEAR(centroid(pane(d, "lens").polygon).x, 0.25, 1e-9);
  EXPECT_NEAR(centroid(pane(d, "lens").polygon).y, 0.2, 1e-9);  // and about y = 300
  // Q then T: the two bulges (2/3 · 200 · 50 mm² each) cancel, leaving the 400 × 300 mm rectangle.
  EXPECT_NEAR(area(pane(d, "wave").polygon), 0.12, 2e-4);
  EXPECT_NEAR(area(pane(d, "rounded").polygon), 0.12 - (4 - kPi) * 0.05 * 0.05, 4 * 0.5 * kPi * 0.05 * tol);
  EXPECT_NEAR(area(pane(d, "oval").polygon), kPi * 0.25 * 0.15, 2 * kPi * 0.25 * tol);
}

TEST(SvgDesign, GlassFromColourTableThenNearest) {
  SvgOptions o;
  o.unit_m = 0.01;
  o.colors = {{"#1F3FA0", "cobalt-blue"}, {"navy", "manganese-purple"}};
  const SvgDesign d = load("colors.svg", o);
  ASSERT_EQ(d.panes.size(), 3u);
  EXPECT_EQ(pane(d, "a").glass, "cobalt-blue");
  EXPECT_EQ(pane(d, "b").glass, "manganese-purple");
  EXPECT_FALSE(d.came_width_mm);  // no strokes
  EXPECT_EQ(d.colours[0].source, "colors");
  EXPECT_EQ(d.colours[1].source, "colors");
  EXPECT_EQ(d.colours[1].fill, "#000080");
  EXPECT_EQ(d.colours[2].source, "nearest");
  // The nearest glass is the argmin of CIEDE2000 over the library.
  const std::string c = pane(d, "c").glass;
  const Rgb fill = *parse_css_colour("#e8c020");
  const auto decode = [](double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); };
  const Lab lab = xyz_to_lab(linear_srgb_to_xyz({decode(fill.r), decode(fill.g), decode(fill.b)}), linear_srgb_to_xyz({1, 1, 1}));
  EXPECT_NEAR(d.colours[2].delta_e, ciede2000(lab, glass_lab_d65(c)), 1e-9);
  for (const Glass& g : bundled_glasses()) EXPECT_LE(d.colours[2].delta_e, ciede2000(lab, glass_lab_d65(g.id)) + 1e-12) << g.id;
}

TEST(SvgDesign, EveryGlassColourFindsItself) {
  for (const Glass& g : bundled_glasses()) {
    const Rgb c = glass_srgb_d65(g.id);
    const GlassMatch m = nearest_glass(c);
    EXPECT_EQ(m.glass, g.id) << css_hex(c) << " dE " << m.delta_e;
  }
}

TEST(SvgDesign, CssColours) {
  EXPECT_EQ(css_hex(*parse_css_colour("#abc")), "#aabbcc");
  EXPECT_EQ(css_hex(*parse_css_colour("rgb(255, 0, 128)")), "#ff0080");
  EXPECT_EQ(css_hex(*parse_css_colour("rgb(100%, 0%, 50%)")), "#ff0080");
  EXPECT_EQ(css_hex(*parse_css_colour("Navy")), "#000080");
  EXPECT_FALSE(parse_css_colour("#abcd"));
  EXPECT_FALSE(parse_css_colour("rgb(1, 2)"));
  EXPECT_FALSE(parse_css_colour("blu"));
}

TEST(SvgPath, TransformGrammar) {
  const svg::Affine m = svg::parse_transform("translate(10,20) scale(2) rotate(90)");
  const glm::dvec2 p = m.apply({1, 0});  // rotate: (0, 1); scale: (0, 2); translate: (10, 22)
  EXPECT_NEAR(p.x, 10, 1e-12);
  EXPECT_NEAR(p.y, 22, 1e-12);
  EXPECT_NEAR(svg::parse_transform("skewY(45)").apply({1, 0}).y, 1, 1e-12);
  EXPECT_NEAR(svg::parse_transform("matrix(1 2 3 4 5 6)").apply({1, 1}).y, 2 + 4 + 6, 1e-12);
  EXPECT_THROW(svg::parse_transform("rotate(1 2)"), svg::SvgSyntaxError);
  EXPECT_THROW(svg::parse_transform("scale(1"), svg::SvgSyntaxError);
  EXPECT_THROW(svg::parse_transform("scale 1"), svg::SvgSyntaxError);
}

TEST(SvgPath, PathGrammarEdges) {
  // Implicit linetos after a moveto, numbers without separators ("-5-5", ".5.5"), exponents.
  const auto s = svg::flatten_path("m0 0 10 0 0 10-5-5 .5.5 1e1 0z", {}, 1e-3);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_TRUE(s[0].closed);
  ASSERT_EQ(s[0].points.size(), 6u);
  EXPECT_EQ(s[0].points[3], glm::dvec2(5, 5));
  EXPECT_EQ(s[0].points[4], glm::dvec2(5.5, 5.5));
  EXPECT_EQ(s[0].points[5], glm::dvec2(15.5, 5.5));
  // Compact arc flags ("a1 1 0 011 0").
  EXPECT_NO_THROW(svg::flatten_path("M0 0a1 1 0 011 0z", {}, 1e-3));
  try {
    svg::flatten_path("M0 0 L 1 1 Q 2", {}, 1e-3);
    ADD_FAILURE();
  } catch (const svg::SvgSyntaxError& e) {
    EXPECT_EQ(e.offset, 14u);
    EXPECT_EQ(std::string(e.what()), "expected a curve control y at the end");
  }
  EXPECT_THROW(svg::flatten_path("L 1 1", {}, 1e-3), svg::SvgSyntaxError);
  EXPECT_THROW(svg::flatten_path("M 1 1 X 2 2", {}, 1e-3), svg::SvgSyntaxError);
  EXPECT_THROW(svg::flatten_path("M 1 1 Z 3", {}, 1e-3), svg::SvgSyntaxError);
  // An arc to 1e300 overflows its radii: refused, not cast from NaN (CI's fuzz_svg found it, stop 19).
  try {
    svg::flatten_path("M60,0 A5 5 0 0 1 60 01e300z", {}, 1e-3);
    ADD_FAILURE();
  } catch (const svg::SvgSyntaxError& e) {
    EXPECT_EQ(e.offset, 6u);
    EXPECT_NE(std::string(e.what()).find("an arc too large to draw"), std::string::npos) << e.what();
  }
}

// Each bad file's first line is "<!-- expect: REGEX -->"; the error must match it (file:line:col).
TEST(SvgDesign, BadCorpusGivesLocatedErrors) {
  int n = 0;
  for (const auto& entry : fs::directory_iterator(kSvg / "bad")) {
    std::ifstream in(entry.path());
    std::string first;
    std::getline(in, first);
    const std::smatch m = [&] {
      std::smatch mm;
      std::regex_search(first, mm, std::regex("<!-- expect: (.*) -->"));
      return mm;
    }();
    ASSERT_EQ(m.size(), 2u) << entry.path();
    try {
      load_svg_design(entry.path(), {});
      ADD_FAILURE() << entry.path() << ": no error";
    } catch (const InputError& e) {
      EXPECT_TRUE(std::regex_search(e.what(), std::regex(m[1].str()))) << entry.path().filename() << "\n  got:    " << e.what()
                                                                        << "\n  expect: " << m[1].str();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    }
    ++n;
  }
  EXPECT_GE(n, 12);
}

// --- export → import ---------------------------------------------------------------------------

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("vitrail_svg_" + name + "_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

SvgDesign round_trip(const Scene& s, const Window& w) {
  std::vector<ExportPane> panes;
  for (int k : w.panes) {
    const Pane& p = s.panes[static_cast<std::size_t>(k)];
    panes.push_back({p.id.substr(w.name.size() + 1), p.glass, &p.polygon});
  }
  return parse_svg_design(design_svg(panes, w.came_width_mm, w.name), w.name + ".svg", {});
}

void expect_same_panes(const Scene& s, const Window& w, const SvgDesign& d) {
  ASSERT_EQ(d.panes.size(), w.panes.size()) << w.name;
  for (std::size_t i = 0; i < w.panes.size(); ++i) {
    const Pane& p = s.panes[static_cast<std::size_t>(w.panes[i])];
    EXPECT_EQ(w.name + "/" + d.panes[i].id, p.id);
    EXPECT_EQ(d.panes[i].glass, p.glass);
    ASSERT_EQ(d.panes[i].polygon.size(), p.polygon.size()) << p.id;
    for (std::size_t k = 0; k < p.polygon.size(); ++k) {
      EXPECT_NEAR(d.panes[i].polygon[k].x, p.polygon[k].x, 1e-6) << p.id;
      EXPECT_NEAR(d.panes[i].polygon[k].y, p.polygon[k].y, 1e-6) << p.id;
    }
  }
  ASSERT_TRUE(d.came_width_mm);
  EXPECT_NEAR(*d.came_width_mm, w.came_width_mm, 1e-9);
}

TEST(SvgDesign, ExportOfGeneratedWindowsReimportsToTheSamePanes) {
  const fs::path dir = temp_dir("gen");
  std::ofstream(dir / "s.toml") << R"(site = "chartres"
[[window]]
name = "l"
center = [0, -5, 8]
facing_azimuth = 180
layout = "lancet"
width = 2.6
height = 9
rows = 5
columns = 3
came_width = 9
glasses = ["cobalt-blue", "copper-ruby", "pot-metal-amber"]
[[window]]
name = "r"
center = [0, -5, 20]
facing_azimuth = 180
layout = "rose"
radius = 5
rings = 3
petals = 16
glasses = ["cobalt-blue", "copper-ruby"]
[[window]]
name = "g"
center = [5, -5, 8]
facing_azimuth = 180
layout = "grid"
width = 1
height = 2
came_width = 0
glass = "clear-float"
)";
  const Scene s = load_scene(dir / "s.toml");
  for (const Window& w : s.windows) expect_same_panes(s, w, round_trip(s, w));
  fs::remove_all(dir);
}

TEST(SvgDesign, SvgWindowInAScene) {
  const fs::path dir = temp_dir("scene");
  fs::copy_file(kSvg / "overlap.svg", dir / "overlap.svg");
  fs::copy_file(kSvg / "colors.svg", dir / "colors.svg");
  std::ofstream(dir / "s.toml") << R"(site = "chartres"
[[window]]
name = "o"
center = [0, -5, 8]
facing_azimuth = 180
svg = "overlap.svg"
width = 2.0
chord_error = 0.5
[[window]]
name = "c"
center = [0, -5, 8]
facing_azimuth = 180
svg = "colors.svg"
units = "cm"
came_width = 6
[window.colors]
"#1f3fa0" = "chromium-green"
)";
  const Scene s = load_scene(dir / "s.toml");
  ASSERT_EQ(s.windows.size(), 2u);
  const Window& o = s.windows[0];
  EXPECT_EQ(o.layout, "svg");
  ASSERT_EQ(o.panes.size(), 3u);
  EXPECT_EQ(s.panes[0].id, "o/ground.1");
  double a = 0;
  for (int k : o.panes) a += area(s.panes[static_cast<std::size_t>(k)].polygon);
  EXPECT_NEAR(a, 4.0, 1e-8);  // width 2 m: the 1000-unit square is 2 m wide
  EXPECT_DOUBLE_EQ(o.came_width_mm, 8.0);  // no strokes: the default
  ASSERT_TRUE(o.design);
  EXPECT_EQ(o.design->holes_split, 1);
  const Window& c = s.windows[1];
  EXPECT_EQ(s.panes[static_cast<std::size_t>(c.panes[0])].glass, "chromium-green");
  EXPECT_NEAR(area(s.panes[static_cast<std::size_t>(c.panes[0])].polygon), 1.0, 1e-12);  // 100 cm squares
  EXPECT_DOUBLE_EQ(c.came_width_mm, 6.0);
  // An imported design exports and re-imports to the same panes too.
  expect_same_panes(s, o, round_trip(s, o));
  fs::remove_all(dir);
}

TEST(SvgDesign, SceneKeyErrors) {
  const fs::path dir = temp_dir("errors");
  fs::copy_file(kSvg / "basic.svg", dir / "basic.svg");
  const std::string head = "site = \"chartres\"\n[[window]]\nname = \"w\"\ncenter = [0, -5, 8]\nfacing_azimuth = 180\n";
  const auto error_of = [&](const std::string& rest) -> std::string {
    std::ofstream(dir / "s.toml") << head << rest;
    try {
      load_scene(dir / "s.toml");
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_NE(error_of("svg = \"nowhere.svg\"\n").find("s.toml:6:7: svg design"), std::string::npos);
  EXPECT_NE(error_of("svg = \"basic.svg\"\nlayout = \"grid\"\n").find("give either a layout or an svg design"), std::string::npos);
  EXPECT_NE(error_of("svg = \"basic.svg\"\nwidth = 1\nunits = \"mm\"\n").find("s.toml:8:9: [[window]] 'w': give width/height or units"),
            std::string::npos);
  EXPECT_NE(error_of("svg = \"basic.svg\"\nunits = \"furlong\"\n").find("units 'furlong'"), std::string::npos);
  EXPECT_NE(error_of("svg = \"basic.svg\"\nwidth = 1\nheight = 1\n").find("does not keep the viewBox's aspect"), std::string::npos);
  EXPECT_NE(error_of("svg = \"basic.svg\"\n[window.colors]\n\"#12345\" = \"cobalt-blue\"\n").find("s.toml:8:1: colour '#12345'"),
            std::string::npos);
  EXPECT_NE(error_of("svg = \"basic.svg\"\n[window.colors]\n\"#123456\" = \"cobalt-bleu\"\n").find("unknown glass 'cobalt-bleu'"),
            std::string::npos);
  EXPECT_NE(error_of("svg = \"basic.svg\"\nglass = \"cobalt-blue\"\n").find("takes its glasses from the design"), std::string::npos);
  EXPECT_NE(error_of("svg = \"basic.svg\"\nrows = 3\n").find("unknown key 'rows'"), std::string::npos);
  // The design's own errors name the SVG file.
  std::ofstream(dir / "bad.svg") << "<svg viewBox=\"0 0 1 1\" width=\"1m\" height=\"1m\">\n<path d=\"M0 0 L1\" fill=\"red\"/></svg>";
  EXPECT_NE(error_of("svg = \"bad.svg\"\n").find("bad.svg:2:17: path data: expected a lineto y"), std::string::npos)
      << error_of("svg = \"bad.svg\"\n");
  fs::remove_all(dir);
}

// --- the bundled windows -------------------------------------------------------------------------

// Whether panes a and b share a stretch of border: the midpoint of one of a's edges (longer than 5 mm)
// lies on b's border. `b_lo`, `b_hi`: b's bounds, to skip the midpoints far from it.
bool adjacent(const Polygon& a, const Polygon& b, glm::dvec2 b_lo, glm::dvec2 b_hi) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    const glm::dvec2 p = a[i], q = a[(i + 1) % a.size()], m = (p + q) / 2.0;
    if (m.x < b_lo.x - 1e-5 || m.x > b_hi.x + 1e-5 || m.y < b_lo.y - 1e-5 || m.y > b_hi.y + 1e-5) continue;
    if (std::hypot(q.x - p.x, q.y - p.y) < 0.005) continue;
    if (distance_to_border(b, m) < 1e-5) return true;
  }
  return false;
}

// Andrew's monotone chain: the convex hull of the points, counter-clockwise.
Polygon convex_hull(std::vector<glm::dvec2> p) {
  std::sort(p.begin(), p.end(), [](glm::dvec2 a, glm::dvec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  Polygon h(2 * p.size());
  std::size_t k = 0;
  const auto cross = [](glm::dvec2 o, glm::dvec2 a, glm::dvec2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); };
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

TEST(BundledDesigns, AdjacentPanesDifferInGlassAndFillTheOpening) {
  int svg_windows = 0;
  for (const char* name : {"st-vitus", "chartres", "sainte-chapelle"}) {
    const Scene s = load_scene(data_dir() / "scenes" / (std::string(name) + ".toml"));
    for (const Window& w : s.windows) {
      if (w.layout != "svg") continue;
      ++svg_windows;
      std::vector<const Pane*> panes;
      std::vector<std::pair<glm::dvec2, glm::dvec2>> box;
      for (int k : w.panes) {
        const Pane& p = s.panes[static_cast<std::size_t>(k)];
        panes.push_back(&p);
        glm::dvec2 lo = p.polygon[0], hi = lo;
        for (glm::dvec2 q : p.polygon) lo = glm::min(lo, q), hi = glm::max(hi, q);
        box.emplace_back(lo, hi);
      }
      // The panes fill the (convex) opening without gaps or overlaps.
      std::vector<glm::dvec2> all;
      double sum = 0;
      for (const Pane* p : panes) {
        all.insert(all.end(), p->polygon.begin(), p->polygon.end());
        sum += area(p->polygon);
      }
      const double hull = area(convex_hull(all));
      EXPECT_NEAR(sum / hull, 1.0, 2e-3) << name << "/" << w.name;
      int pairs = 0;
      for (std::size_t i = 0; i < panes.size(); ++i)
        for (std::size_t j = i + 1; j < panes.size(); ++j) {
          if (box[i].first.x > box[j].second.x + 1e-4 || box[j].first.x > box[i].second.x + 1e-4 ||
              box[i].first.y > box[j].second.y + 1e-4 || box[j].first.y > box[i].second.y + 1e-4)
            continue;
          // Pieces of one shape ("id.1", "id.2") were cut apart by the import, not by the designer.
          const std::string a = panes[i]->id.substr(0, panes[i]->id.rfind('.')), b = panes[j]->id.substr(0, panes[j]->id.rfind('.'));
          if (a == b && panes[i]->id.find('.') != std::string::npos) continue;
          if (!adjacent(panes[i]->polygon, panes[j]->polygon, box[j].first, box[j].second) &&
              !adjacent(panes[j]->polygon, panes[i]->polygon, box[i].first, box[i].second))
            continue;
          ++pairs;
          EXPECT_NE(panes[i]->glass, panes[j]->glass) << name << ": " << panes[i]->id << " and " << panes[j]->id;
        }
      EXPECT_GT(pairs, static_cast<int>(panes.size()) / 2) << w.name;  // the test sees the neighbours
      EXPECT_GE(panes.size(), 40u) << w.name;  // a design, not a checkerboard
    }
  }
  EXPECT_GE(svg_windows, 20);
}

}  // namespace
}  // namespace vitrail
