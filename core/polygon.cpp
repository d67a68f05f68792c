#include "core/polygon.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <glm/common.hpp>

#include "core/error.h"

namespace vitrail {

namespace {

double cross(glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; }

// Proper or touching intersection of segments ab and cd.
bool segments_intersect(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, glm::dvec2 d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  const auto on_segment = [](glm::dvec2 p, glm::dvec2 q, glm::dvec2 r) {  // r on pq, given collinear
    return std::min(p.x, q.x) <= r.x && r.x <= std::max(p.x, q.x) && std::min(p.y, q.y) <= r.y &&
           r.y <= std::max(p.y, q.y);
  };
  return (d1 == 0 && on_segment(a, b, c)) || (d2 == 0 && on_segment(a, b, d)) || (d3 == 0 && on_segment(c, d, a)) ||
         (d4 == 0 && on_segment(c, d, b));
}

double distance_to_segment(glm::dvec2 q, glm::dvec2 a, glm::dvec2 b) {
  const glm::dvec2 ab = b - a;
  const double len2 = ab.x * ab.x + ab.y * ab.y;
  const double t = len2 > 0 ? std::clamp(((q.x - a.x) * ab.x + (q.y - a.y) * ab.y) / len2, 0.0, 1.0) : 0.0;
  const glm::dvec2 d = q - (a + t * ab);
  return std::sqrt(d.x * d.x + d.y * d.y);
}

}  // namespace

double signed_area(const Polygon& p) {
  double a = 0;
  for (std::size_t i = 0, n = p.size(); i < n; ++i) a += cross(p[i], p[(i + 1) % n]);
  return a / 2;
}

namespace {

// The first crossing pair (i, j), i < j, in the order of the all-pairs scan, found through a uniform
// grid over the bounding box: each edge is tested only against the edges sharing a cell with it, so
// an outline of n short edges costs about O(n) instead of O(n²) (a 100 000-vertex outline loads in
// well under a second).
std::optional<std::pair<std::size_t, std::size_t>> first_crossing(const Polygon& p) {
  const std::size_t n = p.size();
  const auto edge = [&](std::size_t i) { return std::pair{p[i], p[(i + 1) % n]}; };
  const auto crossing = [&](std::size_t i, std::size_t j) {
    if (j == i + 1 || (i == 0 && j == n - 1)) return false;  // neighbours share a vertex
    const auto [a, b] = edge(i);
    const auto [c, d] = edge(j);
    return segments_intersect(a, b, c, d);
  };
  std::optional<std::pair<std::size_t, std::size_t>> best;
  const auto consider = [&](std::size_t i, std::size_t j) {
    if (i > j) std::swap(i, j);
    if (best && std::pair{i, j} >= *best) return;
    if (crossing(i, j)) best = std::pair{i, j};
  };
  if (n <= 64) {
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j)
        if (crossing(i, j)) return std::pair{i, j};
    return std::nullopt;
  }
  glm::dvec2 lo = p.front(), hi = p.front();
  for (const glm::dvec2& v : p) lo = glm::min(lo, v), hi = glm::max(hi, v);
  const glm::dvec2 size = glm::max(hi - lo, glm::dvec2(1e-300));
  const int cells = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(n))));
  const auto cell_of = [&](double v, double l, double s) {
    return std::clamp(static_cast<int>((v - l) / s * cells), 0, cells - 1);
  };
  std::vector<std::vector<std::uint32_t>> grid(static_cast<std::size_t>(cells) * static_cast<std::size_t>(cells));
  for (std::size_t i = 0; i < n; ++i) {
    const auto [a, b] = edge(i);
    const int x0 = cell_of(std::min(a.x, b.x), lo.x, size.x), x1 = cell_of(std::max(a.x, b.x), lo.x, size.x);
    const int y0 = cell_of(std::min(a.y, b.y), lo.y, size.y), y1 = cell_of(std::max(a.y, b.y), lo.y, size.y);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
        grid[static_cast<std::size_t>(y) * static_cast<std::size_t>(cells) + static_cast<std::size_t>(x)].push_back(
            static_cast<std::uint32_t>(i));
  }
  for (const auto& bucket : grid)
    for (std::size_t a = 0; a < bucket.size(); ++a)
      for (std::size_t b = a + 1; b < bucket.size(); ++b) consider(bucket[a], bucket[b]);
  return best;
}

}  // namespace

