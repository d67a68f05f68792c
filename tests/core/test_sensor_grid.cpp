// SensorGrid's sky term (core/interior_light.h, docs/interior.md "Sensor grid"): the exact per-pane
// form, the clustered form's exact near field, its area-weighted cluster radiance and its error bound,
// on tests/scenes/box_room.toml with its 2 × 2 m pane cut into 20 panes of unequal areas.
#include <cmath>
#include <utility>

#include <gtest/gtest.h>

#include "core/interior_geometry.h"
#include "core/interior_light.h"
#include "core/polygon.h"
#include "core/scene.h"
#include "tests/support/cut_pane.h"

namespace vitrail {
namespace {

const std::filesystem::path kScenes = std::filesystem::path(VITRAIL_TESTS_DIR) / "scenes";

// The box room with its pane cut at uneven u and v: 5 columns × 4 rows, areas 0.05 .. 0.49 m².
Scene cut_box() { return test::with_cut_pane(kScenes / "box_room.toml"); }

// Sky only (the sun down): per pane Y = 1 / A (every pane the same flux: the small panes bright),
// X = A and Z = 1, so an unweighted cluster mean would overstate Y several times over.
InteriorLighting sky_light(const Scene& scene) {
  InteriorLighting light;
  light.sun_up = false;
  for (const Pane& p : scene.panes) {
    const double a = std::abs(signed_area(p.polygon));
    light.pane_sky.push_back({a, 1 / a, 1});
    light.beam.push_back({});
  }
  return light;
}

TEST(SensorGrid, ExactFormIsLambertPerPane) {
  const Scene scene = cut_box();
  const InteriorReference ref(scene);
  const InteriorLighting light = sky_light(scene);
  const SensorGrid grid(ref, floor_sensors(ref, 0.5, 0.0), 0.0);
  ASSERT_GT(grid.sensors().size(), 300u);
  const std::vector<SensorLight> out = grid.evaluate(light, 1);
  for (std::size_t i = 0; i < out.size(); i += 7) {
    const Xyz e = ref.sky(grid.sensors()[i].position, grid.sensors()[i].normal, light);
    EXPECT_NEAR(out[i].sky.y, e.y, 1e-6 * e.y) << i;  // the factors are floats
    EXPECT_NEAR(out[i].sky.x, e.x, 1e-6 * e.x) << i;
    EXPECT_LE(grid.sky_terms(i).size(), scene.panes.size());
    for (const SensorGrid::SkyTerm& t : grid.sky_terms(i)) EXPECT_LT(t.node, scene.panes.size());
  }
}

TEST(SensorGrid, ClusteredFormIsExactInTheNearField) {
  // A criterion no node meets: every cluster opens down to its panes, each Lambert's exact polygon.
  const Scene scene = cut_box();
  const InteriorReference ref(scene);
  const InteriorLighting light = sky_light(scene);
  const SensorGrid exact(ref, floor_sensors(ref, 0.5, 0.0), 0.0);
  const SensorGrid near(ref, exact.sensors(), 1e9);
  EXPECT_EQ(near.term_count(), exact.term_count());
  const std::vector<SensorLight> a = exact.evaluate(light, 1), b = near.evaluate(light, 1);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR(b[i].sky.y, a[i].sky.y, 1e-12 * a[i].sky.y) << i;
    for (const SensorGrid::SkyTerm& t : near.sky_terms(i)) EXPECT_LT(t.node, scene.panes.size());
  }
}

TEST(SensorGrid, ClusterRadianceIsTheAreaWeightedMean) {
  const Scene scene = cut_box();
  const InteriorReference ref(scene);
  const SensorGrid grid(ref, floor_sensors(ref, 1.0, 0.0), 3.0);
  ASSERT_EQ(grid.node_count(), 2 * scene.panes.size() - 1);  // one binary tree over the window's panes
  std::vector<double> v;
  double num = 0, den = 0;
  for (std::size_t k = 0; k < scene.panes.size(); ++k) {
    const double a = std::abs(signed_area(scene.panes[k].polygon)), x = 1.0 + static_cast<double>(k * k % 7);
    v.push_back(x);
    v.push_back(-x);
    num += a * x;
    den += a;
  }
  const std::vector<double> m = grid.node_means(v, 2);
  for (std::size_t k = 0; k < scene.panes.size(); ++k) EXPECT_EQ(m[2 * k], v[2 * k]);  // a pane is its own
  const std::size_t root = grid.node_count() - 1;  // built last
  EXPECT_NEAR(m[2 * root], num / den, 1e-12 * num / den);
  EXPECT_NEAR(m[2 * root + 1], -num / den, 1e-12 * num / den);
}

TEST(SensorGrid, ClusteredErrorIsWithinItsBound) {
  // The default criterion and a coarse one (3 diameters: the far half of the room sees the whole
  // window as one term). Per sensor the sky's Y (the small panes bright, 10 : 1 over the panes) and X
  // (the large ones) against the exact form: measured worst 0.70 % at 8 and 2.6 % at 3; with an
  // unweighted cluster mean instead 9.0 % and 25 %.
  const Scene scene = cut_box();
  const InteriorReference ref(scene);
  const InteriorLighting light = sky_light(scene);
  const SensorGrid exact(ref, floor_sensors(ref, 0.5, 0.0), 0.0);
  const std::vector<SensorLight> a = exact.evaluate(light, 1);
  for (const auto& [ff, bound] : {std::pair{kSensorClusterFarField, 0.01}, std::pair{3.0, 0.035}}) {
    const SensorGrid clustered(ref, exact.sensors(), ff);
    EXPECT_LT(clustered.term_count(), exact.term_count()) << ff;
    const std::vector<SensorLight> b = clustered.evaluate(light, 1);
    std::size_t with_clusters = 0;
    double worst = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      bool cl = false;
      for (const SensorGrid::SkyTerm& t : clustered.sky_terms(i)) cl = cl || t.node >= scene.panes.size();
      with_clusters += cl;
      ASSERT_GT(a[i].sky.y, 0);
      worst = std::max({worst, std::abs(b[i].sky.y / a[i].sky.y - 1), std::abs(b[i].sky.x / a[i].sky.x - 1)});
    }
    EXPECT_GT(with_clusters, a.size() / 2) << ff;
    EXPECT_LT(worst, bound) << ff;
  }
}

}  // namespace
}  // namespace vitrail
