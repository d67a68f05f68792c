#include "core/window_geometry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <set>

#include <GeographicLib/Math.hpp>
#include <glm/geometric.hpp>

#include "core/error.h"

namespace vitrail {

namespace {

RenderVertex vertex(glm::dvec3 world, glm::dvec2 uv, std::int32_t surface, glm::dvec3 cap = glm::dvec3{0}) {
  RenderVertex v{};
  v.position[0] = static_cast<float>(world.x);
  v.position[1] = static_cast<float>(world.y);
  v.position[2] = static_cast<float>(world.z);
  v.uv[0] = static_cast<float>(uv.x);
  v.uv[1] = static_cast<float>(uv.y);
  v.cap[0] = static_cast<float>(cap.x);
  v.cap[1] = static_cast<float>(cap.y);
  v.cap[2] = static_cast<float>(cap.z);
  v.surface = surface;
  return v;
}

// A quad given counter-clockwise in (u, v), i.e. as seen from outside the window (u × v = n): its two
// triangles are emitted the other way round, counter-clockwise as seen from the interior.
void add_quad(WindowGeometry& g, std::vector<std::uint32_t>& indices, const Window& w, const glm::dvec2 (&uv)[4],
              std::int32_t surface, glm::dvec3 cap) {
  const auto base = static_cast<std::uint32_t>(g.vertices.size());
  for (const glm::dvec2& q : uv) g.vertices.push_back(vertex(w.frame.to_world(w.center, q), q, surface, cap));
  indices.insert(indices.end(), {base, base + 2, base + 1, base, base + 3, base + 2});
}

}  // namespace

WindowGeometry build_window_geometry(const Scene& scene, double margin_m) {
  VITRAIL_CHECK(margin_m > 0);
  WindowGeometry g;
  std::vector<std::set<std::array<long long, 4>>> window_edges(scene.windows.size());  // every pane edge, per window
  for (std::size_t p = 0; p < scene.panes.size(); ++p) {
    const Pane& pane = scene.panes[p];
    const Window& w = scene.windows[static_cast<std::size_t>(pane.window)];
    // Three vertices of its own per triangle: vertex k carries in cap[k] its altitude h_k over the opposite
    // edge (0 in the other two), so that the interpolated cap is the distance to the triangle's three
    // edges — a lower bound of the distance to the pane's border, with which glass.frag skips its came loop.
    const std::vector<std::uint32_t> tri = triangulate(pane.polygon);  // CCW in (u, v)
    for (std::size_t t = 0; t + 2 < tri.size(); t += 3) {
      const glm::dvec2 q[3] = {pane.polygon[tri[t]], pane.polygon[tri[t + 2]], pane.polygon[tri[t + 1]]};
      const double twice_area = std::abs((q[1].x - q[0].x) * (q[2].y - q[0].y) - (q[1].y - q[0].y) * (q[2].x - q[0].x));
      const auto base = static_cast<std::uint32_t>(g.vertices.size());
      for (int k = 0; k < 3; ++k) {
        const double opposite = glm::length(q[(k + 2) % 3] - q[(k + 1) % 3]);
        glm::dvec3 cap{0};
        cap[k] = opposite > 0 ? twice_area / opposite : 0.0;
        g.vertices.push_back(vertex(w.frame.to_world(w.center, q[k]), q[k], static_cast<std::int32_t>(p), cap));
      }
      g.pane_indices.insert(g.pane_indices.end(), {base, base + 1, base + 2});
    }

    const double r = w.came_width_mm / 2000.0;  // half the came width, metres
    if (!(r > 0)) continue;
    // The glass draws its own lead; the came quads only show where there is no glass, so an edge that
    // another pane of the window shares (the same two vertices, the other way round) needs none.
    const auto key = [](glm::dvec2 a, glm::dvec2 b) {
      const auto q = [](double x) { return static_cast<long long>(std::llround(x * 1e6)); };
      return std::array<long long, 4>{q(a.x), q(a.y), q(b.x), q(b.y)};
    };
    std::set<std::array<long long, 4>>& edges = window_edges[static_cast<std::size_t>(pane.window)];
    if (edges.empty())
      for (int other : w.panes)
        for (std::size_t i = 0, m = scene.panes[static_cast<std::size_t>(other)].polygon.size(); i < m; ++i) {
          const Polygon& poly = scene.panes[static_cast<std::size_t>(other)].polygon;
          edges.insert(key(poly[i], poly[(i + 1) % m]));
        }
    const std::size_t n = pane.polygon.size();
    const auto outer = [&](std::size_t i) {
      return !edges.count(key(pane.polygon[(i + 1) % n], pane.polygon[i]));
    };
    for (std::size_t i = 0; i < n; ++i) {
      const glm::dvec2 a = pane.polygon[i], b = pane.polygon[(i + 1) % n];
      const double len = glm::length(b - a);
      if (len > 0 && outer(i)) {  // a valid polygon has no zero-length edge; a hand-built one may
        const glm::dvec2 t = (b - a) / len, m{-t.y, t.x};
        const glm::dvec2 strip[4] = {a - r * m, b - r * m, b + r * m, a + r * m};
        add_quad(g, g.came_indices, w, strip, kCameSurface, glm::dvec3{0});
      }
      if (!outer(i) && !outer((i + n - 1) % n)) continue;  // a vertex inside the window
      // The joint: the square around the vertex, cut to its disk by the fragment shader.
      const glm::dvec2 joint[4] = {a + glm::dvec2{-r, -r}, a + glm::dvec2{r, -r}, a + glm::dvec2{r, r},
                                   a + glm::dvec2{-r, r}};
      add_quad(g, g.came_indices, w, joint, kCameSurface, glm::dvec3{a.x, a.y, r});
    }
  }

  glm::dvec3 lo = scene.camera.position, hi = scene.camera.position;
  for (const RenderVertex& v : g.vertices) {
    const glm::dvec3 q{v.position[0], v.position[1], v.position[2]};
    lo = glm::min(lo, q);
    hi = glm::max(hi, q);
  }
  if (scene.interior)  // the far plane must reach the interior's farthest wall too
    for (glm::vec3 v : scene.interior->mesh.vertices) {
      lo = glm::min(lo, glm::dvec3(v));
      hi = glm::max(hi, glm::dvec3(v));
    }
  g.box_min = lo - margin_m;
  g.box_max = hi + margin_m;

  // The box, each face counter-clockwise seen from inside: its geometric normal points inward.
  const glm::dvec3 c = 0.5 * (g.box_min + g.box_max);
  const auto corner = [&](int k) {
    return glm::dvec3{(k & 1) ? g.box_max.x : g.box_min.x, (k & 2) ? g.box_max.y : g.box_min.y,
                      (k & 4) ? g.box_max.z : g.box_min.z};
  };
  const auto base = static_cast<std::uint32_t>(g.vertices.size());
  for (int k = 0; k < 8; ++k) g.vertices.push_back(vertex(corner(k), glm::dvec2{0}, kEnclosureSurface));
  constexpr int faces[6][4] = {{0, 2, 6, 4}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 5, 7, 6}};
  for (const auto& f : faces) {
    for (const auto& tri : {std::array<int, 3>{f[0], f[1], f[2]}, std::array<int, 3>{f[0], f[2], f[3]}}) {
      const glm::dvec3 a = corner(tri[0]), b = corner(tri[1]), d = corner(tri[2]);
      const bool inward = glm::dot(glm::cross(b - a, d - a), c - a) > 0;
      const std::uint32_t i0 = base + static_cast<std::uint32_t>(tri[0]);
      const std::uint32_t i1 = base + static_cast<std::uint32_t>(tri[1]);
      const std::uint32_t i2 = base + static_cast<std::uint32_t>(tri[2]);
      if (inward)
        g.enclosure_indices.insert(g.enclosure_indices.end(), {i0, i1, i2});
      else
        g.enclosure_indices.insert(g.enclosure_indices.end(), {i0, i2, i1});
    }
  }
  return g;
}

