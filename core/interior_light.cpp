#include "core/interior_light.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <random>

#include <glm/geometric.hpp>

#include "core/error.h"
#include "core/glass.h"
#include "core/occlusion.h"
#include "core/parallel.h"
#include "core/polygon.h"

namespace vitrail {

namespace {

Xyz scaled(double k, const Xyz& c) { return {k * c.x, k * c.y, k * c.z}; }
Xyz sum(const Xyz& a, const Xyz& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }

// Shirley & Chiu's concentric map [−1, 1]² → unit disk (area-preserving), as occlusion.cpp.
glm::dvec2 concentric(double a, double b) {
  if (a == 0 && b == 0) return {0, 0};
  constexpr double q = std::numbers::pi / 4;
  if (std::abs(a) > std::abs(b)) return a * glm::dvec2{std::cos(q * b / a), std::sin(q * b / a)};
  return b * glm::dvec2{std::cos(std::numbers::pi / 2 - q * a / b), std::sin(std::numbers::pi / 2 - q * a / b)};
}

}  // namespace

double lobe_sigma(double n) { return 1.0 / std::sqrt(n + 3.0); }

double spread_tan_radius(double n) {
  const double ts = std::tan(kSunRadiusDeg * std::numbers::pi / 180.0);
  if (!(n > 0)) return ts;
  const double s = lobe_sigma(n);
  return 2.0 * std::sqrt(ts * ts / 4.0 + s * s);
}

std::vector<glm::dvec3> lobe_directions(glm::dvec3 sun, double n, int count) {
  VITRAIL_CHECK(n > 0 && count >= 1);
  const std::vector<glm::dvec3> disk = sun_disk_directions(sun, count);
  const glm::dvec3 helper = std::abs(sun.z) < 0.9 ? glm::dvec3{0, 0, 1} : glm::dvec3{1, 0, 0};
  const glm::dvec3 t1 = glm::normalize(glm::cross(helper, sun)), t2 = glm::cross(sun, t1);
  const int nx = std::max(1, static_cast<int>(std::floor(std::sqrt(count))));
  const int ny = (count + nx - 1) / nx;
  std::mt19937_64 rng(0x10be5eedu);
  std::uniform_real_distribution<double> jitter(0, 1);
  // The sun sample paired with lobe cell i: a stride coprime with count (so a permutation), chosen
  // near count / φ so that neighbouring lobe cells take sun samples far apart.
  std::size_t stride = std::max<std::size_t>(1, static_cast<std::size_t>(0.618 * count));
  while (std::gcd(stride, static_cast<std::size_t>(count)) != 1) ++stride;
  std::vector<glm::dvec3> out;
  out.reserve(static_cast<std::size_t>(count));
  for (int j = 0; j < ny && static_cast<int>(out.size()) < count; ++j)
    for (int i = 0; i < nx && static_cast<int>(out.size()) < count; ++i) {
      const double a = 2 * (i + jitter(rng)) / nx - 1, b = 2 * (j + jitter(rng)) / ny - 1;
      const glm::dvec2 c = concentric(a, b);
      const double u = std::min(1.0, glm::dot(c, c));  // uniform in [0, 1]: the cone share
      // Share of cosⁿθ (per solid angle, hemisphere) within θ: 1 − cos^(n+1)θ = u.
      const double mu = std::pow(1.0 - u, 1.0 / (n + 1.0));
      const double st = std::sqrt(std::max(0.0, 1.0 - mu * mu));
      const double r = std::sqrt(glm::dot(c, c));
      const glm::dvec2 phi = r > 0 ? c / r : glm::dvec2{1, 0};
      const std::size_t k = (out.size() * stride) % static_cast<std::size_t>(count);
      out.push_back(glm::normalize(mu * disk[k] + st * (phi.x * t1 + phi.y * t2)));
    }
  return out;
}

std::vector<double> pane_lobe_exponents(const Scene& scene) {
  std::vector<double> out(scene.panes.size(), 0.0);
  if (!scene.fidelity.lobe_spread) return out;
  for (std::size_t k = 0; k < scene.panes.size(); ++k) {
    const double n = find_glass(scene.panes[k].glass).scatter_exponent;
    if (n < kLobeFloatExponent) out[k] = n;
  }
  return out;
}

InteriorReference::InteriorReference(const Scene& scene) : scene_(scene), windows_(interior_windows(scene)) {
  VITRAIL_CHECK(scene.interior.has_value());
  interior_ = std::make_unique<RayScene>(scene.interior->mesh);
  if (scene.building && scene.building->triangle_count() > 0) building_ = std::make_unique<RayScene>(*scene.building);
  lobe_ = pane_lobe_exponents(scene);
  for (double n : lobe_)
    if (n > 0 && std::find(lobe_n_.begin(), lobe_n_.end(), n) == lobe_n_.end()) lobe_n_.push_back(n);
  std::sort(lobe_n_.begin(), lobe_n_.end());
  // About 4 cells per pane, square; each pane listed in every cell its bounding box meets.
  bins_.resize(windows_.size());
  for (std::size_t w = 0; w < windows_.size(); ++w) {
    const InteriorWindow& win = windows_[w];
    PaneBins& b = bins_[w];
    const std::vector<int>& ids = scene.windows[w].panes;
    const glm::dvec2 ext = glm::max(win.hi - win.lo, glm::dvec2(1e-9));
    b.cell = std::sqrt(ext.x * ext.y / (4.0 * static_cast<double>(std::max<std::size_t>(1, ids.size()))));
    b.nx = std::clamp<std::int64_t>(static_cast<std::int64_t>(std::ceil(ext.x / b.cell)), 1, 4096);
    b.ny = std::clamp<std::int64_t>(static_cast<std::int64_t>(std::ceil(ext.y / b.cell)), 1, 4096);
    const auto cell_of = [&](double x, double lo, std::int64_t n) {
      return std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor((x - lo) / b.cell)), 0, n - 1);
    };
    std::vector<std::vector<int>> cells(static_cast<std::size_t>(b.nx * b.ny));
    for (int k : ids) {
      const Polygon& poly = scene.panes[static_cast<std::size_t>(k)].polygon;
      if (poly.empty()) continue;
      glm::dvec2 lo = poly.front(), hi = lo;
      for (glm::dvec2 q : poly) {
        lo = glm::min(lo, q);
        hi = glm::max(hi, q);
      }
      for (std::int64_t j = cell_of(lo.y, win.lo.y, b.ny); j <= cell_of(hi.y, win.lo.y, b.ny); ++j)
        for (std::int64_t i = cell_of(lo.x, win.lo.x, b.nx); i <= cell_of(hi.x, win.lo.x, b.nx); ++i)
          cells[static_cast<std::size_t>(j * b.nx + i)].push_back(k);
    }
    b.begin.assign(cells.size() + 1, 0);
    for (std::size_t c = 0; c < cells.size(); ++c) {
      b.begin[c + 1] = b.begin[c] + static_cast<std::uint32_t>(cells[c].size());
      b.panes.insert(b.panes.end(), cells[c].begin(), cells[c].end());
    }
  }
}