std::optional<std::string> polygon_problem(const Polygon& p, double min_area) {
  if (p.size() < 3) return "needs at least 3 vertices (has " + std::to_string(p.size()) + ")";
  for (const glm::dvec2& v : p)
    if (!std::isfinite(v.x) || !std::isfinite(v.y)) return std::string("has a vertex that is not a finite number");
  for (const glm::dvec2& v : p)
    if (std::abs(v.x) > kMaxPolygonExtentM || std::abs(v.y) > kMaxPolygonExtentM)
      return "has a vertex beyond the limit of " + std::to_string(static_cast<int>(kMaxPolygonExtentM)) +
             " m from the window centre";
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i)
    if (p[i] == p[(i + 1) % n]) return "is degenerate (vertices " + std::to_string(i + 1) + " and " +
                                       std::to_string((i + 1) % n + 1) + " coincide)";
  if (const auto c = first_crossing(p))
    return "is self-intersecting (edges " + std::to_string(c->first + 1) + " and " + std::to_string(c->second + 1) + " cross)";
  const double area = std::abs(signed_area(p));
  if (area <= min_area) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.3g", area);
    return "is degenerate (area " + std::string(buf) + " m²)";
  }
  return std::nullopt;
}

bool contains(const Polygon& p, glm::dvec2 q) {
  bool inside = false;
  for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) {
    if ((p[i].y > q.y) != (p[j].y > q.y) && q.x < (p[j].x - p[i].x) * (q.y - p[i].y) / (p[j].y - p[i].y) + p[i].x)
      inside = !inside;
  }
  return inside;
}

double distance_to_border(const Polygon& p, glm::dvec2 q) {
  double d = INFINITY;
  for (std::size_t i = 0, n = p.size(); i < n; ++i) d = std::min(d, distance_to_segment(q, p[i], p[(i + 1) % n]));
  return d;
}

std::vector<std::uint32_t> triangulate(const Polygon& polygon) {
  const std::size_t n = polygon.size();
  VITRAIL_CHECK(n >= 3);
  std::vector<std::uint32_t> idx(n);
  for (std::size_t i = 0; i < n; ++i) idx[i] = static_cast<std::uint32_t>(i);
  if (signed_area(polygon) < 0) std::reverse(idx.begin(), idx.end());
  std::vector<std::uint32_t> out;
  out.reserve(3 * (n - 2));
  const auto is_ear = [&](std::size_t i) {
    const std::size_t m = idx.size();
    const glm::dvec2 a = polygon[idx[(i + m - 1) % m]], b = polygon[idx[i]], c = polygon[idx[(i + 1) % m]];
    if (cross(b - a, c - b) <= 0) return false;  // reflex or collinear
    for (std::size_t k = 0; k < m; ++k) {
      if (k == i || k == (i + m - 1) % m || k == (i + 1) % m) continue;
      const glm::dvec2 q = polygon[idx[k]];
      if (cross(b - a, q - a) >= 0 && cross(c - b, q - b) >= 0 && cross(a - c, q - c) >= 0) return false;
    }
    return true;
  };
  std::size_t guard = 0;
  while (idx.size() > 3 && guard < n * n) {
    bool clipped = false;
    for (std::size_t i = 0; i < idx.size(); ++i) {
      if (!is_ear(i)) continue;
      const std::size_t m = idx.size();
      out.insert(out.end(), {idx[(i + m - 1) % m], idx[i], idx[(i + 1) % m]});
      idx.erase(idx.begin() + static_cast<std::ptrdiff_t>(i));
      clipped = true;
      break;
    }
    if (!clipped) {  // only collinear runs remain: drop a middle vertex of one
      idx.erase(idx.begin());
    }
    ++guard;
  }
  if (idx.size() == 3) out.insert(out.end(), {idx[0], idx[1], idx[2]});
  return out;
}