CameraModel CameraModel::from(const Camera& camera, int width, int height, double near_m, double far_m) {
  if (width < 1 || height < 1)
    throw InputError("image size " + std::to_string(width) + "x" + std::to_string(height) + " must be at least 1x1");
  if (!(camera.fov_deg > 0 && camera.fov_deg < 180))
    throw InputError("camera fov " + std::to_string(camera.fov_deg) + " deg is outside (0, 180)");
  const glm::dvec3 d = camera.look_at - camera.position;
  const double len = glm::length(d);
  if (!(len > 0) || !std::isfinite(len)) throw InputError("camera look_at must differ from its position");
  VITRAIL_CHECK(near_m > 0 && far_m > near_m);
  CameraModel m;
  m.position = camera.position;
  m.forward = d / len;
  glm::dvec3 world_up{0, 0, 1};
  if (glm::length(glm::cross(m.forward, world_up)) < 1e-9) world_up = {0, 1, 0};  // looking straight up or down
  m.right = glm::normalize(glm::cross(m.forward, world_up));
  m.up = glm::cross(m.right, m.forward);
  m.fov_deg = camera.fov_deg;
  m.width = width;
  m.height = height;
  m.near_m = near_m;
  m.far_m = far_m;
  return m;
}

namespace {
double tan_half(double fov_deg) {
  double s, c;
  GeographicLib::Math::sincosd(fov_deg / 2, s, c);
  return s / c;
}
}  // namespace

