// Embree occlusion against analytic cases (tests/scenes/*.toml, each stating its expectation).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>

#include "core/civil_time.h"
#include "core/data_path.h"
#include "core/occlusion.h"
#include "core/scene.h"
#include "core/sky.h"

namespace vitrail {
namespace {

const std::filesystem::path kScenes = std::filesystem::path(VITRAIL_TESTS_DIR) / "scenes";

Scene scene(const char* name) { return load_scene(kScenes / name); }

Fidelity samples(const Scene& s, int shadow, int sun) {
  Fidelity f = s.fidelity;
  f.shadow_samples = shadow;
  f.sun_samples = sun;
  return f;
}

double deg(double radians) { return radians * 180.0 / std::numbers::pi; }

TEST(Occlusion, OverhangShadesThePredictedFraction) {
  // tests/scenes/overhang.toml: a 1 m deep overhang at the top edge of a 2 m tall south pane; with
  // the sun due south at elevation e the shadow reaches tan(e) m down: sunlit = 1 − tan(e)/2.
  const Scene s = scene("overhang.toml");
  const Occlusion occ(s);  // the scene's (default) samples
  ASSERT_TRUE(occ.has_occluders());
  for (double e : {10.0, 20.0, 30.0, 40.0, 45.0, 50.0, 60.0}) {
    const double expected = std::max(0.0, 1.0 - std::tan(e * std::numbers::pi / 180) / 2.0);
    const auto v = occ.evaluate(enu_from_az_el(180, e), nullptr);
    ASSERT_EQ(v.size(), 1u);
    EXPECT_NEAR(v[0].sunlit_fraction, expected, 0.02) << "elevation " << e;
    EXPECT_GT(v[0].rays, 0u);
  }
  // The sun from the side: the overhang's shadow slants but, 10 m long, still covers the same share.
  const auto side = occ.evaluate(enu_from_az_el(200, 30), nullptr)[0];
  const double profile = deg(std::atan(std::tan(30 * std::numbers::pi / 180) / std::cos(20 * std::numbers::pi / 180)));
  EXPECT_NEAR(side.sunlit_fraction, 1.0 - std::tan(profile * std::numbers::pi / 180) / 2.0, 0.02);
}

TEST(Occlusion, SunBehindTheWindowCostsNoRays) {
  const Scene s = scene("behind.toml");
  const Occlusion occ(s);
  const auto v = occ.evaluate(enu_from_az_el(180, 40), nullptr);  // the pane faces north
  for (const PaneVisibility& p : v) {
    EXPECT_EQ(p.sunlit_fraction, 0.0);
    EXPECT_EQ(p.rays, 0u);
    EXPECT_GT(p.incidence_deg, 90.0);
  }
}

TEST(Occlusion, SunBelowTheHorizonCostsNoRays) {
  const Scene s = scene("overhang.toml");
  const Occlusion occ(s);
  const auto v = occ.evaluate(enu_from_az_el(180, -5), nullptr);
  EXPECT_EQ(v[0].sunlit_fraction, 0.0);
  EXPECT_EQ(v[0].rays, 0u);
}

TEST(Occlusion, NoBuildingIsZeroWork) {
  const Scene s = scene("no_building.toml");
  ASSERT_FALSE(s.building);
  const Occlusion occ(s);
  EXPECT_FALSE(occ.has_occluders());
  EXPECT_EQ(occ.sky_rays(), 0u);
  // Each pane is fully lit when its window faces the sun and dark when it faces away, never "0 or 1":
  // from the south-east both windows face the sun; from the south-west the east window faces away.
  int lit = 0, dark = 0;
  for (double azimuth : {135.0, 225.0}) {
    const Enu e = enu_from_az_el(azimuth, 30);
    const glm::dvec3 sun{e.east, e.north, e.up};
    const std::vector<PaneVisibility> v = occ.evaluate(e, nullptr);
    ASSERT_EQ(v.size(), s.panes.size());
    for (std::size_t i = 0; i < v.size(); ++i) {
      const glm::dvec3 n = s.windows[static_cast<std::size_t>(s.panes[i].window)].frame.n;
      const double expected = glm::dot(n, sun) > 0 ? 1.0 : 0.0;
      EXPECT_EQ(v[i].rays, 0u);
      EXPECT_EQ(v[i].sunlit_fraction, expected) << s.panes[i].id << " sun azimuth " << azimuth;
      (expected == 1.0 ? lit : dark) += 1;
    }
  }
  EXPECT_EQ(lit, 2 * 4 + 1);  // the south window's 4 quarries twice, the east pane once
  EXPECT_EQ(dark, 1);
}

TEST(Occlusion, IncidenceIsAccurateNearNormalAndBehind) {
  // core/angles.h angle_between: the sun 1e-7° above due south is 1e-7° off the south window's normal
  // (acos of the dot product gives 0 there) and 90° off the east one; 1e-7° above due north it is
  // 180° − 1e-7° behind the south window (acos: ±1e-6°).
  const Scene s = scene("no_building.toml");
  const Occlusion occ(s);
  const std::vector<PaneVisibility> front = occ.evaluate(enu_from_az_el(180, 1e-7), nullptr);
  const std::vector<PaneVisibility> behind = occ.evaluate(enu_from_az_el(0, 1e-7), nullptr);
  for (std::size_t i = 0; i < s.panes.size(); ++i) {
    if (s.windows[static_cast<std::size_t>(s.panes[i].window)].name != "south") continue;
    EXPECT_NEAR(front[i].incidence_deg, 1e-7, 1e-12) << s.panes[i].id;
    EXPECT_NEAR(180.0 - behind[i].incidence_deg, 1e-7, 1e-12) << s.panes[i].id;
  }
}

TEST(Occlusion, EdgeOnWallCastsNoShadow) {
  const Scene s = scene("wall_edge_on.toml");
  const Occlusion occ(s);
  for (const PaneVisibility& p : occ.evaluate(enu_from_az_el(180, 30), nullptr)) EXPECT_EQ(p.sunlit_fraction, 1.0);
  // From the south-west the fin shades part of the pane.
  double worst = 1;
  for (const PaneVisibility& p : occ.evaluate(enu_from_az_el(240, 30), nullptr)) worst = std::min(worst, p.sunlit_fraction);
  EXPECT_LT(worst, 0.99);
}

TEST(Occlusion, ShadowBoundaryConvergesWithSamples) {
  // tests/scenes/boundary.toml: the shadow edge crosses the pane at mid-height (fraction 0.5).
  const Scene s = scene("boundary.toml");
  const Enu sun = enu_from_az_el(180, 45);
  double previous = 1;
  for (int n : {4, 64, 1024}) {
    const double f = Occlusion(s, samples(s, n, 16)).evaluate(sun, nullptr)[0].sunlit_fraction;
    const double error = std::abs(f - 0.5);
    EXPECT_LE(error, std::max(previous, 0.01)) << n;
    previous = error;
  }
  EXPECT_LT(previous, 0.005);
  // One sun-disk sample is a hard shadow; the disk's penumbra (0.53°) is a band about 0.5° wide.
  const double hard = Occlusion(s, samples(s, 1024, 1)).evaluate(sun, nullptr)[0].sunlit_fraction;
  EXPECT_NEAR(hard, 0.5, 0.005);
}

TEST(Occlusion, DegenerateTrianglesDoNotChangeTheResult) {
  const Scene a = scene("overhang.toml"), b = scene("degenerate.toml");
  ASSERT_GT(b.building->degenerate_dropped, 0u);
  const Enu sun = enu_from_az_el(180, 40);
  EXPECT_NEAR(Occlusion(b).evaluate(sun, nullptr)[0].sunlit_fraction, Occlusion(a).evaluate(sun, nullptr)[0].sunlit_fraction,
              0.02);
}

TEST(Occlusion, SkyViewAndSkyIlluminance) {
  // An unobstructed vertical pane sees the upper half of its hemisphere: cosine-weighted, exactly 1/2.
  const Scene open = scene("no_building.toml");
  const Occlusion occ(open, samples(open, 16, 1));
  const CieSky sky(cie_sky_type(12), enu_from_az_el(180, 40), 10000.0);
  const auto v = occ.evaluate(enu_from_az_el(180, 40), &sky);
  for (std::size_t i = 0; i < v.size(); ++i) {
    EXPECT_NEAR(v[i].sky_view, 0.5, 0.08);
    const glm::dvec3 n = open.windows[static_cast<std::size_t>(open.panes[i].window)].frame.n;
    EXPECT_DOUBLE_EQ(v[i].sky_illuminance_lux, sky.illuminance(Enu{n.x, n.y, n.z}));  // nothing blocks it
  }
  // The overhang hides the sky above the pane: less sky view and less sky light.
  const Scene shaded = scene("overhang.toml");
  const auto w = Occlusion(shaded).evaluate(enu_from_az_el(180, 40), &sky)[0];
  EXPECT_LT(w.sky_view, 0.45);
  EXPECT_GT(w.sky_view, 0.05);
  EXPECT_LT(w.sky_illuminance_lux, sky.illuminance(90, 180));
}

TEST(Occlusion, SunDiskDirectionsStayOnTheDisk) {
  const glm::dvec3 sun = glm::normalize(glm::dvec3{0.3, -0.5, 0.8});
  const auto dirs = sun_disk_directions(sun, 16);
  ASSERT_EQ(dirs.size(), 16u);
  double widest = 0;
  for (const glm::dvec3& d : dirs) {
    EXPECT_NEAR(glm::length(d), 1.0, 1e-14);
    widest = std::max(widest, deg(std::acos(std::min(1.0, glm::dot(d, sun)))));
  }
  EXPECT_LE(widest, kSunRadiusDeg + 1e-9);
  EXPECT_GT(widest, kSunRadiusDeg * 0.6);
  EXPECT_EQ(sun_disk_directions(sun, 1).front(), sun);
}

}  // namespace
}  // namespace vitrail

