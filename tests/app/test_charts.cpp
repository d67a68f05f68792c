// The time-lapse charts (app/charts.h): SVG structure, labels, escaping, the heat map's pixels and size,
// determinism, and the temp-and-rename rule.
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "app/charts.h"
#include "core/error.h"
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
  EXPECT_EQ(count(points.substr(0, points.find("\"/>")), ","), c.hours.size());
}

TEST(PanesSvg, GroupsByWindowAndGlassAbove24PanesWithTheirMean) {
  const ChartContext c = day();
  // 25 panes: north/blue 100 and 300 cd/m² alternating (mean 200), south/red 400, south/blue 400.
  std::vector<PaneCurve> panes;
  for (int i = 0; i < 20; ++i) {
    panes.push_back({id("n", i), "blue", "north", std::vector<double>(c.hours.size(), i % 2 ? 300.0 : 100.0)});
  }
  for (int i = 0; i < 4; ++i) panes.push_back({id("s", i), "red", "south", std::vector<double>(c.hours.size(), 400.0)});
  panes.push_back({"sb", "blue", "south", std::vector<double>(c.hours.size(), 400.0)});
  const std::string svg = panes_svg(c, panes);
  EXPECT_TRUE(well_formed(svg));
  EXPECT_EQ(count(svg, "<polyline"), 3u);
  EXPECT_NE(svg.find("north / blue (20 panes)"), std::string::npos);
  EXPECT_NE(svg.find("south / red (4 panes)"), std::string::npos);
  EXPECT_NE(svg.find("south / blue (1 pane)"), std::string::npos);
  // Linear axis 0..400 over y 470..70: the mean 200 sits at y = 270, not at 100 or 300 (170, 370).
  const auto first = svg.substr(svg.find("<polyline"));
  const auto line = first.substr(0, first.find('\n'));
  EXPECT_NE(line.find("80.00,270.00"), std::string::npos) << line;
}

TEST(PanesSvg, EventMarkersOnlyWhenGiven) {
  ChartContext c = day();
  const std::string with = panes_svg(c, constant_panes(c, {10}));
  EXPECT_EQ(count(with, "class=\"event sunrise\""), 1u);
  EXPECT_EQ(count(with, "class=\"event transit\""), 1u);
  EXPECT_EQ(count(with, "class=\"event sunset\""), 1u);
  EXPECT_NE(with.find("sunrise 04:53"), std::string::npos);  // 4.88 h = 04:52:48
  EXPECT_NE(with.find("sunset 21:15"), std::string::npos);
  EXPECT_NE(with.find("stroke-dasharray=\"5 4\""), std::string::npos);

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

TEST(HeatmapPng, SizeFollowsPanesAndInstants) {
  // 5 instants: 16 px cells, 80 px, widened to the 480 px minimum; 3 panes: 48 px, 160 px minimum.
  EXPECT_EQ(heatmap_size(3, 5).width, 96 + 480 + 112);
  EXPECT_EQ(heatmap_size(3, 5).height, 40 + 160 + 40);
  // 1440 instants (one a minute): 1 px columns; 100 panes: 4 px rows.
  EXPECT_EQ(heatmap_size(100, 1440).width, 96 + 1440 + 112);
  EXPECT_EQ(heatmap_size(100, 1440).height, 40 + 400 + 40);
  // 73 instants (every 20 min): 13 px columns = 949 px.
  EXPECT_EQ(heatmap_size(1, 73).width, 96 + 949 + 112);
  EXPECT_EQ(heatmap_size(0, 0).width, 96 + 480 + 112);

  ChartContext c = day();
  c.hours.resize(5);
  const auto dir = fresh_dir("size");
  write_heatmap_png(dir / "h.png", c, constant_panes(c, {1, 2, 3}));
  const vitrail::testing::DecodedPng png = vitrail::testing::decode_png(dir / "h.png");
  ASSERT_FALSE(png.rgb.empty());
  EXPECT_EQ(png.width, 688);
  EXPECT_EQ(png.height, 240);
  EXPECT_EQ(png.channels, 3);
  std::filesystem::remove_all(dir);
}

TEST(HeatmapPng, BrighterPixelsForMoreLightAndBlackForNone) {
  ChartContext c = day();
  c.hours.resize(5);
  // Rows top to bottom: 1, 100, 10 000 cd/m², and 0.
  const auto panes = constant_panes(c, {1.0, 100.0, 1e4, 0.0});
  const auto dir = fresh_dir("bright");
  write_heatmap_png(dir / "h.png", c, panes);
  const vitrail::testing::DecodedPng png = vitrail::testing::decode_png(dir / "h.png");
  ASSERT_FALSE(png.rgb.empty());
  auto pixel = [&](int row, int col) {
    const unsigned char* p =
        png.rgb.data() + (static_cast<std::size_t>(40 + row * 16 + 8) * static_cast<std::size_t>(png.width) + 96 + col * 16 + 8) * 3;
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
    EXPECT_EQ(png.width, std::string(name) == "none.png" ? 96 + 480 + 112 : 96 + 592 + 112) << name;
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
