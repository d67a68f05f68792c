// The time-lapse charts (app/charts.h): SVG structure, labels, escaping, the heat map's pixels and size,
// determinism, and the temp-and-rename rule.
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "app/chart_common.h"
#include "app/charts.h"
#include "app/raster.h"
#include "core/data_path.h"
#include "core/error.h"
#include "core/glass.h"
#include "core/scene.h"
#include "core/glass_colour.h"
#include "tests/support/png_decode.h"

namespace vitrail::app {
namespace {

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (auto pos = s.find(what); pos != std::string::npos; pos = s.find(what, pos + what.size())) ++n;
  return n;
}

// Enough of an XML check: every element closes in order, every '&' starts an entity, quotes pair up.
::testing::AssertionResult well_formed(const std::string& s) {
  if (s.rfind("<?xml", 0) != 0 && s.rfind("<svg", 0) != 0) return ::testing::AssertionFailure() << "no <?xml / <svg start";
  std::vector<std::string> open;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '&') {
      static const char* const kEntities[] = {"&amp;", "&lt;", "&gt;", "&quot;", "&apos;"};
      if (std::none_of(std::begin(kEntities), std::end(kEntities), [&](const char* e) { return s.compare(i, std::strlen(e), e) == 0; })) {
        return ::testing::AssertionFailure() << "bare & at " << i;
      }
    }
    if (s[i] == '>' ) return ::testing::AssertionFailure() << "stray > at " << i;
    if (s[i] != '<') continue;
    const std::size_t end = s.find('>', i);
    if (end == std::string::npos) return ::testing::AssertionFailure() << "unclosed < at " << i;
    const std::string tag = s.substr(i + 1, end - i - 1);
    if (std::count(tag.begin(), tag.end(), '"') % 2 != 0) return ::testing::AssertionFailure() << "odd quotes in <" << tag << ">";
    if (tag.find('<') != std::string::npos) return ::testing::AssertionFailure() << "< inside <" << tag << ">";
    i = end;
    if (tag.front() == '?' || tag.front() == '!') continue;
    if (tag.front() == '/') {
      if (open.empty() || open.back() != tag.substr(1)) return ::testing::AssertionFailure() << "unbalanced </" << tag.substr(1) << ">";
      open.pop_back();
    } else if (tag.back() != '/') {
      open.push_back(tag.substr(0, tag.find_first_of(" \n\t")));
    }
  }
  if (!open.empty()) return ::testing::AssertionFailure() << "<" << open.back() << "> never closed";
  if (open.empty() && s.find("</svg>") == std::string::npos) return ::testing::AssertionFailure() << "no </svg>";
  return ::testing::AssertionSuccess();
}

// "nan" or "inf" as printed numbers ("-nan", ",inf"), not inside words ("luminance").
bool has_nan_or_inf(const std::string& text) {
  std::string s = text;
  for (char& ch : s) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  for (const char* bad : {"nan", "inf"}) {
    for (auto pos = s.find(bad); pos != std::string::npos; pos = s.find(bad, pos + 1)) {
      if (pos == 0 || !std::isalpha(static_cast<unsigned char>(s[pos - 1]))) return true;
    }
  }
  return false;
}

// Not "p" + std::to_string(i): GCC 12 warns (-Wrestrict) on that, a known false positive.
std::string id(std::string prefix, long long i) { return prefix += std::to_string(i); }

ChartContext day() {
  ChartContext c;
  c.site = "St. Vitus Cathedral, Prague";
  c.date = "2026-06-21";
  c.zone = "Europe/Prague";
  for (double h = 4.0; h <= 22.0; h += 0.5) c.hours.push_back(h);
  c.sunrise_h = 4.88;
  c.transit_h = 13.12;
  c.sunset_h = 21.25;
  c.day_state = "normal";
  return c;
}

std::vector<PaneCurve> constant_panes(const ChartContext& c, std::vector<double> values, const std::string& window = "north",
                                      const std::string& glass = "blue") {
  std::vector<PaneCurve> panes;
  for (std::size_t i = 0; i < values.size(); ++i) {
    panes.push_back({id("p", i), glass, window, std::vector<double>(c.hours.size(), values[i])});
  }
  return panes;
}

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / (id("vitrail-charts-", ::getpid()) + "-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string read_all(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(PanesSvg, WellFormedWithTitleNamingSiteDateAndZone) {
  const ChartContext c = day();
  const std::string svg = panes_svg(c, constant_panes(c, {10, 20, 30}));
  EXPECT_TRUE(well_formed(svg));
  EXPECT_NE(svg.find("<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\""), std::string::npos);
  const auto title = svg.substr(svg.find("<title>"), svg.find("</title>") - svg.find("<title>"));
  EXPECT_NE(title.find("St. Vitus Cathedral, Prague"), std::string::npos) << title;
  EXPECT_NE(title.find("2026-06-21"), std::string::npos) << title;
  EXPECT_NE(title.find("Europe/Prague"), std::string::npos) << title;
  EXPECT_NE(svg.find("local time (h, Europe/Prague)"), std::string::npos);
  EXPECT_NE(svg.find("luminance (cd/m²)"), std::string::npos);
}

