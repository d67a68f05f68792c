// Sky visibility in the interior's sky form factors (core/interior_light.h, docs/interior.md "Sky
// visibility"): on tests/scenes/box_pier.toml, a 10 × 10 × 5 m room with a 2 × 2 m pane (x ∈ [−1, 1],
// z ∈ [1.5, 3.5], y = −5) and a full-height 0.4 m pier (x ∈ [−0.2, 0.2], y ∈ [−1.2, −0.8]) before it;
// and the ground's light in the panes' transmitted radiance (core/pane_lighting.cpp).
#include <algorithm>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "core/error.h"
#include "core/fidelity.h"
#include "core/frame.h"
#include "core/interior_geometry.h"
#include "core/interior_light.h"
#include "core/polygon.h"
#include "core/scene.h"
#include "tests/support/cut_pane.h"
#include "tests/support/fixed_sun.h"

namespace vitrail {
namespace {

const std::filesystem::path kScenes = std::filesystem::path(VITRAIL_TESTS_DIR) / "scenes";

// Sky only, every pane's radiance Y = 1 (X = 2, Z = 3): the sky's Y is Σ Ω⊥ · V.
InteriorLighting unit_sky(const Scene& scene) {
  InteriorLighting light;
  light.sun_up = false;
  for (std::size_t k = 0; k < scene.panes.size(); ++k) {
    light.pane_sky.push_back({2, 1, 3});
    light.beam.push_back({});
  }
  return light;
}

std::vector<glm::dvec3> rect(double x0, double x1) {
  return {{x0, -5, 1.5}, {x1, -5, 1.5}, {x1, -5, 3.5}, {x0, -5, 3.5}};
}

// The pier's shadow on the window seen from p (the pier spans the window's height from both points
// below): |x| < a, a from the pier's near corners (y = −0.8, x = ±0.2), which project farther out
// than its far ones. The kernel-weighted share of the window's m × m cell centres in it, as
// pane_visibility() documents, computed here without rays.
struct Expected {
  double a = 0, exact = 0, quadrature = 0;
  int m = 0;
};
Expected pier_shadow(glm::dvec3 p, glm::dvec3 n) {
  Expected e;
  e.a = 0.2 * (p.y + 5) / (p.y + 0.8);
  const double all = projected_solid_angle(p, n, rect(-1, 1));
  e.exact = all - projected_solid_angle(p, n, rect(-e.a, e.a));
  e.m = sky_visibility_grid(all);
  double w_all = 0, w_seen = 0;
  for (int j = 0; j < e.m; ++j)
    for (int i = 0; i < e.m; ++i) {
      const glm::dvec3 q{-1 + 2 * (i + 0.5) / e.m, -5, 1.5 + 2 * (j + 0.5) / e.m}, d = q - p;
      const double r = glm::length(d);
      const double w = std::max(0.0, glm::dot(n, d) / r) * std::max(0.0, -d.y / r) / (r * r);
      w_all += w;
      if (std::abs(q.x) > e.a) w_seen += w;
    }
  e.quadrature = all * w_seen / w_all;
  return e;
}

TEST(SkyVisibility, PierTakesItsShareOfTheWindow) {
  const Scene scene = load_scene(kScenes / "box_pier.toml");
  ASSERT_TRUE(scene.fidelity.sky_visibility);  // balanced
  const InteriorReference ref(scene);
  const InteriorLighting light = unit_sky(scene);
  // A floor point north of the pier and a point at the window's mid-height facing it.
  for (const auto& [p, n] : {std::pair{glm::dvec3{0, 3, 1e-3}, glm::dvec3{0, 0, 1}},
                             std::pair{glm::dvec3{0, 1, 2.5}, glm::dvec3{0, -1, 0}}}) {
    const Expected e = pier_shadow(p, n);
    const double open = ref.sky_unblocked(p, n, light).y, seen = ref.sky(p, n, light).y;
    ASSERT_GT(e.a, 0.3);
    ASSERT_LT(e.a, 0.9);
    EXPECT_NEAR(open, projected_solid_angle(p, n, rect(-1, 1)), 1e-12);
    // The rays find exactly the cells the pier's silhouette covers.
    EXPECT_NEAR(seen, e.quadrature, 1e-12) << p.y;
    // The analytic value within the sampling error: the two cell columns the shadow's edges cut,
    // each at most (1.3 / m) of the window's kernel weight.
    EXPECT_NEAR(seen, e.exact, 2 * 1.3 / e.m * open) << p.y << " m=" << e.m;
    EXPECT_LT(seen, 0.75 * open);
    std::printf("pier: p.y %.1f, m %d, open %.5f, seen %.5f, analytic %.5f (%.2f %% of open)\n", p.y, e.m, open, seen,
                e.exact, 100 * (seen - e.exact) / open);
    // The ratio of the sky's channels is the panes' radiance's.
    EXPECT_NEAR(ref.sky(p, n, light).x, 2 * seen, 1e-12);
  }
}

TEST(SkyVisibility, UnblockedPointsKeepLambertExactly) {
  const Scene scene = load_scene(kScenes / "box_pier.toml");
  const InteriorReference ref(scene);
  const InteriorLighting light = unit_sky(scene);
  // East of the pier's shadow, south of the pier, and west of the window's line of sight past it.
  for (const glm::dvec3 p : {glm::dvec3{3, 0, 1e-3}, glm::dvec3{0, -2, 1e-3}, glm::dvec3{-3, -1, 1e-3},
                             glm::dvec3{2.5, 2, 1.2}}) {
    const double open = ref.sky_unblocked(p, {0, 0, 1}, light).y;
    ASSERT_GT(open, 0);
    EXPECT_NEAR(ref.sky(p, {0, 0, 1}, light).y, open, 1e-12 * open) << p.x << "," << p.y;
  }
}

TEST(SkyVisibility, KnobOffIsLambertUnblocked) {
  Scene scene = load_scene(kScenes / "box_pier.toml");
  scene.fidelity.sky_visibility = false;
  const InteriorReference ref(scene);
  const InteriorLighting light = unit_sky(scene);
  const glm::dvec3 p{0, 3, 1e-3}, n{0, 0, 1};
  EXPECT_EQ(ref.sky(p, n, light).y, ref.sky_unblocked(p, n, light).y);
  const SensorGrid grid(ref, floor_sensors(ref, 0.5, 0.0), 0.0);
  const std::vector<SensorLight> out = grid.evaluate(light, 1);
  for (std::size_t i = 0; i < out.size(); i += 5) {
    const Sensor& s = grid.sensors()[i];
    EXPECT_NEAR(out[i].sky.y, ref.sky_unblocked(s.position, s.normal, light).y, 1e-6 * out[i].sky.y);
  }
  EXPECT_FALSE(Fidelity::preset_named("draft").sky_visibility);
  EXPECT_TRUE(Fidelity::preset_named("balanced").sky_visibility);
  EXPECT_TRUE(Fidelity::preset_named("reference").sky_visibility);
  EXPECT_NE(Fidelity::preset_named("balanced").to_string().find("sky_vis=on"), std::string::npos);
  EXPECT_NE(Fidelity::preset_named("draft").to_string().find("sky_vis=off"), std::string::npos);
}

// The pier room with its pane cut into 5 × 4 panes of unequal areas (as test_sensor_grid.cpp).
Scene cut_pier_room() { return test::with_cut_pane(kScenes / "box_pier.toml"); }

TEST(SkyVisibility, SensorGridMatchesTheReference) {
  const Scene scene = cut_pier_room();
  const InteriorReference ref(scene);
  const InteriorLighting light = unit_sky(scene);
  const SensorGrid exact(ref, floor_sensors(ref, 0.5, 0.0), 0.0);
  const std::vector<SensorLight> a = exact.evaluate(light, 1);
  std::size_t shaded = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Sensor& s = exact.sensors()[i];
    const double e = ref.sky(s.position, s.normal, light).y, open = ref.sky_unblocked(s.position, s.normal, light).y;
    EXPECT_NEAR(a[i].sky.y, e, 1e-6 * e) << i;  // the factors are floats
    shaded += e < 0.95 * open;
  }
  EXPECT_GT(shaded, 20u);
  // Sensors no ray finds blocked keep the unblocked grid's terms bit for bit.
  Scene open_scene = scene;
  open_scene.fidelity.sky_visibility = false;
  const InteriorReference open_ref(open_scene);
  const std::vector<SensorLight> o = SensorGrid(open_ref, exact.sensors(), 0.0).evaluate(light, 1);
  std::size_t clear = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Sensor& s = exact.sensors()[i];
    if (ref.sky(s.position, s.normal, light).y != ref.sky_unblocked(s.position, s.normal, light).y) continue;
    ++clear;
    EXPECT_EQ(a[i].sky.y, o[i].sky.y) << i;
  }
  EXPECT_GT(clear, 100u);
  // The clustered form (a far cluster's visibility from a few of its panes' centroids) against it,
  // of each sensor's unblocked sky: measured worst 0.26 % and mean 0.09 % here (with one ray per
  // cluster 3.9 % and 0.15 %); without the clusters' visibility, the pier's share, tens of %.
  const SensorGrid clustered(ref, exact.sensors(), kSensorClusterFarField);
  EXPECT_LT(clustered.term_count(), exact.term_count());
  const std::vector<SensorLight> b = clustered.evaluate(light, 1);
  double worst = 0, mean = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    // Relative to the sensor's unblocked sky (some sensors behind the pier see none of the window).
    const Sensor& s = exact.sensors()[i];
    const double open = ref.sky_unblocked(s.position, s.normal, light).y;
    ASSERT_GT(open, 0);
    const double err = std::abs(b[i].sky.y - a[i].sky.y) / open;
    worst = std::max(worst, err);
    mean += err / static_cast<double>(a.size());
  }
  std::printf("clustered vs exact, with visibility: %zu sensors, %zu shaded, worst %.4f, mean %.5f of the open sky\n",
              a.size(), shaded, worst, mean);
  EXPECT_LT(worst, 0.01);
  EXPECT_LT(mean, 0.003);
}