glm::dvec3 CameraModel::ray_at(double x, double y) const {
  const double xn = 2 * x / width - 1, yn = 1 - 2 * y / height;
  const double t = tan_half(fov_deg);
  return glm::normalize(forward + t * (aspect() * xn * right + yn * up));
}

glm::dmat4 CameraModel::view_projection_d() const {
  // View: rows right, up, −forward (a right-handed eye frame looking down −z, as glm::lookAt builds it).
  glm::dmat4 view(1.0);
  for (int k = 0; k < 3; ++k) {
    view[k][0] = right[k];
    view[k][1] = up[k];
    view[k][2] = -forward[k];
  }
  view[3][0] = -glm::dot(right, position);
  view[3][1] = -glm::dot(up, position);
  view[3][2] = glm::dot(forward, position);
  // OpenGL perspective (glm::perspectiveRH_NO): NDC z in [−1, 1].
  const double f = 1 / tan_half(fov_deg);
  glm::dmat4 proj(0.0);
  proj[0][0] = f / aspect();
  proj[1][1] = f;
  proj[2][2] = -(far_m + near_m) / (far_m - near_m);
  proj[2][3] = -1;
  proj[3][2] = -2 * far_m * near_m / (far_m - near_m);
  return proj * view;
}

glm::mat4 CameraModel::view_projection() const { return glm::mat4(view_projection_d()); }

glm::dvec2 CameraModel::project(glm::dvec3 world) const {
  const glm::dvec4 clip = view_projection_d() * glm::dvec4(world, 1.0);
  return {(clip.x / clip.w + 1) / 2 * width, (1 - clip.y / clip.w) / 2 * height};
}

PixelSteps pixel_steps(const CameraModel& c) {
  const double t = tan_half(c.fov_deg);
  return {2 * t * c.aspect() / c.width * c.right, -2 * t / c.height * c.up};
}

UvFootprint uv_footprint(const CameraModel& camera, const PixelSteps& steps, const WindowFrame& frame, glm::dvec3 point) {
  const glm::dvec3 d = point - camera.position;
  const double lambda = glm::dot(d, camera.forward), dn = glm::dot(d, frame.n);
  if (!(std::abs(dn) > 0)) return {};
  const auto step = [&](glm::dvec3 s) {
    const glm::dvec3 dp = lambda * (s - (glm::dot(s, frame.n) / dn) * d);
    return glm::dvec2{glm::dot(dp, frame.u), glm::dot(dp, frame.v)};
  };
  return {step(steps.x), step(steps.y)};
}

CameraModel camera_for(const Scene& scene, const WindowGeometry& geometry, int width, int height) {
  return camera_for(scene.camera, geometry, width, height);
}

CameraModel camera_for(const Camera& camera, const WindowGeometry& geometry, int width, int height) {
  double far_m = 0;
  for (int k = 0; k < 8; ++k) {
    const glm::dvec3 q{(k & 1) ? geometry.box_max.x : geometry.box_min.x, (k & 2) ? geometry.box_max.y : geometry.box_min.y,
                       (k & 4) ? geometry.box_max.z : geometry.box_min.z};
    far_m = std::max(far_m, glm::length(q - camera.position));
  }
  return CameraModel::from(camera, width, height, camera.near_m, 1.01 * far_m + 1.0);
}

}  // namespace vitrail