TEST(PanesSvg, OnePolylinePerPaneUpTo24) {
  const ChartContext c = day();
  EXPECT_EQ(count(panes_svg(c, constant_panes(c, {1, 2, 3})), "<polyline"), 3u);
  EXPECT_EQ(count(panes_svg(c, constant_panes(c, std::vector<double>(24, 5.0))), "<polyline"), 24u);
  const std::string one = panes_svg(c, constant_panes(c, {7}));
  EXPECT_EQ(count(one, "<polyline"), 1u);
  // One point per instant.
  const auto points = one.substr(one.find("points=\""));
  EXPECT_EQ(count(points.substr(0, points.find("\">")), ","), c.hours.size());
}

// The value of attribute `name` in the first element at or after `from`.
std::string attribute(const std::string& s, const std::string& name, std::size_t from = 0) {
  const std::size_t at = s.find(" " + name + "=\"", from);
  if (at == std::string::npos) return "";
  const std::size_t start = at + name.size() + 3;
  return s.substr(start, s.find('"', start) - start);
}

// Each `<g class="panel" …>…</g>` of a panes.svg.
std::vector<std::string> panels(const std::string& svg) {
  std::vector<std::string> out;
  for (auto pos = svg.find("<g class=\"panel\""); pos != std::string::npos; pos = svg.find("<g class=\"panel\"", pos + 1)) {
    out.push_back(svg.substr(pos, svg.find("</g>", pos) - pos));
  }
  return out;
}

// The y of the first point of the first polyline of a panel, relative to the panel's plot top.
double first_point_y_in_panel(const std::string& panel) {
  const double top = std::stod(attribute(panel, "y", panel.find("<rect")));
  const std::string points = attribute(panel, "points", panel.find("<polyline"));
  return std::stod(points.substr(points.find(',') + 1)) - top;
}

TEST(PanesSvg, WindowsOfMoreThan24PanesDrawTheMedianOfEachGlassOverItsBand) {
  const ChartContext c = day();
  // north: 25 blue panes, 20 at 100 cd/m² and 5 at 1000 (median 100, mean 280, 90th percentile 1000);
  // south: 4 red panes at 400, a line each.
  std::vector<PaneCurve> panes;
  for (int i = 0; i < 25; ++i) {
    panes.push_back({id("n", i), "blue", "north", std::vector<double>(c.hours.size(), i % 5 == 4 ? 1000.0 : 100.0)});
  }
  for (int i = 0; i < 4; ++i) panes.push_back({id("s", i), "red", "south", std::vector<double>(c.hours.size(), 400.0)});
  const std::string svg = panes_svg(c, panes);
  EXPECT_TRUE(well_formed(svg));
  const std::vector<std::string> p = panels(svg);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(count(p[0], "<polyline"), 1u);
  EXPECT_EQ(count(p[0], "<polygon class=\"band\""), 1u);
  EXPECT_NE(p[0].find("blue: median of 25 panes"), std::string::npos);
  EXPECT_EQ(count(p[1], "<polyline"), 4u);
  EXPECT_EQ(count(p[1], "<polygon"), 0u);
  // Linear axis 0..1000 on both panels (shared): the median 100 lies a tenth up the plot, not at the
  // mean 280; the south lines at 400 four tenths up.
  const double ph = std::stod(attribute(p[0], "height", p[0].find("<rect")));
  EXPECT_NEAR(first_point_y_in_panel(p[0]), 0.9 * ph, 0.01);
  EXPECT_NEAR(first_point_y_in_panel(p[1]), 0.6 * ph, 0.01);
  // The band runs from the 10th percentile (100) to the 90th (1000): the plot's top edge.
  const std::string band = attribute(p[0], "points", p[0].find("<polygon"));
  const double top = std::stod(attribute(p[0], "y", p[0].find("<rect")));
  EXPECT_NEAR(std::stod(band.substr(band.find(',') + 1)), top, 0.01);
}

TEST(PanesSvg, OnePanelPerWindowWithEachPaneInItsGlassColour) {
  const ChartContext c = day();
  const Rgb cobalt = glass_srgb_d65("cobalt-blue"), ruby = glass_srgb_d65("copper-ruby"), clear = glass_srgb_d65("clear-float");
  std::vector<PaneCurve> panes = {
      {"rose/a", "cobalt-blue", "rose", std::vector<double>(c.hours.size(), 50.0), cobalt},
      {"apse/a", "copper-ruby", "apse", std::vector<double>(c.hours.size(), 50.0), ruby},
      {"rose/b", "copper-ruby", "rose", std::vector<double>(c.hours.size(), 500.0), ruby},
      {"lancet/a", "clear-float", "lancet", std::vector<double>(c.hours.size(), 5.0), clear},
  };
  const std::string svg = panes_svg(c, panes);
  EXPECT_TRUE(well_formed(svg));
  const std::vector<std::string> p = panels(svg);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(attribute(p[0], "data-window"), "rose");  // order of first appearance
  EXPECT_EQ(attribute(p[1], "data-window"), "apse");
  EXPECT_EQ(attribute(p[2], "data-window"), "lancet");
  EXPECT_NE(p[0].find(">rose · 2 panes</text>"), std::string::npos);
  // Each pane's line: its glass's colour, lightened into the band every glass shows on the dark panel.
  const std::string blue = chart::hex_colour(chart::chart_line_colour(cobalt)), red = chart::hex_colour(chart::chart_line_colour(ruby));
  EXPECT_EQ(attribute(p[0], "stroke", p[0].find("<polyline")), blue);
  EXPECT_EQ(attribute(p[0], "stroke", p[0].find("<polyline", p[0].find("<polyline") + 1)), red);
  EXPECT_EQ(attribute(p[1], "stroke", p[1].find("<polyline")), red);
  EXPECT_EQ(attribute(p[2], "stroke", p[2].find("<polyline")), chart::hex_colour(chart::chart_line_colour(clear)));
  EXPECT_NE(blue, red);
  const auto channel = [](const std::string& hex, int k) { return std::stoi(hex.substr(1 + 2 * k, 2), nullptr, 16); };
  EXPECT_GT(channel(blue, 2), channel(blue, 0) + 60);  // blue is blue
  EXPECT_GT(channel(red, 0), channel(red, 2) + 60);    // ruby is red
  // Shared axes: 50 cd/m² sits at the same height in the rose's and the apse's panel, though only the
  // rose holds the 500 that sets the top.
  EXPECT_NEAR(first_point_y_in_panel(p[0]), first_point_y_in_panel(p[1]), 1e-9);
  // The legend names every glass with its swatch once.
  EXPECT_EQ(count(svg, "<g class=\"legend\">"), 3u);
  EXPECT_NE(svg.find("copper-ruby (2 panes)</text>"), std::string::npos);
}

