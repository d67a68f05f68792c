// The geometry both renderers share (core/window_geometry.h): the camera's pixel centres against its
// view-projection matrix, and the GPU's triangles (panes, came strips, round joints, enclosure) against
// the CPU ray caster's surface rules (docs/rendering.md).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>

#include "core/error.h"
#include "core/render_cpu.h"
#include "core/window_geometry.h"

namespace vitrail {
namespace {

constexpr double kPi = std::numbers::pi;

Pane pane(const char* id, const char* glass, Polygon polygon) { return Pane{id, glass, std::move(polygon), 0}; }

// One south window at (0, 0, 3), the camera 4 m inside looking at its centre.
Scene window_scene(std::vector<Pane> panes, double came_mm) {
  Scene s;
  Window w;
  w.name = "w";
  w.center = {0, 0, 3};
  w.came_width_mm = came_mm;
  w.frame = WindowFrame::from(180, 90);
  for (std::size_t i = 0; i < panes.size(); ++i) w.panes.push_back(static_cast<int>(i));
  s.windows = {w};
  s.panes = std::move(panes);
  s.camera.position = w.center - 4.0 * w.frame.n;
  s.camera.look_at = w.center;
  return s;
}

glm::dvec3 at(const Scene& s, double u, double v) { return s.windows[0].frame.to_world(s.windows[0].center, {u, v}); }

TEST(WindowGeometry, CameraPixelCentresAgreeWithTheViewProjection) {
  Scene s = window_scene({pane("w/a", "clear-float", {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}})}, 0);
  s.camera.look_at = {0.7, 0.3, 4.1};  // oblique, so no axis is special
  const CameraModel cam = CameraModel::from(s.camera, 320, 200);
  const glm::mat4 vp = cam.view_projection();
  for (const auto& [i, j] : {std::pair{0, 0}, {319, 0}, {0, 199}, {319, 199}, {160, 100}, {37, 151}}) {
    const glm::dvec3 d = cam.ray(i, j);
    for (double t : {0.5, 7.0, 300.0}) {
      const glm::dvec3 p = cam.position + t * d;
      const glm::dvec2 q = cam.project(p);
      EXPECT_NEAR(q.x, i + 0.5, 1e-9);
      EXPECT_NEAR(q.y, j + 0.5, 1e-9);
      const glm::vec4 clip = vp * glm::vec4(glm::vec3(p), 1.f);  // what the GPU computes
      EXPECT_NEAR((clip.x / clip.w + 1) / 2 * 320, i + 0.5, 2e-3);
      EXPECT_NEAR((1 - clip.y / clip.w) / 2 * 200, j + 0.5, 2e-3);
    }
  }
  EXPECT_GT(glm::dot(cam.ray(0, 0), cam.up), 0.0);  // top row looks up
  EXPECT_LT(glm::dot(cam.ray(0, 0), cam.right), 0.0);
  const glm::dvec4 n = cam.view_projection_d() * glm::dvec4(cam.position + cam.near_m * cam.forward, 1);
  const glm::dvec4 far = cam.view_projection_d() * glm::dvec4(cam.position + cam.far_m * cam.forward, 1);
  EXPECT_NEAR(n.z / n.w, -1, 1e-9);
  EXPECT_NEAR(far.z / far.w, 1, 1e-9);
  // Vertical fov: the top edge of the image is fov/2 above the axis.
  EXPECT_NEAR(std::acos(glm::dot(cam.ray_at(160, 0), cam.forward)) * 180 / kPi, 30.0, 1e-9);
  EXPECT_THROW(CameraModel::from(Camera{{1, 1, 1}, {1, 1, 1}, 60}, 4, 4), InputError);
}

// What the rasteriser covers at window-local q, from the GPU geometry: a pane triangle wins over a came
// triangle (a joint only inside its disk), and glass.frag makes a pane fragment lead within half the
// came width `half_came` of the pane's own outline (its border_distance loop).
std::int32_t rasterised(const Scene& s, const WindowGeometry& g, glm::dvec2 q, double half_came) {
  const auto covers = [&](const std::vector<std::uint32_t>& idx, std::size_t t) {
    glm::dvec2 p[3];
    for (int k = 0; k < 3; ++k) p[k] = {g.vertices[idx[t + k]].uv[0], g.vertices[idx[t + k]].uv[1]};
    const auto side = [&](glm::dvec2 a, glm::dvec2 b) { return (b.x - a.x) * (q.y - a.y) - (b.y - a.y) * (q.x - a.x); };
    const double s0 = side(p[0], p[1]), s1 = side(p[1], p[2]), s2 = side(p[2], p[0]);
    return (s0 >= 0 && s1 >= 0 && s2 >= 0) || (s0 <= 0 && s1 <= 0 && s2 <= 0);
  };
  for (std::size_t t = 0; t < g.pane_indices.size(); t += 3) {
    if (!covers(g.pane_indices, t)) continue;
    const std::int32_t pane = g.vertices[g.pane_indices[t]].surface;
    glm::dvec2 grad;
    return border_distance(s.panes[static_cast<std::size_t>(pane)].polygon, q, grad) < half_came ? kCameSurface : pane;
  }
  for (std::size_t t = 0; t < g.came_indices.size(); t += 3) {
    const RenderVertex& v = g.vertices[g.came_indices[t]];
    if (covers(g.came_indices, t) && (v.cap[2] == 0 || glm::length(q - glm::dvec2{v.cap[0], v.cap[1]}) < v.cap[2]))
      return kCameSurface;
  }
  return kEnclosureSurface;
}

TEST(WindowGeometry, GpuGeometryCoversWhatTheRayCasterSees) {
  // A concave L-shaped pane and the square in its notch, 6 cm cames: the triangles (ear clipping), came
  // strips and round joints classify every window point as the CPU rule does.
  const Scene s = window_scene({pane("w/l", "chromium-green", {{-1, -1}, {1, -1}, {1, 0}, {0, 0}, {0, 1}, {-1, 1}}),
                                pane("w/sq", "copper-ruby", {{0, 0}, {1, 0}, {1, 1}, {0, 1}})},
                               60);
  const WindowGeometry g = build_window_geometry(s);
  const CameraModel cam = camera_for(s, g, 64, 64);
  const SceneTracer tracer(s, true);
  int mismatches = 0, tested = 0;
  for (double v = -1.13; v < 1.13; v += 0.00917) {
    for (double u = -1.13; u < 1.13; u += 0.00731) {
      const glm::dvec2 q{u, v};
      double margin = INFINITY;  // distance to any classification boundary
      for (const Pane& p : s.panes) {
        const double d = distance_to_border(p.polygon, q);
        margin = std::min({margin, d, std::abs(d - 0.03)});
      }
      if (margin < 1e-6) continue;
      ++tested;
      if (rasterised(s, g, q, 0.03) != tracer.trace(cam, glm::normalize(at(s, u, v) - cam.position)).surface) ++mismatches;
    }
  }
  EXPECT_GT(tested, 70000);
  EXPECT_EQ(mismatches, 0);
  // Winding: every pane and came triangle faces the interior (geometric normal along −n), and the pane
  // triangles tile the polygons' areas.
  const glm::dvec3 n = s.windows[0].frame.n;
  double area = 0;
  for (const auto* idx : {&g.pane_indices, &g.came_indices}) {
    for (std::size_t t = 0; t < idx->size(); t += 3) {
      glm::dvec3 p[3];
      for (int k = 0; k < 3; ++k) {
        const RenderVertex& rv = g.vertices[(*idx)[t + static_cast<std::size_t>(k)]];
        p[k] = {rv.position[0], rv.position[1], rv.position[2]};
      }
      const glm::dvec3 c = glm::cross(p[1] - p[0], p[2] - p[0]);
      ASSERT_LT(glm::dot(c, n), 0.0);
      if (idx == &g.pane_indices) area += glm::length(c) / 2;
    }
  }
  EXPECT_NEAR(area, 4.0, 1e-5);
  // The enclosure holds the camera and the window, its faces point inward.
  for (std::size_t t = 0; t < g.enclosure_indices.size(); t += 3) {
    const RenderVertex& a = g.vertices[g.enclosure_indices[t]];
    const RenderVertex& b = g.vertices[g.enclosure_indices[t + 1]];
    const RenderVertex& c = g.vertices[g.enclosure_indices[t + 2]];
    const glm::dvec3 pa{a.position[0], a.position[1], a.position[2]}, pb{b.position[0], b.position[1], b.position[2]},
        pc{c.position[0], c.position[1], c.position[2]};
    EXPECT_GT(glm::dot(glm::cross(pb - pa, pc - pa), s.camera.position - pa), 0.0);
  }
  EXPECT_EQ(g.enclosure_indices.size(), 36u);
  EXPECT_TRUE(glm::all(glm::lessThan(g.box_min, s.camera.position)) && glm::all(glm::greaterThan(g.box_max, at(s, 1, 1))));
}

}  // namespace
}  // namespace vitrail