int InteriorReference::exit_pane(glm::dvec3 p, glm::dvec3 d, double* t_exit) const {
  double best = std::numeric_limits<double>::infinity();
  int pane = -1;
  for (std::size_t w = 0; w < windows_.size(); ++w) {
    const InteriorWindow& win = windows_[w];
    const double dn = glm::dot(d, win.n);
    if (!(dn > 0)) continue;  // the ray must leave through the window (outward)
    const double t = glm::dot(win.center - p, win.n) / dn;
    if (!(t > 1e-6) || t >= best) continue;
    const glm::dvec3 q = p + t * d - win.center;
    const glm::dvec2 uv{glm::dot(q, win.u), glm::dot(q, win.v)};
    if (uv.x < win.lo.x || uv.y < win.lo.y || uv.x > win.hi.x || uv.y > win.hi.y) continue;
    const PaneBins& b = bins_[w];
    const std::int64_t ci = std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor((uv.x - win.lo.x) / b.cell)), 0, b.nx - 1);
    const std::int64_t cj = std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor((uv.y - win.lo.y) / b.cell)), 0, b.ny - 1);
    const auto c = static_cast<std::size_t>(cj * b.nx + ci);
    for (std::uint32_t e = b.begin[c]; e < b.begin[c + 1]; ++e) {
      const int k = b.panes[e];
      const Polygon& poly = scene_.panes[static_cast<std::size_t>(k)].polygon;
      if (!contains(poly, uv)) continue;
      best = t;
      pane = distance_to_border(poly, uv) < win.half_came_m ? -2 : k;  // −2: on a came
      break;
    }
  }
  if (t_exit) *t_exit = best;
  return pane;
}