TEST(PanesSvg, TickLabelsOncePerRowAndColumnAndALegendThatIsNeverCut) {
  const ChartContext c = day();
  // 5 windows: 3 columns, 2 rows; 40 glasses with long names.
  std::vector<PaneCurve> panes;
  for (int i = 0; i < 40; ++i) {
    panes.push_back({id("p", i), id("a-glass-with-a-long-descriptive-name-", i), id("w", i % 5),
                     std::vector<double>(c.hours.size(), 10.0 + i)});
  }
  const std::string svg = panes_svg(c, panes);
  EXPECT_TRUE(well_formed(svg));
  EXPECT_EQ(panels(svg).size(), 5u);
  // The hour labels "12" under the bottom panel of each column (3), not under every panel (5).
  EXPECT_EQ(count(svg, "text-anchor=\"middle\">12</text>"), 3u);
  // A y tick label at the start of each row only: the plot's lowest tick "0" twice, not five times.
  EXPECT_EQ(count(svg, "text-anchor=\"end\">0</text>"), 2u);
  // All 40 glasses in the legend, inside the page.
  const double height = std::stod(attribute(svg, "height"));
  std::size_t legend = 0;
  for (auto pos = svg.find("<g class=\"legend\">"); pos != std::string::npos; pos = svg.find("<g class=\"legend\">", pos + 1), ++legend) {
    EXPECT_LT(std::stod(attribute(svg, "y", svg.find("<text", pos))), height);
    EXPECT_LE(std::stod(attribute(svg, "x", svg.find("<text", pos))) +
                  chart::text_width_px("a-glass-with-a-long-descriptive-name-10 (1 pane)", 11),
              std::stod(attribute(svg, "width")));
  }
  EXPECT_EQ(legend, 40u);
  for (int i = 0; i < 40; ++i) EXPECT_NE(svg.find(id("a-glass-with-a-long-descriptive-name-", i) + " (1 pane)"), std::string::npos) << i;
  EXPECT_EQ(svg.find(" more</text>"), std::string::npos);  // no "… and N more"
}

TEST(ChartLineColour, KeepsTheHueAndMovesLightnessIntoTheBand) {
  const Xyz white = linear_srgb_to_xyz({1, 1, 1});
  const auto lab_of = [&](const Rgb& encoded) {
    const auto dec = [](double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); };
    return xyz_to_lab(linear_srgb_to_xyz({dec(encoded.r), dec(encoded.g), dec(encoded.b)}), white);
  };
  for (const Glass& g : bundled_glasses()) {
    const Rgb in = glass_srgb_d65(g.id), out = chart::chart_line_colour(in);
    const Lab a = lab_of(in), b = lab_of(out);
    EXPECT_GE(b.l, chart::kLineMinL - 0.01) << g.id;
    EXPECT_LE(b.l, chart::kLineMaxL + 0.01) << g.id;
    if (a.l >= chart::kLineMinL && a.l <= chart::kLineMaxL) {
      EXPECT_LT(ciede2000(a, b), 0.5) << g.id;  // already in the band: kept
    }
    if (std::hypot(a.a, a.b) > 10 && std::hypot(b.a, b.b) > 5) {
      const double dh = std::remainder(std::atan2(a.b, a.a) - std::atan2(b.b, b.a), 2 * std::numbers::pi);
      EXPECT_LT(std::abs(dh), 0.1) << g.id;  // hue angle within ~6°
    }
  }
  // Black and white come out grey at the band's ends.
  EXPECT_EQ(chart::hex_colour(chart::chart_line_colour({0, 0, 0})), chart::hex_colour(chart::chart_line_colour({0.001, 0.001, 0.001})));
  const Lab k = lab_of(chart::chart_line_colour({0, 0, 0})), w = lab_of(chart::chart_line_colour({1, 1, 1}));
  EXPECT_NEAR(k.l, chart::kLineMinL, 0.5);
  EXPECT_NEAR(w.l, chart::kLineMaxL, 0.5);
  EXPECT_NEAR(std::hypot(k.a, k.b), 0.0, 0.5);
  EXPECT_EQ(chart::hex_colour({1, 0.5, 0}), "#ff8000");
}

