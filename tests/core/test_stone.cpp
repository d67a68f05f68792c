// The look of the stone (issues 11 and 12): smooth shading of curved stone (smooth_corner_normals,
// interior_geometry.h), creases kept where the stone turns sharply.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "core/interior_geometry.h"

namespace vitrail {
namespace {

// A half cylinder of radius 1 in n facets (a vault, or a round pier seen from the room), its own
// vertices per facet (as a generator may write them), plus a floor quad meeting it at a right angle.
Mesh half_cylinder(int n) {
  Mesh m;
  m.object_names = {"vault", "floor"};
  for (int i = 0; i < n; ++i) {
    const double a0 = std::numbers::pi * i / n, a1 = std::numbers::pi * (i + 1) / n;
    const glm::vec3 p0(std::cos(a0), 0, std::sin(a0)), p1(std::cos(a1), 0, std::sin(a1));
    const auto base = static_cast<std::uint32_t>(m.vertices.size());
    m.vertices.insert(m.vertices.end(), {p0, p1, p1 + glm::vec3(0, 1, 0), p0 + glm::vec3(0, 1, 0)});
    // Wound so that the normal points to the axis (the room's air is inside).
    m.triangles.insert(m.triangles.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    m.triangle_object.insert(m.triangle_object.end(), {0, 0});
  }
  const auto base = static_cast<std::uint32_t>(m.vertices.size());
  m.vertices.insert(m.vertices.end(), {{-1, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 1, 0}});
  m.triangles.insert(m.triangles.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  m.triangle_object.insert(m.triangle_object.end(), {1, 1});
  return m;
}

TEST(SmoothStone, CurvedStoneIsSmoothAndCreasesStay) {
  const int n = 12;  // 15° between facets: under the crease angle
  const Mesh m = half_cylinder(n);
  const std::vector<glm::dvec3> c = smooth_corner_normals(m);
  ASSERT_EQ(c.size(), 3 * m.triangle_count());
  for (std::size_t t = 0; t < 2 * static_cast<std::size_t>(n); ++t)
    for (int k = 0; k < 3; ++k) {
      const glm::vec3 p = m.vertices[m.triangles[3 * t + k]];
      const glm::dvec3 radial = -glm::normalize(glm::dvec3(p.x, 0, p.z));  // toward the axis
      const bool end = std::abs(p.z) < 1e-6;  // the springing: only one facet there
      if (end) continue;
      // An inner corner: the mean of its two facets is the true radial normal of the cylinder.
      EXPECT_NEAR(glm::dot(c[3 * t + k], radial), 1.0, 1e-9) << "triangle " << t << " corner " << k;
    }
  // The floor (another object, at a right angle to the springing facets) keeps its face normal.
  for (std::size_t t = 2 * n; t < m.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(c[3 * t + k].z, 1.0, 1e-12);
  // Facets 45° apart (a square-ish pier, 4 facets over 180°) stay creased: each corner its face normal.
  const Mesh sharp = half_cylinder(4);
  const std::vector<glm::dvec3> s = smooth_corner_normals(sharp);
  for (std::size_t t = 0; t < 8; ++t) {
    const glm::dvec3 a = sharp.vertices[sharp.triangles[3 * t]], b = sharp.vertices[sharp.triangles[3 * t + 1]],
                     cc = sharp.vertices[sharp.triangles[3 * t + 2]];
    const glm::dvec3 f = glm::normalize(glm::cross(b - a, cc - a));
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(glm::dot(s[3 * t + k], f), 1.0, 1e-12);
  }
}

}  // namespace
}  // namespace vitrail