TEST(SkyVisibility, SceneKnobParses) {
  const std::filesystem::path dir = std::filesystem::path(testing::TempDir()) / "sky_visibility";
  std::filesystem::create_directories(dir);
  const auto write = [&](const std::string& fidelity) {
    const std::filesystem::path f = dir / "s.toml";
    std::ofstream(f) << "site = \"st-vitus\"\n[[window]]\nname = \"w\"\ncenter = [0, 0, 5]\nfacing_azimuth = 180\n"
                        "layout = \"grid\"\nwidth = 1\nheight = 1\nglass = \"clear-float\"\n"
                        "[fidelity]\n"
                     << fidelity << "\n";
    return f;
  };
  EXPECT_FALSE(load_scene(write("sky_visibility = false")).fidelity.sky_visibility);
  EXPECT_FALSE(load_scene(write("preset = \"draft\"")).fidelity.sky_visibility);
  EXPECT_TRUE(load_scene(write("preset = \"draft\"\nsky_visibility = true")).fidelity.sky_visibility);
  try {
    load_scene(write("sky_visibility = \"yes\""));
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("s.toml:11:18: 'sky_visibility' must be true or false"), std::string::npos)
        << e.what();
  }
}

// The ground's light is in pane_sky already (core/pane_lighting.cpp: (E_sky + E_ground) T_h / π, the
// ground's part PaneVisibility::ground_illuminance_lux): with the ground black the pane's radiance
// falls by the ground's share of the light on the pane.
TEST(GroundLight, PanesCarryTheGroundsLightInside) {
  const Scene grey = load_scene(kScenes / "box_room.toml");
  Scene black = grey;
  for (double& v : black.site.albedo.value) v = 0;
  const Frame g = FramePipeline(grey).at(test::sun_at(180, 30));
  const Frame b = FramePipeline(black).at(test::sun_at(180, 30));
  const double sky = g.visibility.at(0).sky_illuminance_lux, ground = g.visibility.at(0).ground_illuminance_lux;
  EXPECT_EQ(b.visibility.at(0).ground_illuminance_lux, 0.0);
  EXPECT_EQ(b.visibility.at(0).sky_illuminance_lux, sky);
  ASSERT_GT(ground, 0.2 * sky);
  const double yg = g.lighting.interior->pane_sky.at(0).y, yb = b.lighting.interior->pane_sky.at(0).y;
  ASSERT_GT(yb, 0);
  // Clear float is nearly neutral: the ratio is the light's within 1 %.
  EXPECT_NEAR(yg / yb, (sky + ground) / sky, 0.01 * (sky + ground) / sky);
  // And a sensor facing the window gets it: the sky term scales by the same ratio.
  const InteriorReference rg(grey), rb(black);
  const glm::dvec3 p{0, -3, 2.5}, n{0, -1, 0};
  EXPECT_NEAR(rg.sky(p, n, *g.lighting.interior).y / rb.sky(p, n, *b.lighting.interior).y, yg / yb, 1e-12);
}

}  // namespace
}  // namespace vitrail