TEST(PanesSvg, EventMarkersOnlyWhenGiven) {
  ChartContext c = day();
  const std::string with = panes_svg(c, constant_panes(c, {10}));
  EXPECT_EQ(count(with, "class=\"event sunrise\""), 1u);
  EXPECT_EQ(count(with, "class=\"event transit\""), 1u);
  EXPECT_EQ(count(with, "class=\"event sunset\""), 1u);
  EXPECT_NE(with.find("sunrise 04:53"), std::string::npos);  // 4.88 h = 04:52:48
  EXPECT_NE(with.find("sunset 21:15"), std::string::npos);
  EXPECT_NE(with.find("stroke-dasharray=\"4 3\""), std::string::npos);

  c.sunrise_h.reset();
  c.sunset_h.reset();
  c.day_state = "polar-day";
  const std::string polar = panes_svg(c, constant_panes(c, {10}));
  EXPECT_EQ(polar.find("sunrise"), std::string::npos);
  EXPECT_EQ(polar.find("sunset"), std::string::npos);
  EXPECT_EQ(count(polar, "class=\"event transit\""), 1u);
  EXPECT_NE(polar.find("polar day"), std::string::npos);
  c.transit_h.reset();
  EXPECT_EQ(panes_svg(c, constant_panes(c, {10})).find("class=\"event"), std::string::npos);
}

TEST(PanesSvg, LogScaleOnlyWhenTheSpanExceedsThreeDecades) {
  const ChartContext c = day();
  const std::string wide = panes_svg(c, constant_panes(c, {0.01, 1e5}));
  EXPECT_NE(wide.find("cd/m², log scale"), std::string::npos);
  EXPECT_NE(wide.find("10<tspan"), std::string::npos);
  const std::string narrow = panes_svg(c, constant_panes(c, {10, 5000}));  // 2.7 decades
  EXPECT_EQ(narrow.find("log scale"), std::string::npos);
  EXPECT_EQ(narrow.find("<tspan"), std::string::npos);
}

TEST(PanesSvg, NoLightNeverPrintsNanOrInf) {
  ChartContext c = day();
  c.sunrise_h.reset();
  c.transit_h.reset();
  c.sunset_h.reset();
  c.day_state = "polar-night";
  ASSERT_TRUE(has_nan_or_inf("points=\"1,-nan 2,inf\""));  // the check itself
  const std::string night = panes_svg(c, constant_panes(c, {0, 0, 0}));
  EXPECT_TRUE(well_formed(night));
  EXPECT_NE(night.find("no light"), std::string::npos);
  EXPECT_FALSE(has_nan_or_inf(night));

  ChartContext empty = c;
  empty.hours.clear();
  for (const std::string& svg : {panes_svg(empty, {}), panes_svg(empty, constant_panes(empty, {1, 2}))}) {
    EXPECT_TRUE(well_formed(svg));
    EXPECT_NE(svg.find("no light"), std::string::npos);
    EXPECT_FALSE(has_nan_or_inf(svg));
  }
  // NaN and negative luminance count as no light too.
  const std::string junk = panes_svg(c, constant_panes(c, {std::nan(""), -5.0}));
  EXPECT_NE(junk.find("no light"), std::string::npos);
  EXPECT_FALSE(has_nan_or_inf(junk));
}

TEST(Charts, AbsurdValuesStayFiniteAndTerminate) {
  // Luminance far outside [1e-9, 1e15] cd/m² and hours where +1 h is below the double's spacing.
  ChartContext c = day();
  c.hours = {1e17, 1e17, 1e17};
  c.sunrise_h = 1e300;
  std::vector<PaneCurve> panes = {{"a", "g", "w", {1e300, 1e-300, 5.0}}, {"b", "g", "w", {1e-300, 1e-300, 1e-300}}};
  const std::string svg = panes_svg(c, panes);
  EXPECT_TRUE(well_formed(svg));
  EXPECT_FALSE(has_nan_or_inf(svg));
  EXPECT_NE(svg.find("log scale"), std::string::npos);  // 5 .. 1e15 (clamped)
  const std::string sun = sunpath_svg(c, {{0.0, 90.0, 10.0}, {1e17, 270.0, 10.0}}, {{"x", 1e300}});
  EXPECT_TRUE(well_formed(sun));
  EXPECT_FALSE(has_nan_or_inf(sun));
  EXPECT_LE(count(sun, "class=\"hour\""), 49u);
}

TEST(PanesSvg, MismatchedLengthsAreRejected) {
  const ChartContext c = day();
  std::vector<PaneCurve> panes = constant_panes(c, {1});
  panes[0].luminance_cd_m2.pop_back();
  EXPECT_THROW(panes_svg(c, panes), std::invalid_argument);
  const auto dir = fresh_dir("mismatch");
  EXPECT_THROW(write_heatmap_png(dir / "h.png", c, panes), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(dir / "h.png"));
  std::filesystem::remove_all(dir);
}