int InteriorReference::sunlit_pane(glm::dvec3 p, glm::dvec3 d) const {
  double t = 0;
  const int pane = exit_pane(p, d, &t);
  return pane < 0 ? -1 : unblocked(p, d, pane, t);
}

int InteriorReference::unblocked(glm::dvec3 p, glm::dvec3 d, int pane, double t) const {
  // The interior before the glass (tracery starts 5 mm inside it; stop 1 mm short of the plane).
  if (interior_->occluded(p, d, 1e-4, t - 1e-3)) return -1;
  const InteriorWindow& win = windows_[static_cast<std::size_t>(scene_.panes[static_cast<std::size_t>(pane)].window)];
  // The building beyond it, from just outside the window's face (occlusion.h kRayOffset).
  if (building_ && building_->occluded(p + t * d + kRayOffset * win.n, d, 0.0, std::numeric_limits<double>::infinity()))
    return -1;
  return pane;
}

Xyz InteriorReference::direct_along(glm::dvec3 p, glm::dvec3 n, glm::dvec3 d, const InteriorLighting& light) const {
  const double cos_p = glm::dot(n, d);
  if (!light.sun_up || !(cos_p > 0)) return {};
  const int pane = sunlit_pane(p, d);
  if (pane < 0) return {};
  return scaled(cos_p, light.beam[static_cast<std::size_t>(pane)]);
}

InteriorReference::SunDirections InteriorReference::sun_directions(const InteriorLighting& light, int sun_samples,
                                                                   int lobe_samples) const {
  SunDirections out;
  if (!light.sun_up) return out;
  out.disk = sun_samples <= 1 ? std::vector<glm::dvec3>{light.sun} : sun_disk_directions(light.sun, sun_samples);
  out.lobe_n = lobe_n_;
  for (double n : lobe_n_) out.lobe.push_back(lobe_directions(light.sun, n, std::max(lobe_samples, sun_samples)));
  return out;
}

Xyz InteriorReference::direct_sum(glm::dvec3 p, glm::dvec3 n, const std::vector<glm::dvec3>& dirs,
                                  const InteriorLighting& light, double lobe) const {
  Xyz e;
  for (const glm::dvec3& d : dirs) {
    const double cos_p = glm::dot(n, d);
    if (!(cos_p > 0)) continue;
    // The exit pane first: a pane of another lobe's set costs no occlusion rays (the same answer).
    double t = 0;
    int pane = exit_pane(p, d, &t);
    if (pane < 0 || lobe_[static_cast<std::size_t>(pane)] != lobe) continue;
    pane = unblocked(p, d, pane, t);
    if (pane < 0) continue;
    if (lobe == 0.0) {
      e = sum(e, scaled(cos_p, light.beam[static_cast<std::size_t>(pane)]));
      continue;
    }
    // The lobe is the share of the pane's transmitted flux (beam · cos θi per m² of glass) per solid
    // angle, so the radiance leaving along d is that over cos θ_exit: weight cos θi / (d · n_w).
    const glm::dvec3& nw = windows_[static_cast<std::size_t>(scene_.panes[static_cast<std::size_t>(pane)].window)].n;
    e = sum(e, scaled(cos_p * glm::dot(light.sun, nw) / glm::dot(d, nw), light.beam[static_cast<std::size_t>(pane)]));
  }
  return e;
}

