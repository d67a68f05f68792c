// The renderer's per-vertex sky factors with blocking (core/window_visibility.h, docs/interior.md "Sky
// visibility") on tests/scenes/box_pier.toml: a 10 × 10 × 5 m room with one 2 × 2 m pane (x ∈ [−1, 1],
// z ∈ [1.5, 3.5], y = −5) and a full-height 0.4 m pier (x ∈ [−0.2, 0.2], y ∈ [−1.2, −0.8]) before it.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "core/interior_geometry.h"
#include "core/interior_light.h"
#include "core/scene.h"
#include "core/window_visibility.h"

namespace vitrail {
namespace {

const std::filesystem::path kScenes = std::filesystem::path(VITRAIL_TESTS_DIR) / "scenes";

std::vector<glm::dvec3> window_rect(double x0, double x1) {
  return {{x0, -5, 1.5}, {x1, -5, 1.5}, {x1, -5, 3.5}, {x0, -5, 3.5}};
}

TEST(WindowVisibility, PierTakesItsShareOfTheWindow) {
  const Scene scene = load_scene(kScenes / "box_pier.toml");
  const InteriorReference ref(scene);
  ASSERT_EQ(ref.windows().size(), 1u);
  const InteriorWindow& win = ref.windows()[0];
  // A floor point north of the pier: the pier's near corners (y = −0.8, x = ±0.2) cast its shadow on
  // the window over |x| < a for every height (the pier is full height).
  const glm::dvec3 p{0, 3, 1e-3}, n{0, 0, 1};
  const double a = 0.2 * (p.y + 5) / (p.y + 0.8);
  const double omega = projected_solid_angle(p, n, window_rect(-1, 1));
  const double exact = 1 - projected_solid_angle(p, n, window_rect(-a, a)) / omega;
  ASSERT_GT(a, 0.3);
  ASSERT_LT(a, 0.6);
  // The same grid the function documents, without rays: the kernel-weighted share of the centres
  // outside the shadow.
  const double want = std::clamp(std::ceil(omega / kSkyVisibilitySolidAngle), double{kWindowVisibilityMin},
                                 double{kWindowVisibilityMax});
  const glm::dvec2 size = win.hi - win.lo;
  const int nx = std::clamp(static_cast<int>(std::lround(std::sqrt(want * size.x / size.y))), 1, static_cast<int>(want));
  const int ny = std::max(1, static_cast<int>(std::ceil(want / nx)));
  double all = 0, seen = 0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const glm::dvec3 q = win.to_world({win.lo.x + size.x * (i + 0.5) / nx, win.lo.y + size.y * (j + 0.5) / ny});
      const glm::dvec3 d = q - p;
      const double r = glm::length(d);
      const double w = std::max(0.0, glm::dot(n, d) / r) * std::max(0.0, glm::dot(win.n, d) / r) / (r * r);
      all += w;
      if (std::abs(q.x) > a) seen += w;
    }
  const double v = window_visibility(ref, p, n, 0, omega);
  EXPECT_NEAR(v, seen / all, 1e-12) << nx << " x " << ny;
  // The analytic share within the sampling error: the two cell columns the shadow's edges cut.
  EXPECT_NEAR(v, exact, 2.0 * 1.3 / nx) << nx << " x " << ny;
  EXPECT_LT(v, 0.8);
  EXPECT_GT(v, 0.2);
}

TEST(WindowVisibility, UnblockedPointsKeepTheirFactorExactly) {
  const Scene scene = load_scene(kScenes / "box_pier.toml");
  const InteriorReference ref(scene);
  for (const glm::dvec3 p : {glm::dvec3{3, 0, 1e-3}, glm::dvec3{0, -2, 1e-3}, glm::dvec3{-3, -1, 1e-3}}) {
    const double omega = projected_solid_angle(p, {0, 0, 1}, window_rect(-1, 1));
    ASSERT_GT(omega, 0);
    EXPECT_EQ(window_visibility(ref, p, {0, 0, 1}, 0, omega), 1.0) << p.x << "," << p.y;
  }
}

TEST(WindowVisibility, VertexFactorsDropBehindThePierOnly) {
  const Scene scene = load_scene(kScenes / "box_pier.toml");
  const InteriorReference ref(scene);
  const InteriorGeometry open = build_interior_geometry(scene, ref.windows(), 0.5);
  InteriorGeometry blocked = open;
  apply_window_visibility(ref, blocked);
  ASSERT_EQ(blocked.sky_factors.size(), open.sky_factors.size());
  std::size_t behind = 0, lowered_behind = 0, changed_elsewhere = 0;
  for (std::size_t i = 0; i < open.vertices.size(); ++i) {
    const float f0 = open.sky_factors[i], f1 = blocked.sky_factors[i];
    ASSERT_LE(f1, f0);
    ASSERT_GE(f1, 0.f);
    const InteriorVertex& v = open.vertices[i];
    const glm::dvec3 p{v.position[0], v.position[1], v.position[2]};
    const bool floor = v.surface == kFloorSurface;
    // Floor points north of the pier, inside its shadow (|x| < 0.2 < a for 1 < y < 4.5: the floor has a
    // vertex every 0.5 m or less), and floor points far to the side, which see the whole window
    // past it.
    if (floor && std::abs(p.x) < 0.2 && p.y > 1 && p.y < 4.5 && f0 > 0) {
      ++behind;
      if (f1 < 0.85f * f0) ++lowered_behind;
    }
    if (floor && std::abs(p.x) > 3 && p.y > -4 && p.y < 2 && f1 != f0) ++changed_elsewhere;
  }
  EXPECT_GT(behind, 3u);
  EXPECT_EQ(lowered_behind, behind);
  EXPECT_EQ(changed_elsewhere, 0u);

  Scene off = load_scene(kScenes / "box_pier.toml");
  off.fidelity.sky_visibility = false;
  const InteriorReference ref_off(off);
  InteriorGeometry same = open;
  apply_window_visibility(ref_off, same);
  EXPECT_EQ(same.sky_factors, open.sky_factors);
}

}  // namespace
}  // namespace vitrail