TEST(Charts, EscapeXmlInEveryLabel) {
  ChartContext c = day();
  c.site = "Notre-Dame & <Saint> \"Chapelle\"";
  c.zone = "Etc/GMT+1 <test>";
  std::vector<PaneCurve> panes = constant_panes(c, {1, 2});
  panes[0].id = "a&b";
  const std::string svg = panes_svg(c, panes);
  const std::string sun = sunpath_svg(c, {{12.0, 180.0, 40.0}}, {{"west <rose> & more", 270.0}});
  for (const std::string& s : {svg, sun}) {
    EXPECT_TRUE(well_formed(s));
    EXPECT_NE(s.find("Notre-Dame &amp; &lt;Saint&gt; &quot;Chapelle&quot;"), std::string::npos);
    EXPECT_EQ(s.find("<Saint>"), std::string::npos);
    EXPECT_NE(s.find("Etc/GMT+1 &lt;test&gt;"), std::string::npos);
  }
  EXPECT_NE(svg.find("a&amp;b (blue)"), std::string::npos);
  EXPECT_NE(sun.find("west &lt;rose&gt; &amp; more (270°)"), std::string::npos);
}

std::vector<SunSample> summer_path() {
  // A plausible 21 June at 50° N: up from 04:00 (NE) to 21:00 (NW), 63.5° at 13:00.
  std::vector<SunSample> sun;
  for (double h = 0.0; h <= 24.0; h += 0.25) {
    const double x = (h - 13.0) / 8.5;
    sun.push_back({h, 180.0 + 130.0 * std::clamp(x, -1.4, 1.4), 63.5 - 70.0 * x * x});
  }
  return sun;
}

TEST(SunpathSvg, PolarLayoutNorthUpEastRight) {
  const ChartContext c = day();
  // Rim radius 260 around (380, 380): az 90 el 0 is (640, 380); az 180 el 45 is (380, 510);
  // az 90 el 30 is 2/3 of the radius east: (553.33, 380).
  const std::string svg = sunpath_svg(c, {{6.0, 90.0, 0.0}, {9.0, 90.0, 30.0}, {12.0, 180.0, 45.0}}, {});
  EXPECT_TRUE(well_formed(svg));
  EXPECT_NE(svg.find("points=\"640.00,380.00 553.33,380.00 380.00,510.00\""), std::string::npos) << svg;
  EXPECT_NE(svg.find(">N</text>"), std::string::npos);
  EXPECT_NE(svg.find(">E</text>"), std::string::npos);
  const auto title = svg.substr(svg.find("<title>"), svg.find("</title>") - svg.find("<title>"));
  EXPECT_NE(title.find("St. Vitus Cathedral, Prague, 2026-06-21 (Europe/Prague)"), std::string::npos);
  // Whole hours 6 (on the horizon itself) to 12, interpolated between the samples.
  EXPECT_EQ(count(svg, "class=\"hour\""), 7u);
}

TEST(SunpathSvg, BelowTheHorizonIsOmittedAndCutAtTheCrossing) {
  const ChartContext c = day();
  // From (80°, −10°) to (100°, +10°) the path crosses the horizon at az 90: (640, 380). The sample
  // below would sit on the rim at az 80 (636.05, 334.85) if it were drawn.
  const std::string svg = sunpath_svg(c, {{5.0, 80.0, -10.0}, {6.0, 100.0, 10.0}, {7.0, 120.0, -10.0}}, {});
  EXPECT_EQ(count(svg, "<polyline class=\"path\""), 1u);
  EXPECT_NE(svg.find("points=\"640.00,380.00 "), std::string::npos) << svg;
  EXPECT_EQ(svg.find("636.05"), std::string::npos);
  EXPECT_EQ(count(svg, "class=\"hour\""), 1u);  // only 06h is above the horizon
  EXPECT_NE(svg.find(">06h</text>"), std::string::npos);

  const std::string night = sunpath_svg(c, {{0.0, 0.0, -30.0}, {12.0, 180.0, -5.0}}, {{"east", 90.0}});
  EXPECT_TRUE(well_formed(night));
  EXPECT_EQ(night.find("class=\"path\""), std::string::npos);
  EXPECT_EQ(night.find("class=\"hour\""), std::string::npos);
  EXPECT_NE(night.find("no light"), std::string::npos);
  const std::string none = sunpath_svg(c, {}, {});
  EXPECT_TRUE(well_formed(none));
  EXPECT_NE(none.find("no light"), std::string::npos);
  EXPECT_FALSE(has_nan_or_inf(none + night));
}

TEST(SunpathSvg, OneLabelledRayPerWindowFacing) {
  const ChartContext c = day();
  const std::string svg = sunpath_svg(c, summer_path(), {{"south lancet", 180.0}, {"rose", -90.0}, {"apse", 450.0}});
  EXPECT_TRUE(well_formed(svg));
  EXPECT_EQ(count(svg, "class=\"facing\""), 3u);
  EXPECT_NE(svg.find("south lancet (180°)"), std::string::npos);
  EXPECT_NE(svg.find("rose (270°)"), std::string::npos);  // normalised
  EXPECT_NE(svg.find("apse (90°)"), std::string::npos);
  // South ray from the centre to 8 px past the rim, straight down.
  EXPECT_NE(svg.find("x1=\"380.00\" y1=\"380.00\" x2=\"380.00\" y2=\"648.00\""), std::string::npos);
  EXPECT_EQ(count(svg, "<polyline class=\"path\""), 1u);
  // Whole hours 5 … 21 with the sun up (the model's elevation is 0 at 04:54 and 21:06).
  EXPECT_EQ(count(svg, "class=\"hour\""), 17u);
}