Xyz InteriorReference::direct(glm::dvec3 p, glm::dvec3 n, const InteriorLighting& light, const SunDirections& dirs) const {
  if (!light.sun_up || dirs.disk.empty()) return {};
  Xyz e;
  if (dirs.lobe_n.empty()) {
    // No textured glass (or lobe_spread off): exactly the float-glass sum.
    for (const glm::dvec3& d : dirs.disk) e = sum(e, direct_along(p, n, d, light));
    return scaled(1.0 / static_cast<double>(dirs.disk.size()), e);
  }
  e = scaled(1.0 / static_cast<double>(dirs.disk.size()), direct_sum(p, n, dirs.disk, light, 0.0));
  for (std::size_t g = 0; g < dirs.lobe_n.size(); ++g)
    e = sum(e, scaled(1.0 / static_cast<double>(dirs.lobe[g].size()), direct_sum(p, n, dirs.lobe[g], light, dirs.lobe_n[g])));
  return e;
}

Xyz InteriorReference::direct(glm::dvec3 p, glm::dvec3 n, const InteriorLighting& light, int sun_samples) const {
  if (!light.sun_up) return {};
  if (sun_samples <= 1 && lobe_n_.empty()) return direct_along(p, n, light.sun, light);
  return direct(p, n, light, sun_directions(light, sun_samples));
}

int sky_visibility_grid(double omega) {
  if (!(omega > 0)) return 1;
  const double m = std::ceil(std::sqrt(omega / kSkyVisibilitySolidAngle));
  return static_cast<int>(std::clamp(m, 1.0, static_cast<double>(kSkyVisibilityMaxGrid)));
}

bool InteriorReference::sees_glass(glm::dvec3 p, glm::dvec3 q) const {
  const glm::dvec3 d = q - p;
  const double t = glm::length(d);
  if (!(t > 2e-3)) return true;
  return !interior_->occluded(p, d / t, 1e-4, t - 1e-3);
}

double InteriorReference::visible_share(glm::dvec3 p, glm::dvec3 n, const InteriorWindow& win, const Polygon& polygon,
                                        glm::dvec2 lo, glm::dvec2 hi, int nx, int ny) const {
  double all = 0, seen = 0;
  const auto sample = [&](glm::dvec2 uv) {
    const glm::dvec3 q = win.to_world(uv), d = q - p;
    const double r2 = glm::dot(d, d);
    if (!(r2 > 0)) return;
    const double r = std::sqrt(r2);
    const double w = std::max(0.0, glm::dot(n, d) / r) * std::max(0.0, glm::dot(win.n, d) / r) / r2;
    if (!(w > 0)) return;
    all += w;
    if (sees_glass(p, q)) seen += w;
  };
  const glm::dvec2 c = centroid(polygon);
  if (nx == 1 && ny == 1 && contains(polygon, c)) {
    sample(c);  // one ray: toward the area centroid (a lancet's arched pane: not its bounds' centre)
  } else {
    bool any = false;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const glm::dvec2 uv{lo.x + (hi.x - lo.x) * (i + 0.5) / nx, lo.y + (hi.y - lo.y) * (j + 0.5) / ny};
        if (!contains(polygon, uv)) continue;
        any = true;
        sample(uv);
      }
    if (!any) sample(c);
  }
  // Every point seen: exactly 1 (seen == all), so an unblocked source keeps Lambert's exact value.
  return all > 0 && seen < all ? seen / all : 1.0;
}

