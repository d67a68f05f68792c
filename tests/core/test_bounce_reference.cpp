// The one-bounce (and k-bounce) Embree reference for interreflection (core/bounce_reference.h): a closed
// box built here with analytic answers, and the box room of tests/scenes/box_room.toml (a 10 × 10 × 5 m
// room, a 2 × 2 m clear pane at x ∈ [−1, 1], z ∈ [1.5, 3.5] in its south wall y = −5; walls and vault
// ρ = 0.5, floor ρ = 0.3).
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "core/bounce_reference.h"
#include "core/frame.h"
#include "core/interior_geometry.h"
#include "core/interior_light.h"
#include "core/scene.h"
#include "tests/support/fixed_sun.h"

namespace vitrail {
namespace {

const std::filesystem::path kScenes = std::filesystem::path(VITRAIL_TESTS_DIR) / "scenes";
using test::sun_at;

// A closed box [−5, 5] × [−5, 5] × [0, 5] m, no windows, one material of reflectance rho.
Scene closed_box(std::array<double, 3> rho) {
  Scene s;
  Interior in;
  const double x[2] = {-5, 5}, y[2] = {-5, 5}, z[2] = {0, 5};
  for (int k = 0; k < 8; ++k)
    in.mesh.vertices.emplace_back(static_cast<float>(x[k & 1]), static_cast<float>(y[(k >> 1) & 1]),
                                  static_cast<float>(z[(k >> 2) & 1]));
  // Vertex k = (x bit 0, y bit 1, z bit 2); two triangles per face.
  const std::uint32_t faces[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
  for (const auto& f : faces)
    for (const std::uint32_t t : {f[0], f[1], f[2], f[0], f[2], f[3]}) in.mesh.triangles.push_back(t);
  in.mesh.object_names = {"box"};
  in.mesh.triangle_object.assign(in.mesh.triangle_count(), 0);
  in.materials.push_back({"stone", {"box"}, rho, "test"});
  in.triangle_material.assign(in.mesh.triangle_count(), 0);
  in.triangle_is_floor.assign(in.mesh.triangle_count(), 0);
  s.interior = std::move(in);
  return s;
}

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

TEST(BounceReference, ClosedBoxUniformFirstLightGivesRhoTimesE) {
  // Every point of a closed convex box sees the rest of it over its whole hemisphere, so with a
  // uniform first light E each bounce multiplies by ρ: E_k = ρE (1 + ρ + … + ρ^(k−1)), per channel,
  // toward the split-flux ρE / (1 − ρ).
  const std::array<double, 3> rho{0.6, 0.45, 0.2};
  const Scene scene = closed_box(rho);
  const InteriorReference ref(scene);
  const Xyz e{3.0, 2.0, 1.0};
  const BounceReference bounce(ref, [&](glm::dvec3, glm::dvec3) { return e; });
  const double first[3] = {e.x, e.y, e.z};
  for (const auto& [p, n] : {std::pair{glm::dvec3{1, -2, 0}, glm::dvec3{0, 0, 1}}, std::pair{glm::dvec3{5, 1, 2}, glm::dvec3{-1, 0, 0}},
                             std::pair{glm::dvec3{-3, 4, 5}, glm::dvec3{0, 0, -1}}})
    for (const int k : {1, 2, 3, 40}) {
      BounceOptions o;
      o.rays = 64;
      o.bounces = k;
      const BounceResult r = bounce.irradiance(p, n, o);
      EXPECT_EQ(r.rays, 64);
      const double got[3] = {r.irradiance.x, r.irradiance.y, r.irradiance.z};
      for (int c = 0; c < 3; ++c) {
        double want = 0, pw = 1;
        for (int j = 0; j < k; ++j) want += first[c] * (pw *= rho[static_cast<std::size_t>(c)]);
        EXPECT_NEAR(got[c], want, 1e-9 * want) << "channel " << c << ", " << k << " bounces";
        if (k == 40) {
          EXPECT_NEAR(got[c], first[c] * rho[static_cast<std::size_t>(c)] / (1 - rho[static_cast<std::size_t>(c)]), 1e-6);
        }
      }
    }
}

TEST(BounceReference, LitVaultAloneGivesItsProjectedSolidAngle) {
  // Only the vault (z = 5) is lit: the bounce at a floor point is ρ E Ω⊥(vault) / π (Lambert's
  // polygon, interior_geometry.h), which tests the cosine weighting of the directions.
  const Scene scene = closed_box({0.5, 0.5, 0.5});
  const InteriorReference ref(scene);
  const BounceReference bounce(ref, [](glm::dvec3 x, glm::dvec3) { return x.z > 4.999 ? Xyz{1, 1, 1} : Xyz{}; });
  const std::vector<glm::dvec3> vault{{-5, -5, 5}, {5, -5, 5}, {5, 5, 5}, {-5, 5, 5}};
  for (const glm::dvec3 p : {glm::dvec3{0, 0, 0}, glm::dvec3{3.5, -4, 0}}) {
    const double want = 0.5 * projected_solid_angle(p, {0, 0, 1}, vault) / std::numbers::pi;
    BounceOptions o;
    o.rays = 4096;
    const BounceResult r = bounce.irradiance(p, {0, 0, 1}, o);
    EXPECT_GT(r.standard_error.y, 0);
    EXPECT_LT(std::abs(r.irradiance.y - want), 4 * r.standard_error.y) << p.x;
    EXPECT_LT(rel(r.irradiance.y, want), 0.01) << p.x;
  }
  // A wall point sees the vault at a grazing angle: much less.
  BounceOptions o;
  o.rays = 4096;
  const glm::dvec3 w{-5, 0, 1};
  const double want = 0.5 * projected_solid_angle(w, {1, 0, 0}, vault) / std::numbers::pi;
  EXPECT_LT(rel(bounce.irradiance(w, {1, 0, 0}, o).irradiance.y, want), 0.01);
}

TEST(BounceReference, RaysThroughTheWindowCarryNothing) {
  // The box room with a uniform first light on every surface: a floor point sees walls and vault
  // (ρ = 0.5, its own floor not at all) except for the opening, whose rays leave through the pane:
  // E = 0.5 E₀ (1 − Ω⊥(pane) / π).
  const Scene scene = load_scene(kScenes / "box_room.toml");
  const InteriorReference ref(scene);
  const BounceReference bounce(ref, [](glm::dvec3, glm::dvec3) { return Xyz{1, 1, 1}; });
  const std::vector<glm::dvec3> pane{{-1, -5, 1.5}, {1, -5, 1.5}, {1, -5, 3.5}, {-1, -5, 3.5}};
  const glm::dvec3 p{0.3, -3.5, 0}, n{0, 0, 1};
  const double omega = projected_solid_angle(p, n, pane);
  ASSERT_GT(omega / std::numbers::pi, 0.03);  // the opening matters at this point
  const double want = 0.5 * (1 - omega / std::numbers::pi);
  BounceOptions o;
  o.rays = 4096;
  const BounceResult r = bounce.irradiance(p, n, o);
  EXPECT_LT(std::abs(r.irradiance.y - want), 4 * r.standard_error.y + 1e-4);
  EXPECT_LT(rel(r.irradiance.y, want), 0.005);
}

TEST(BounceReference, GlassBeforeStoneCarriesNothing) {
  // The box room's pane 0.1 m inside a closed box (stone right behind the glass): a ray that crosses
  // the pane before it meets the wall leaves through the glass and carries 0, E = ρ E₀ (1 − Ω⊥/π).
  Scene scene = load_scene(kScenes / "box_room.toml");
  scene.windows[0].center.y = -4.9;
  scene.interior = closed_box({0.5, 0.5, 0.5}).interior;
  const InteriorReference ref(scene);
  const BounceReference bounce(ref, [](glm::dvec3, glm::dvec3) { return Xyz{1, 1, 1}; });
  const std::vector<glm::dvec3> pane{{-1, -4.9, 1.5}, {1, -4.9, 1.5}, {1, -4.9, 3.5}, {-1, -4.9, 3.5}};
  const glm::dvec3 p{0.3, -3.5, 0}, n{0, 0, 1};
  const double want = 0.5 * (1 - projected_solid_angle(p, n, pane) / std::numbers::pi);
  BounceOptions o;
  o.rays = 4096;
  EXPECT_LT(rel(bounce.irradiance(p, n, o).irradiance.y, want), 0.005);
}

TEST(BounceReference, TriangleWindingDoesNotMatter) {
  // Each vertex's normal is turned to face the ray, so a mesh wound the other way gives the same light.
  const Scene scene = load_scene(kScenes / "box_room.toml");
  Scene flipped = scene;
  for (std::size_t t = 0; t < flipped.interior->mesh.triangle_count(); ++t)
    std::swap(flipped.interior->mesh.triangles[3 * t + 1], flipped.interior->mesh.triangles[3 * t + 2]);
  const FramePipeline pipeline(scene);
  const Frame f = pipeline.at(sun_at(180, 60));
  const InteriorReference a(scene), b(flipped);
  BounceOptions o;
  o.rays = 256;
  o.bounces = 2;
  const Xyz ea = bounce_irradiance(a, *f.lighting.interior, {0, 5, 2}, {0, -1, 0}, o).irradiance;
  const Xyz eb = bounce_irradiance(b, *f.lighting.interior, {0, 5, 2}, {0, -1, 0}, o).irradiance;
  ASSERT_GT(ea.y, 0);
  EXPECT_NEAR(eb.y, ea.y, 1e-9 * ea.y);
}

TEST(BounceReference, PoolBrightensTheWallNextToIt) {
  // The sun high in the south (60°) lays the pool on the floor near the south wall (y ∈ [−4.1, −3.0]):
  // the south wall next to it (which sees no sky through its own window) receives ten times the bounce of the
  // north wall, which sees the window's sky directly but the pool from 8 m.
  const Scene scene = load_scene(kScenes / "box_room.toml");
  const FramePipeline pipeline(scene);
  const Frame f = pipeline.at(sun_at(180, 60));
  const InteriorLighting& light = *f.lighting.interior;
  const InteriorReference ref(scene);
  const BounceReference bounce(ref, light);
  BounceOptions o;
  o.rays = 1024;
  const BounceResult south = bounce.irradiance({0, -5, 0.5}, {0, 1, 0}, o);
  const BounceResult north = bounce.irradiance({0, 5, 0.5}, {0, -1, 0}, o);
  EXPECT_GT(south.irradiance.y, 10 * north.irradiance.y);
  EXPECT_GT(north.irradiance.y, 0);
  // The pool's direct light is what the bounce carries: the first light on the floor there.
  EXPECT_GT(bounce.first_light({0, -3.5, 1e-3}, {0, 0, 1}).y, 10 * bounce.first_light({0, 3.5, 1e-3}, {0, 0, 1}).y);
}

TEST(BounceReference, BounceOffARedFloorIsRed) {
  // The vault above the pool: with a red floor (ρ_X high, ρ_Z low) its bounce turns red against the
  // same room with a grey floor.
  Scene grey = load_scene(kScenes / "box_room.toml");
  Scene red = grey;
  for (InteriorMaterial& m : red.interior->materials)
    if (m.name == "paving") m.reflectance = {0.6, 0.3, 0.05};
  const auto bounce_at = [](const Scene& scene) {
    const FramePipeline pipeline(scene);
    const Frame f = pipeline.at(sun_at(180, 60));
    const InteriorReference ref(scene);
    BounceOptions o;
    o.rays = 1024;
    return bounce_irradiance(ref, *f.lighting.interior, {0, -3.5, 5}, {0, 0, -1}, o).irradiance;
  };
  const Xyz g = bounce_at(grey), r = bounce_at(red);
  ASSERT_GT(g.y, 0);
  EXPECT_GT(r.x / r.y, 1.4 * (g.x / g.y));
  EXPECT_LT(r.z / r.y, 0.5 * (g.z / g.y));
}

TEST(BounceReference, NightIsExactlyZero) {
  const Scene scene = load_scene(kScenes / "box_room.toml");
  const FramePipeline pipeline(scene);
  const Frame f = pipeline.at(sun_at(180, -30));
  const InteriorLighting& light = *f.lighting.interior;
  ASSERT_FALSE(light.sun_up);
  const InteriorReference ref(scene);
  BounceOptions o;
  o.rays = 256;
  o.bounces = 3;
  const BounceResult r = bounce_irradiance(ref, light, {0, 0, 0}, {0, 0, 1}, o);
  EXPECT_EQ(r.irradiance.x, 0.0);
  EXPECT_EQ(r.irradiance.y, 0.0);
  EXPECT_EQ(r.irradiance.z, 0.0);
  EXPECT_EQ(r.standard_error.y, 0.0);
}

TEST(BounceReference, StandardErrorShrinksAsOneOverRootN) {
  // The lit box room, a floor point away from the pool: the estimate is deterministic, its standard
  // error falls as 1/√N (64 → 1024 rays: a quarter), and it covers the error against 16384 rays.
  const Scene scene = load_scene(kScenes / "box_room.toml");
  const FramePipeline pipeline(scene);
  const Frame f = pipeline.at(sun_at(180, 40));
  const InteriorReference ref(scene);
  const BounceReference bounce(ref, *f.lighting.interior);
  const glm::dvec3 p{2.5, 3, 0}, n{0, 0, 1};
  const auto at = [&](int rays) {
    BounceOptions o;
    o.rays = rays;
    return bounce.irradiance(p, n, o);
  };
  const BounceResult a = at(64), b = at(1024), best = at(16384);
  EXPECT_EQ(at(64).irradiance.y, a.irradiance.y);
  ASSERT_GT(a.standard_error.y, 0);
  const double ratio = b.standard_error.y / a.standard_error.y;
  EXPECT_GT(ratio, 0.18);
  EXPECT_LT(ratio, 0.34);
  EXPECT_LT(std::abs(a.irradiance.y - best.irradiance.y), 4 * a.standard_error.y);
  EXPECT_LT(std::abs(b.irradiance.y - best.irradiance.y), 4 * b.standard_error.y);
}

}  // namespace
}  // namespace vitrail