::testing::AssertionResult labels_apart(const std::vector<FacingLabel>& labels) {
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const FacingLabel& a = labels[i];
    if (!(a.x0 < a.x1 && a.y0 < a.y1)) return ::testing::AssertionFailure() << "empty box for " << a.lines[0];
    // Outside the rim and the ray ends (260 + 8 px): the box's nearest point to the centre.
    const double nx = std::clamp(380.0, a.x0, a.x1) - 380.0, ny = std::clamp(380.0, a.y0, a.y1) - 380.0;
    if (std::hypot(nx, ny) < 268.0) return ::testing::AssertionFailure() << a.lines[0] << " reaches into the circle";
    for (std::size_t j = i + 1; j < labels.size(); ++j) {
      const FacingLabel& b = labels[j];
      if (a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1) {
        return ::testing::AssertionFailure() << "'" << a.lines[0] << "' overlaps '" << b.lines[0] << "'";
      }
    }
  }
  return ::testing::AssertionSuccess();
}

TEST(SunpathLabels, BundledScenesLabelsDoNotOverlap) {
  for (const char* name : {"st-vitus", "chartres", "sainte-chapelle"}) {
    const Scene scene = load_scene(data_dir() / "scenes" / (std::string(name) + ".toml"));
    std::vector<WindowFacing> windows;
    for (const Window& w : scene.windows) windows.push_back({w.name, w.facing_azimuth_deg});
    const std::vector<FacingLabel> labels = sunpath_labels(windows);
    EXPECT_TRUE(labels_apart(labels)) << name;
    // Every window is named exactly once.
    std::size_t lines = 0;
    for (const FacingLabel& l : labels) lines += l.lines.size() == 1 ? 1 : l.lines.size() - 1;
    EXPECT_EQ(lines, scene.windows.size()) << name;
    // The SVG's viewBox holds every box.
    const std::string svg = sunpath_svg(day(), summer_path(), windows);
    EXPECT_TRUE(well_formed(svg));
    std::istringstream box(attribute(svg, "viewBox"));
    double vx = 0, vy = 0, vw = 0, vh = 0;
    box >> vx >> vy >> vw >> vh;
    for (const FacingLabel& l : labels) {
      EXPECT_GE(l.x0, vx) << name;
      EXPECT_GE(l.y0, vy) << name;
      EXPECT_LE(l.x1, vx + vw) << name;
      EXPECT_LE(l.y1, vy + vh) << name;
    }
  }
}

TEST(SunpathLabels, SameFacingSharesALabelAndNeighboursMoveApart) {
  // Three windows facing 226° (one printed as 225.6), one at 228°, one at 136°, and a fan of 12
  // facings a degree apart around the south.
  std::vector<WindowFacing> windows = {{"west-rose", 226.0}, {"lancet-n", 225.6}, {"lancet-c", 226.2}, {"odd", 228.0}, {"se", 136.0}};
  for (int k = 0; k < 12; ++k) windows.push_back({id("fan-", k), 175.0 + k});
  const std::vector<FacingLabel> labels = sunpath_labels(windows);
  EXPECT_TRUE(labels_apart(labels));
  ASSERT_EQ(labels.size(), 15u);  // 226 (3 windows), 228, 136, 12 of the fan
  const auto group = std::find_if(labels.begin(), labels.end(), [](const FacingLabel& l) { return l.azimuth_deg == 226.0; });
  ASSERT_NE(group, labels.end());
  EXPECT_EQ(group->lines, (std::vector<std::string>{"226°:", "west-rose", "lancet-n", "lancet-c"}));
  EXPECT_EQ(std::count_if(labels.begin(), labels.end(), [](const FacingLabel& l) { return l.moved; }) > 0, true);
  // Deterministic, and drawn with a leader where moved.
  const std::string svg = sunpath_svg(day(), summer_path(), windows);
  EXPECT_EQ(svg, sunpath_svg(day(), summer_path(), windows));
  EXPECT_GT(count(svg, "class=\"facing-leader\""), 0u);
  EXPECT_EQ(count(svg, "class=\"facing\""), windows.size());
  EXPECT_EQ(count(svg, "class=\"facing-label\""), labels.size());
}

TEST(Charts, SameDataSameBytes) {
  const ChartContext c = day();
  const auto panes = constant_panes(c, {0.5, 20.0, 3e4});
  EXPECT_EQ(panes_svg(c, panes), panes_svg(c, panes));
  EXPECT_EQ(sunpath_svg(c, summer_path(), {{"s", 180.0}}), sunpath_svg(c, summer_path(), {{"s", 180.0}}));
  const auto dir = fresh_dir("determinism");
  write_heatmap_png(dir / "a.png", c, panes);
  write_heatmap_png(dir / "b.png", c, panes);
  EXPECT_EQ(read_all(dir / "a.png"), read_all(dir / "b.png"));
  EXPECT_FALSE(read_all(dir / "a.png").empty());
  std::filesystem::remove_all(dir);
}

std::vector<PaneCurve> blank_panes(std::size_t n) {
  std::vector<PaneCurve> panes(n);
  for (std::size_t i = 0; i < n; ++i) panes[i] = {id("p", static_cast<long long>(i)), "g", "w", {}};
  return panes;
}