double InteriorReference::pane_visibility(glm::dvec3 p, glm::dvec3 n, std::size_t pane, double omega) const {
  const Pane& pn = scene_.panes[pane];
  glm::dvec2 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  for (glm::dvec2 q : pn.polygon) {
    lo = glm::min(lo, q);
    hi = glm::max(hi, q);
  }
  const int m = sky_visibility_grid(omega);
  return visible_share(p, n, windows_[static_cast<std::size_t>(pn.window)], pn.polygon, lo, hi, m, m);
}

Xyz InteriorReference::sky_sum(glm::dvec3 p, glm::dvec3 n, const InteriorLighting& light, bool blocked) const {
  Xyz e;
  std::vector<glm::dvec3> world;
  for (std::size_t k = 0; k < scene_.panes.size(); ++k) {
    const Pane& pane = scene_.panes[k];
    const InteriorWindow& win = windows_[static_cast<std::size_t>(pane.window)];
    if (!(glm::dot(p - win.center, win.n) < 0)) continue;
    const Xyz& l = light.pane_sky[k];
    if (l.x == 0 && l.y == 0 && l.z == 0) continue;
    world.clear();
    for (glm::dvec2 q : pane.polygon) world.push_back(win.to_world(q));
    const double omega = projected_solid_angle(p, n, world);
    if (!(omega > 0)) continue;
    e = sum(e, scaled(blocked ? omega * pane_visibility(p, n, k, omega) : omega, l));
  }
  return e;
}

Xyz InteriorReference::sky_unblocked(glm::dvec3 p, glm::dvec3 n, const InteriorLighting& light) const {
  return sky_sum(p, n, light, false);
}

Xyz InteriorReference::sky(glm::dvec3 p, glm::dvec3 n, const InteriorLighting& light) const {
  return sky_sum(p, n, light, scene_.fidelity.sky_visibility);
}

std::optional<RayScene::Hit> InteriorReference::intersect(glm::dvec3 origin, glm::dvec3 direction) const {
  return interior_->intersect(origin, direction, 0.0, std::numeric_limits<double>::infinity());
}

std::vector<Sensor> floor_sensors(const InteriorReference& reference, double spacing_m, double height_m,
                                  std::size_t max_sensors) {
  if (!(spacing_m >= 0.05 && spacing_m <= 50)) throw InputError("--grid must be 0.05 .. 50 m");
  if (!(height_m >= 0 && height_m <= 100)) throw InputError("--height must be 0 .. 100 m");
  const Interior& in = *reference.scene().interior;
  glm::dvec3 lo(in.mesh.vertices.front()), hi = lo;
  for (glm::vec3 v : in.mesh.vertices) {
    lo = glm::min(lo, glm::dvec3(v));
    hi = glm::max(hi, glm::dvec3(v));
  }
  const auto nx = static_cast<std::size_t>(std::floor((hi.x - lo.x) / spacing_m)) + 1;
  const auto ny = static_cast<std::size_t>(std::floor((hi.y - lo.y) / spacing_m)) + 1;
  if (nx * ny > max_sensors)
    throw InputError("--grid " + std::to_string(spacing_m) + " gives " + std::to_string(nx * ny) +
                     " grid points, more than the limit of " + std::to_string(max_sensors));
  // Centre the grid on the plan's bounds.
  const double x0 = (lo.x + hi.x) / 2 - spacing_m * static_cast<double>(nx - 1) / 2;
  const double y0 = (lo.y + hi.y) / 2 - spacing_m * static_cast<double>(ny - 1) / 2;
  std::vector<Sensor> out;
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i) {
      const glm::dvec3 start{x0 + spacing_m * static_cast<double>(i), y0 + spacing_m * static_cast<double>(j), lo.z - 1.0};
      // Upward from below the lowest point: the first surface met is the floor's underside, if any.
      const auto hit = reference.intersect(start, {0, 0, 1});
      if (!hit || !in.triangle_is_floor[hit->triangle]) continue;
      Sensor s;
      s.position = start + glm::dvec3(0, 0, hit->t + std::max(height_m, 1e-3));
      // In the air, not inside a pier: along ±x, ±y and +z the first surface met must face the point.
      bool air = true;
      for (const glm::dvec3 d : {glm::dvec3(1, 0, 0), glm::dvec3(-1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, -1, 0),
                                 glm::dvec3(0, 0, 1)}) {
        const auto h = reference.intersect(s.position, d);
        if (!h) continue;
        const std::uint32_t* t = &in.mesh.triangles[3 * h->triangle];
        const glm::dvec3 a(in.mesh.vertices[t[0]]), b(in.mesh.vertices[t[1]]), c(in.mesh.vertices[t[2]]);
        air = air && glm::dot(glm::cross(b - a, c - a), d) < 0;
      }
      if (!air) continue;
      out.push_back(s);
    }
  return out;
}

