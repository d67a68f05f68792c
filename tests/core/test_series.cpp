// Physical checks on the per-pane series of a day (issue 6): the time-lapse's panes.csv is made of these.
#include <gtest/gtest.h>

#include <cmath>

#include "core/civil_time.h"
#include "core/data_path.h"
#include "core/series.h"
#include "core/sites.h"

namespace vitrail {
namespace {

const std::filesystem::path kScenes = std::filesystem::path(VITRAIL_TESTS_DIR) / "scenes";

struct Day {
  std::vector<Instant> t;
  std::vector<SeriesFrame> frames;
};

Day day_of(const Scene& scene, CivilDate d, std::chrono::minutes step) {
  const FramePipeline pipeline(scene);
  const Interval day = local_day(d, Zone::parse(scene.site.zone));
  Day out;
  for (Instant t = day.begin; t < day.end; t += step) {
    out.t.push_back(t);
    out.frames.push_back(series_frame(pipeline, pipeline.at(t)));
  }
  return out;
}

std::size_t pane_of(const Scene& s, const std::string& window) {
  for (std::size_t i = 0; i < s.panes.size(); ++i)
    if (s.windows[static_cast<std::size_t>(s.panes[i].window)].name == window) return i;
  ADD_FAILURE() << "no window " << window;
  return 0;
}

Instant peak(const Day& d, std::size_t pane) {
  std::size_t best = 0;
  for (std::size_t k = 0; k < d.frames.size(); ++k)
    if (d.frames[k].panes[pane].direct_illuminance_lux > d.frames[best].panes[pane].direct_illuminance_lux) best = k;
  return d.t[best];
}

TEST(Series, EastPeaksBeforeSolarNoonAndWestAfter) {
  const Scene s = load_scene(kScenes / "facings.toml");
  const Day d = day_of(s, {2026, 3, 20}, std::chrono::minutes{5});
  const SunEvents ev = sun_events(CivilDate{2026, 3, 20}, Zone::parse(s.site.zone), SolarCalculator(s.site.observer));
  ASSERT_TRUE(ev.transit);
  EXPECT_LT(peak(d, pane_of(s, "east")), *ev.transit - std::chrono::hours{2});
  EXPECT_GT(peak(d, pane_of(s, "west")), *ev.transit + std::chrono::hours{2});
  const Instant south = peak(d, pane_of(s, "south"));
  EXPECT_LT(std::abs(std::chrono::duration<double, std::ratio<60>>(south - *ev.transit).count()), 15.0);
}

TEST(Series, NorthPaneGetsNoDirectSunInPragueAtTheWinterSolstice) {
  const Scene s = load_scene(kScenes / "facings.toml");
  const Day d = day_of(s, {2026, 12, 21}, std::chrono::minutes{5});
  const std::size_t north = pane_of(s, "north");
  double sky = 0;
  for (const SeriesFrame& f : d.frames) {
    EXPECT_EQ(f.panes[north].direct_illuminance_lux, 0.0);
    sky += f.panes[north].illuminance_lux;
  }
  EXPECT_GT(sky, 0.0);  // it still sees the sky by day
}

TEST(Series, PolarNightHasNoDirectLightAllDay) {
  Scene s = load_scene(kScenes / "facings.toml");
  const BundledSite& tromso = find_site("tromso");
  s.site.observer = tromso.observer();
  s.site.zone = std::string(tromso.zone);
  const Day d = day_of(s, {2026, 12, 21}, std::chrono::minutes{10});
  for (const SeriesFrame& f : d.frames)
    for (const PaneSample& p : f.panes) {
      EXPECT_EQ(p.direct_illuminance_lux, 0.0);
      EXPECT_EQ(p.sunlit_fraction, 0.0);
    }
}

TEST(Series, TotalsVarySmoothlyMinuteByMinuteWithoutOccluders) {
  const Scene s = load_scene(kScenes / "facings.toml");
  const Day d = day_of(s, {2026, 6, 21}, std::chrono::minutes{1});
  for (std::size_t pane = 0; pane < s.panes.size(); ++pane) {
    double largest = 0;
    for (const SeriesFrame& f : d.frames) largest = std::max(largest, f.panes[pane].luminance_cd_m2);
    ASSERT_GT(largest, 0.0);
    for (std::size_t k = 1; k < d.frames.size(); ++k) {
      const double a = d.frames[k - 1].panes[pane].luminance_cd_m2, b = d.frames[k].panes[pane].luminance_cd_m2;
      // One minute moves the sun by 0.25°; nothing here may jump by more than a few % of the day's peak
      // (sunrise and sunset, where the sky switches on and the beam grazes in, included).
      EXPECT_LT(std::abs(b - a), 0.05 * largest) << s.panes[pane].id << " at " << format_iso8601(d.t[k], Zone::utc());
    }
  }
}

TEST(Series, OccluderEdgesAreTheOnlyJumps) {
  // St. Vitus: minute steps; where a pane's luminance jumps, an occluder edge must have crossed it: its
  // sunlit fraction changed, or the sunlit share of the ground it sees (the building's shadow on the
  // ground moving over its ground points) moved its ground light by as much.
  const Scene s = load_scene(data_dir() / "scenes" / "st-vitus.toml");
  const Day d = day_of(s, {2026, 6, 21}, std::chrono::minutes{2});
  int jumps = 0, sun_edges = 0;  // a day with no jump would check nothing: both must occur
  for (std::size_t pane = 0; pane < s.panes.size(); pane += 7) {
    double largest = 0;
    for (const SeriesFrame& f : d.frames) largest = std::max(largest, f.panes[pane].luminance_cd_m2);
    for (std::size_t k = 1; k < d.frames.size(); ++k) {
      const PaneSample& a = d.frames[k - 1].panes[pane];
      const PaneSample& b = d.frames[k].panes[pane];
      if (std::abs(b.luminance_cd_m2 - a.luminance_cd_m2) > 0.1 * largest) {
        const bool sun_edge = std::abs(b.sunlit_fraction - a.sunlit_fraction) > 0.05;
        const double ground_jump = std::abs(b.ground_illuminance_lux - a.ground_illuminance_lux);
        const double total_jump = std::abs(b.illuminance_lux - a.illuminance_lux);
        ++jumps;
        sun_edges += sun_edge ? 1 : 0;
        EXPECT_TRUE(sun_edge || ground_jump > 0.5 * total_jump)
            << s.panes[pane].id << " at " << format_iso8601(d.t[k], Zone::utc()) << ": sunlit " << a.sunlit_fraction
            << " -> " << b.sunlit_fraction << ", ground " << a.ground_illuminance_lux << " -> " << b.ground_illuminance_lux
            << " lux of " << a.illuminance_lux << " -> " << b.illuminance_lux;
      }
    }
  }
  // St. Vitus shades its windows: the day must have jumps, some of them the sun's shadow edges.
  EXPECT_GT(jumps, 0);
  EXPECT_GT(sun_edges, 0) << jumps << " jumps";
}

}  // namespace
}  // namespace vitrail