TEST(HeatmapPng, SizeFollowsPanesAndInstants) {
  // 5 instants: 16 px cells, 80 px, widened to the 480 px minimum; 3 panes: 48 px, 160 px minimum.
  const HeatmapLayout small = heatmap_layout(blank_panes(3), 5);
  EXPECT_EQ(small.cell_w, 16);
  EXPECT_EQ(small.cell_h, 16);
  EXPECT_EQ(small.width, small.left + 480 + 112);
  EXPECT_EQ(small.height, 58 + 160 + 40);
  // 1440 instants (one a minute): 1 px columns; 100 panes: 4 px rows.
  const HeatmapLayout minute = heatmap_layout(blank_panes(100), 1440);
  EXPECT_EQ(minute.width, minute.left + 1440 + 112);
  EXPECT_EQ(minute.height, 58 + 400 + 40);
  // 73 instants (every 20 min): 13 px columns = 949 px.
  EXPECT_EQ(heatmap_layout(blank_panes(1), 73).plot_w, 949);
  EXPECT_EQ(heatmap_size({}, 0).width, heatmap_layout({}, 0).left + 480 + 112);

  ChartContext c = day();
  c.hours.resize(5);
  const auto dir = fresh_dir("size");
  write_heatmap_png(dir / "h.png", c, constant_panes(c, {1, 2, 3}));
  const vitrail::testing::DecodedPng png = vitrail::testing::decode_png(dir / "h.png");
  ASSERT_FALSE(png.rgb.empty());
  const ChartSize size = heatmap_size(constant_panes(c, {1, 2, 3}), 5);
  EXPECT_EQ(png.width, size.width);
  EXPECT_EQ(png.height, 258);
  EXPECT_EQ(png.channels, 3);
  std::filesystem::remove_all(dir);
}

TEST(HeatmapLayout, RowsGroupedByWindowEachWithALabelledBand) {
  // Windows interleaved in the input: rows come grouped, windows in order of first appearance.
  std::vector<PaneCurve> panes = {{"rose/a", "g", "rose", {}}, {"apse/a", "g", "apse", {}}, {"rose/b", "g", "rose", {}},
                                  {"apse/b", "g", "apse", {}}, {"lancet-with-a-long-name/x", "g", "lancet-with-a-long-name", {}}};
  const HeatmapLayout l = heatmap_layout(panes, 10);
  EXPECT_EQ(l.order, (std::vector<std::size_t>{0, 2, 1, 3, 4}));
  ASSERT_EQ(l.bands.size(), 3u);
  EXPECT_EQ(l.bands[0].window, "rose");
  EXPECT_EQ(l.bands[1].window, "apse");
  EXPECT_EQ(l.bands[2].window, "lancet-with-a-long-name");
  EXPECT_EQ(l.bands[0].first_row, 0u);
  EXPECT_EQ(l.bands[1].first_row, 2u);
  EXPECT_EQ(l.bands[2].rows, 1u);
  for (std::size_t b = 0; b < l.bands.size(); ++b) {
    EXPECT_GE(l.bands[b].y1 - l.bands[b].y0, kHeatmapMinBand);
    EXPECT_EQ(l.bands[b].y1 - l.bands[b].y0, std::max<int>(kHeatmapMinBand, static_cast<int>(l.bands[b].rows) * l.cell_h));
    if (b > 0) {
      EXPECT_EQ(l.bands[b].y0, l.bands[b - 1].y1 + kHeatmapGap);  // a separator between windows
    }
  }
  // The margin holds the longest window name, then the pane labels: ids without the window prefix.
  EXPECT_GE(l.window_label_x, 8 + raster::text_width("lancet-with-a-long-name", 1));
  EXPECT_GE(l.left, l.window_label_x + 10 + raster::text_width("a", 1));
  ASSERT_EQ(l.ticks.size(), 5u);
  EXPECT_EQ(l.ticks[0].label, "a");
  EXPECT_EQ(l.ticks[1].label, "b");
  EXPECT_EQ(l.ticks[4].label, "x");
  EXPECT_EQ(l.ticks[2].y, l.bands[1].y0 + l.cell_h / 2);

  // Drawn: the gap between bands is grey, each band's label has dark pixels beside the band.
  ChartContext c = day();
  c.hours.resize(10);
  for (PaneCurve& p : panes) p.luminance_cd_m2.assign(10, 100.0);
  const auto dir = fresh_dir("bands");
  write_heatmap_png(dir / "h.png", c, panes);
  const vitrail::testing::DecodedPng png = vitrail::testing::decode_png(dir / "h.png");
  ASSERT_EQ(png.width, l.width);
  auto pixel = [&](int x, int y) {
    const unsigned char* p = png.rgb.data() + (static_cast<std::size_t>(y) * static_cast<std::size_t>(png.width) + static_cast<std::size_t>(x)) * 3;
    return std::vector<int>{p[0], p[1], p[2]};
  };
  EXPECT_EQ(pixel(l.left + 20, l.bands[1].y0 - 1), (std::vector<int>{200, 200, 200}));
  EXPECT_NE(pixel(l.left + 20, l.bands[1].y0), (std::vector<int>{200, 200, 200}));
  for (const HeatmapBand& b : l.bands) {
    int dark = 0;
    for (int y = b.y0; y < b.y1; ++y)
      for (int x = 0; x < l.window_label_x; ++x) dark += pixel(x, y)[0] < 60;
    EXPECT_GT(dark, 10) << b.window;
  }
  std::filesystem::remove_all(dir);
}