SensorGrid::SensorGrid(const InteriorReference& reference, std::vector<Sensor> sensors, double far_field)
    : reference_(reference), sensors_(std::move(sensors)), far_field_(far_field) {
  const Scene& scene = reference.scene();
  const std::size_t panes = scene.panes.size();
  std::vector<std::vector<glm::dvec3>> world(panes);
  // The nodes' area centroid, area, diameter and window; panes first.
  std::vector<glm::dvec3> centre(panes);
  std::vector<double> diameter(panes);
  std::vector<std::size_t> window(panes);
  node_area_.assign(panes, 0.0);
  node_child_.assign(panes, {-1, -1});
  for (std::size_t k = 0; k < panes; ++k) {
    window[k] = static_cast<std::size_t>(scene.panes[k].window);
    const InteriorWindow& win = reference.windows()[window[k]];
    for (glm::dvec2 q : scene.panes[k].polygon) world[k].push_back(win.to_world(q));
    node_area_[k] = std::abs(signed_area(scene.panes[k].polygon));
    centre[k] = node_area_[k] > 0 ? win.to_world(centroid(scene.panes[k].polygon)) : glm::dvec3(0);
    if (!(node_area_[k] > 0))
      for (const glm::dvec3& v : world[k]) centre[k] += v / static_cast<double>(world[k].size());
    for (const glm::dvec3& v : world[k]) diameter[k] = std::max(diameter[k], 2 * glm::length(v - centre[k]));
  }
  // Per window its tree (clustered form only): split the panes at the median of the longer extent of
  // their centroids, recursively; a parent's diameter bounds its children's spheres.
  std::vector<std::int32_t> root(reference.windows().size(), -1);
  // Per cluster its panes as a range of `order` (the trees' leaf order: a node's panes are contiguous),
  // for the sky visibility's rays.
  std::vector<std::int32_t> order;
  std::vector<std::array<std::size_t, 2>> range(panes, {0, 0});
  std::size_t base = 0;  // the window's offset in `order`
  const auto build = [&](auto&& self, std::vector<std::int32_t>& ids, std::size_t lo, std::size_t hi) -> std::int32_t {
    if (hi - lo == 1) return ids[lo];
    glm::dvec3 bmin(std::numeric_limits<double>::infinity()), bmax(-std::numeric_limits<double>::infinity());
    for (std::size_t i = lo; i < hi; ++i) {
      bmin = glm::min(bmin, centre[static_cast<std::size_t>(ids[i])]);
      bmax = glm::max(bmax, centre[static_cast<std::size_t>(ids[i])]);
    }
    const glm::dvec3 ext = bmax - bmin;
    const int axis = ext.x >= ext.y && ext.x >= ext.z ? 0 : (ext.y >= ext.z ? 1 : 2);
    const std::size_t mid = lo + (hi - lo) / 2;
    std::nth_element(ids.begin() + static_cast<std::ptrdiff_t>(lo), ids.begin() + static_cast<std::ptrdiff_t>(mid),
                     ids.begin() + static_cast<std::ptrdiff_t>(hi), [&](std::int32_t a, std::int32_t b) {
                       const double ca = centre[static_cast<std::size_t>(a)][axis], cb = centre[static_cast<std::size_t>(b)][axis];
                       return ca < cb || (ca == cb && a < b);
                     });
    const std::int32_t a = self(self, ids, lo, mid), b = self(self, ids, mid, hi);
    const auto ua = static_cast<std::size_t>(a), ub = static_cast<std::size_t>(b);
    const double area = node_area_[ua] + node_area_[ub];
    const glm::dvec3 c = area > 0 ? (node_area_[ua] * centre[ua] + node_area_[ub] * centre[ub]) / area : (centre[ua] + centre[ub]) / 2.0;
    const double d = std::max(2 * glm::length(centre[ua] - c) + diameter[ua], 2 * glm::length(centre[ub] - c) + diameter[ub]);
    node_area_.push_back(area);
    node_child_.push_back({a, b});
    centre.push_back(c);
    diameter.push_back(d);
    window.push_back(window[ua]);
    range.push_back({base + lo, base + hi});
    return static_cast<std::int32_t>(node_area_.size() - 1);
  };
  if (far_field > 0)
    for (std::size_t w = 0; w < scene.windows.size(); ++w) {
      std::vector<std::int32_t> ids(scene.windows[w].panes.begin(), scene.windows[w].panes.end());
      base = order.size();
      if (!ids.empty()) root[w] = build(build, ids, 0, ids.size());
      order.insert(order.end(), ids.begin(), ids.end());  // the final leaf order: children permute within their range
    }
  const bool visibility = scene.fidelity.sky_visibility;
  // A cluster's visible fraction seen from the sensor (SensorGrid's comment in interior_light.h).
  const auto cluster_visibility = [&](const Sensor& s, std::size_t k, double omega, const InteriorWindow& win) {
    const std::size_t lo = range[k][0], count = range[k][1] - range[k][0];
    const double want = std::clamp(std::ceil(omega / kSkyVisibilitySolidAngle), static_cast<double>(kSkyVisibilityClusterMin),
                                   static_cast<double>(kSkyVisibilityClusterMax));
    const std::size_t rays = std::min(count, static_cast<std::size_t>(want));
    double all = 0, seen = 0;
    for (std::size_t j = 0; j < rays; ++j) {
      const auto pane = static_cast<std::size_t>(order[lo + (2 * j + 1) * count / (2 * rays)]);
      const glm::dvec3 d = centre[pane] - s.position;
      const double r2 = glm::dot(d, d);
      if (!(r2 > 0)) continue;
      const double r = std::sqrt(r2);
      const double w = node_area_[pane] * std::max(0.0, glm::dot(s.normal, d) / r) * std::max(0.0, glm::dot(win.n, d) / r) / r2;
      if (!(w > 0)) continue;
      all += w;
      if (reference.sees_glass(s.position, centre[pane])) seen += w;
    }
    return all > 0 && seen < all ? seen / all : 1.0;
  };
  VITRAIL_CHECK_OP(node_area_.size(), <, std::size_t{1} << 31);

  std::vector<std::vector<SkyTerm>> per(sensors_.size());
  parallel_for(sensors_.size(), [&](std::size_t i) {
    const Sensor& s = sensors_[i];
    std::vector<SkyTerm>& out = per[i];
    const auto exact = [&](std::size_t k) {
      double f = projected_solid_angle(s.position, s.normal, world[k]);
      if (f > 0 && visibility) f *= reference.pane_visibility(s.position, s.normal, k, f);
      if (f > 0) out.push_back({static_cast<std::uint32_t>(k), static_cast<float>(f)});
    };
    if (!(far_field > 0)) {
      for (std::size_t k = 0; k < panes; ++k) {
        const InteriorWindow& win = reference.windows()[window[k]];
        if (glm::dot(s.position - win.center, win.n) < 0) exact(k);
      }
      return;
    }
    std::vector<std::int32_t> stack;
    for (std::size_t w = 0; w < root.size(); ++w) {
      const InteriorWindow& win = reference.windows()[w];
      if (root[w] < 0 || !(glm::dot(s.position - win.center, win.n) < 0)) continue;
      stack.assign(1, root[w]);
      while (!stack.empty()) {
        const auto k = static_cast<std::size_t>(stack.back());
        stack.pop_back();
        const glm::dvec3 d = centre[k] - s.position;
        const double r = glm::length(d);
        if (r > far_field * diameter[k]) {
          const glm::dvec3 u = d / r;
          double f = node_area_[k] * std::max(0.0, glm::dot(s.normal, u)) * std::max(0.0, glm::dot(win.n, u)) / (r * r);
          if (f > 0 && visibility)
            f *= k < panes ? reference.pane_visibility(s.position, s.normal, k, f) : cluster_visibility(s, k, f, win);
          if (f > 0) out.push_back({static_cast<std::uint32_t>(k), static_cast<float>(f)});
        } else if (node_child_[k][0] < 0) {
          exact(k);
        } else {
          stack.push_back(node_child_[k][1]);
          stack.push_back(node_child_[k][0]);
        }
      }
    }
  });
  term_begin_.assign(sensors_.size() + 1, 0);
  for (std::size_t i = 0; i < per.size(); ++i) term_begin_[i + 1] = term_begin_[i] + per[i].size();
  terms_.reserve(term_begin_.back());
  for (std::vector<SkyTerm>& t : per) {
    terms_.insert(terms_.end(), t.begin(), t.end());
    std::vector<SkyTerm>().swap(t);
  }
}