glm::dvec2 centroid(const Polygon& p) {
  double a = 0;
  glm::dvec2 c{0, 0};
  for (std::size_t i = 0, n = p.size(); i < n; ++i) {
    const double w = cross(p[i], p[(i + 1) % n]);
    a += w;
    c += (p[i] + p[(i + 1) % n]) * w;
  }
  return std::abs(a) > 0 ? c / (3 * a) : p.front();
}

namespace {

// Multi-jittered points on [0, 1]² (Chiu, Shirley & Wang 1994): jittered in an nx × ny grid and, at
// the same time, one point in each of the nx·ny strata of either axis (N-rooks). A straight shadow
// edge parallel to an axis is then counted to within one stratum, 1/(nx·ny) of the pane.
std::vector<glm::dvec2> multi_jittered(int nx, int ny, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = nx * ny;
  std::vector<glm::dvec2> p(static_cast<std::size_t>(n));
  // Canonical arrangement: cell (i, j) holds sub-stratum (j, i) along x and (i, j) along y.
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      p[static_cast<std::size_t>(j * nx + i)] = {(i + (j + u(rng)) / ny) / nx, (j + (i + u(rng)) / nx) / ny};
  // Shuffle the fine x offsets within each column and the fine y offsets within each row.
  for (int i = 0; i < nx; ++i)
    for (int j = ny - 1; j > 0; --j) {
      const int k = std::uniform_int_distribution<int>(0, j)(rng);
      auto& a = p[static_cast<std::size_t>(j * nx + i)].x;
      auto& b = p[static_cast<std::size_t>(k * nx + i)].x;
      const double base = static_cast<double>(i) / nx;
      const double fa = a - base, fb = b - base;
      a = base + fb, b = base + fa;
    }
  for (int j = 0; j < ny; ++j)
    for (int i = nx - 1; i > 0; --i) {
      const int k = std::uniform_int_distribution<int>(0, i)(rng);
      auto& a = p[static_cast<std::size_t>(j * nx + i)].y;
      auto& b = p[static_cast<std::size_t>(j * nx + k)].y;
      const double base = static_cast<double>(j) / ny;
      const double fa = a - base, fb = b - base;
      a = base + fb, b = base + fa;
    }
  return p;
}

}  // namespace

std::vector<glm::dvec2> stratified_points(const Polygon& p, int count, double inset, std::uint64_t seed) {
  VITRAIL_CHECK(count >= 1);
  glm::dvec2 lo = p.front(), hi = p.front();
  for (const glm::dvec2& v : p) lo = glm::min(lo, v), hi = glm::max(hi, v);
  const glm::dvec2 size = hi - lo;
  // Outlines are bounded (polygon_problem): a non-finite box would make the fill NaN and the
  // refinement below never end.
  VITRAIL_CHECK(std::isfinite(size.x) && std::isfinite(size.y));
  double fill = std::abs(signed_area(p)) / std::max(size.x * size.y, 1e-300);
  if (!(fill > 1e-3)) fill = 1e-3;  // NaN included
  std::mt19937_64 rng(seed);
  // A multi-jittered pattern over the bounding box with about count / fill cells, refined until
  // enough of its points fall inside the glass (the inset region is smaller than the polygon); at
  // most 40 refinements (1.5^40 ≈ 1e7 times the first grid, far past the cell cap).
  int rounds = 0;
  for (double want = count / fill;; want *= 1.5) {
    const double aspect = size.x / std::max(size.y, 1e-300);
    const int nx = std::max(1, static_cast<int>(std::lround(std::sqrt(want * aspect))));
    const int ny = std::max(1, static_cast<int>(std::lround(want / nx)));
    std::vector<glm::dvec2> points;
    for (const glm::dvec2& s : multi_jittered(nx, ny, rng)) {
      const glm::dvec2 q = lo + s * size;
      if (contains(p, q) && (inset <= 0 || distance_to_border(p, q) >= inset)) points.push_back(q);
    }
    if (static_cast<int>(points.size()) >= std::max(1, count * 3 / 4) ||
        static_cast<double>(nx) * ny > 64.0 * count + 4096 || ++rounds >= 40)
      return points.empty() ? std::vector<glm::dvec2>{centroid(p)} : points;
  }
}

}  // namespace vitrail