TEST(HeatmapLayout, ThinRowsGetTicksEveryFewPanesNumberedInTheirWindow) {
  // 600 panes (1 px rows) in two windows of 450 and 150: a tick every 5 panes, a number every 20.
  std::vector<PaneCurve> panes;
  for (int i = 0; i < 600; ++i) panes.push_back({id("p", i), "g", i < 450 ? "big" : "small", {}});
  const HeatmapLayout l = heatmap_layout(panes, 10);
  EXPECT_EQ(l.cell_h, 1);
  ASSERT_EQ(l.bands.size(), 2u);
  EXPECT_EQ(l.ticks.size(), 450u / 5 + 150u / 5);
  EXPECT_EQ(l.ticks[0].label, "");
  EXPECT_EQ(l.ticks[3].label, "20");  // panes 5, 10, 15, 20
  EXPECT_EQ(l.ticks[3].y, l.bands[0].y0 + 19);
  EXPECT_EQ(l.ticks[90 + 3].label, "20");  // numbering restarts in the second window
  EXPECT_EQ(l.ticks[90 + 3].y, l.bands[1].y0 + 19);
  for (std::size_t k = 1; k < l.ticks.size(); ++k) EXPECT_GE(l.ticks[k].y - l.ticks[k - 1].y, 3);
}

TEST(HeatmapPng, BrighterPixelsForMoreLightAndBlackForNone) {
  ChartContext c = day();
  c.hours.resize(5);
  // Rows top to bottom: 1, 100, 10 000 cd/m², and 0.
  const auto panes = constant_panes(c, {1.0, 100.0, 1e4, 0.0});
  const HeatmapLayout l = heatmap_layout(panes, 5);
  const auto dir = fresh_dir("bright");
  write_heatmap_png(dir / "h.png", c, panes);
  const vitrail::testing::DecodedPng png = vitrail::testing::decode_png(dir / "h.png");
  ASSERT_FALSE(png.rgb.empty());
  auto pixel = [&](int row, int col) {
    const unsigned char* p = png.rgb.data() + (static_cast<std::size_t>(l.top + row * 16 + 8) * static_cast<std::size_t>(png.width) +
                                               static_cast<std::size_t>(l.left + col * 16 + 8)) * 3;
    return std::vector<int>{p[0], p[1], p[2]};
  };
  auto luma = [](const std::vector<int>& p) { return 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2]; };
  EXPECT_EQ(pixel(0, 2), (std::vector<int>{68, 1, 84}));     // viridis(0): the dimmest
  EXPECT_EQ(pixel(1, 2), (std::vector<int>{33, 145, 140}));  // viridis(0.5) = entry 127.5 ~ 128
  EXPECT_EQ(pixel(2, 2), (std::vector<int>{253, 231, 37}));  // viridis(1): the brightest
  EXPECT_EQ(pixel(3, 2), (std::vector<int>{0, 0, 0}));
  EXPECT_LT(luma(pixel(0, 0)), luma(pixel(1, 0)));
  EXPECT_LT(luma(pixel(1, 4)), luma(pixel(2, 4)));
  std::filesystem::remove_all(dir);
}

TEST(HeatmapPng, NoInstantsOrNoLightStillWritesAChart) {
  ChartContext c = day();
  const auto dir = fresh_dir("empty");
  write_heatmap_png(dir / "night.png", c, constant_panes(c, {0, 0}));
  c.hours.clear();
  write_heatmap_png(dir / "none.png", c, {});
  for (const char* name : {"night.png", "none.png"}) {
    const vitrail::testing::DecodedPng png = vitrail::testing::decode_png(dir / name);
    ASSERT_FALSE(png.rgb.empty()) << name;
    // 37 instants of 16 px: 592 px; none: the 480 px minimum.
    const bool none = std::string(name) == "none.png";
    EXPECT_EQ(png.width, none ? heatmap_size({}, 0).width : heatmap_size(constant_panes(c, {0, 0}), 37).width) << name;
    EXPECT_EQ(png.width - (none ? heatmap_layout({}, 0).left : heatmap_layout(constant_panes(c, {0, 0}), 37).left),
              (none ? 480 : 592) + 112) << name;
  }
  std::filesystem::remove_all(dir);
}

TEST(Charts, WritesThroughATemporaryNameAndRename) {
  const ChartContext c = day();
  const auto dir = fresh_dir("rename");
  write_text_file(dir / "panes.svg", "old");
  write_text_file(dir / "panes.svg", panes_svg(c, constant_panes(c, {1})));
  write_heatmap_png(dir / "heatmap.png", c, constant_panes(c, {1}));
  EXPECT_EQ(read_all(dir / "panes.svg"), panes_svg(c, constant_panes(c, {1})));
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"heatmap.png", "panes.svg"}));
  // A folder that does not exist: an InputError and nothing left behind.
  EXPECT_THROW(write_text_file(dir / "missing" / "x.svg", "x"), InputError);
  EXPECT_THROW(write_heatmap_png(dir / "missing" / "x.png", c, {}), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir / "missing"));
  // The temporary name is "<path>.tmp-<pid>": with a folder in its way the write fails and the old
  // file stays whole, where writing the final name directly would have succeeded.
  auto blocker = dir / "panes.svg";
  blocker += ".tmp-" + std::to_string(::getpid());
  std::filesystem::create_directory(blocker);
  EXPECT_THROW(write_text_file(dir / "panes.svg", "new"), InputError);
  EXPECT_EQ(read_all(dir / "panes.svg"), panes_svg(c, constant_panes(c, {1})));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace vitrail::app