namespace vitrail {
namespace {

// The bundled cathedrals must be shaded by their own mass at some hours; every window must see some
// sky (a window buried inside the mesh would not), and most windows the sun at some hour (north-facing
// bays behind a neighbour may never).
TEST(Occlusion, BundledCathedralsShadeSomeWindowsAtSomeHours) {
  for (const char* name : {"st-vitus", "chartres", "sainte-chapelle"}) {
    const Scene s = load_scene(data_dir() / "scenes" / (std::string(name) + ".toml"));
    ASSERT_TRUE(s.building) << name;
    Fidelity f = s.fidelity;
    f.shadow_samples = 16;
    f.sun_samples = 1;
    const Occlusion occ(s, f);
    const SolarCalculator calc(s.site.observer);
    const Zone zone = Zone::parse(s.site.zone);
    std::vector<double> best(s.windows.size(), 0.0);
    int shaded = 0;
    for (CivilDate d : {CivilDate{2026, 3, 20}, CivilDate{2026, 6, 21}, CivilDate{2026, 12, 21}}) {
      const Interval day = local_day(d, zone);
      for (Instant t = day.begin; t < day.end; t += std::chrono::minutes{30}) {
        const SolarPosition p = calc.position(t);
        if (p.elevation_deg <= 1) continue;
        const auto v = occ.evaluate(p, nullptr);
        for (std::size_t i = 0; i < v.size(); ++i) {
          const auto w = static_cast<std::size_t>(s.panes[i].window);
          best[w] = std::max(best[w], v[i].sunlit_fraction);
          if (v[i].incidence_deg < 80 && v[i].sunlit_fraction < 0.5) ++shaded;  // faces the sun, yet in shadow
        }
      }
    }
    EXPECT_GT(shaded, 0) << name << ": the building never shades a pane that faces the sun";
    std::size_t sunny = 0;
    for (double b : best) sunny += b > 0.5 ? 1 : 0;
    EXPECT_GT(2 * sunny, s.windows.size()) << name;
    // Sky view per window (deep buttress slots leave single panes very little): a buried window has 0.
    const auto v = occ.evaluate(enu_from_az_el(0, 45), nullptr);
    std::vector<double> sky(s.windows.size(), 0.0);
    for (std::size_t i = 0; i < s.panes.size(); ++i)
      sky[static_cast<std::size_t>(s.panes[i].window)] += v[i].sky_view / static_cast<double>(s.windows[static_cast<std::size_t>(s.panes[i].window)].panes.size());
    for (std::size_t w = 0; w < s.windows.size(); ++w) EXPECT_GT(sky[w], 0.02) << name << " " << s.windows[w].name;
  }
}

}  // namespace
}  // namespace vitrail