std::vector<double> SensorGrid::node_means(std::span<const double> pane_values, std::size_t width) const {
  const std::size_t panes = reference_.scene().panes.size();
  VITRAIL_CHECK_OP(pane_values.size(), ==, panes * width);
  std::vector<double> out(node_area_.size() * width, 0.0);
  std::copy(pane_values.begin(), pane_values.end(), out.begin());
  // Children come before their parents: one pass, each cluster from its two children's means.
  for (std::size_t k = panes; k < node_area_.size(); ++k) {
    const auto a = static_cast<std::size_t>(node_child_[k][0]), b = static_cast<std::size_t>(node_child_[k][1]);
    const double wa = node_area_[k] > 0 ? node_area_[a] / node_area_[k] : 0.5, wb = node_area_[k] > 0 ? node_area_[b] / node_area_[k] : 0.5;
    for (std::size_t j = 0; j < width; ++j) out[k * width + j] = wa * out[a * width + j] + wb * out[b * width + j];
  }
  return out;
}

std::vector<SensorLight> SensorGrid::evaluate(const InteriorLighting& light, int sun_samples) const {
  const std::size_t panes = reference_.scene().panes.size();
  VITRAIL_CHECK_OP(light.pane_sky.size(), ==, panes);
  std::vector<double> rows(3 * panes);
  for (std::size_t k = 0; k < panes; ++k) {
    rows[3 * k] = light.pane_sky[k].x;
    rows[3 * k + 1] = light.pane_sky[k].y;
    rows[3 * k + 2] = light.pane_sky[k].z;
  }
  const std::vector<double> node_sky = node_means(rows, 3);
  std::vector<SensorLight> out(sensors_.size());
  const InteriorReference::SunDirections dirs = reference_.sun_directions(light, sun_samples);
  parallel_for(sensors_.size(), [&](std::size_t i) {
    const Sensor& s = sensors_[i];
    SensorLight& o = out[i];
    o.direct = reference_.direct(s.position, s.normal, light, dirs);
    double x = 0, y = 0, z = 0;
    for (const SkyTerm& t : sky_terms(i)) {
      const double* l = &node_sky[3 * t.node];
      x += t.factor * l[0];
      y += t.factor * l[1];
      z += t.factor * l[2];
    }
    o.sky = {x, y, z};
    o.interreflected = light.interreflected;
  });
  return out;
}

}  // namespace vitrail
