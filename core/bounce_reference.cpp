#include "core/bounce_reference.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include <glm/geometric.hpp>

#include "core/error.h"

namespace vitrail {

namespace {

using Rho = std::array<double, 3>;

// Shirley & Chiu's concentric map [−1, 1]² → unit disk (area-preserving), as interior_light.cpp.
glm::dvec2 concentric(double a, double b) {
  if (a == 0 && b == 0) return {0, 0};
  constexpr double q = std::numbers::pi / 4;
  if (std::abs(a) > std::abs(b)) return a * glm::dvec2{std::cos(q * b / a), std::sin(q * b / a)};
  return b * glm::dvec2{std::cos(std::numbers::pi / 2 - q * a / b), std::sin(std::numbers::pi / 2 - q * a / b)};
}

// A cosine-weighted direction about n from (a, b) in [0, 1)²: the concentric disk lifted to the
// hemisphere (Malley's method).
glm::dvec3 cosine_direction(glm::dvec3 n, double a, double b) {
  const glm::dvec3 helper = std::abs(n.z) < 0.9 ? glm::dvec3{0, 0, 1} : glm::dvec3{1, 0, 0};
  const glm::dvec3 t1 = glm::normalize(glm::cross(helper, n)), t2 = glm::cross(n, t1);
  const glm::dvec2 c = concentric(2 * a - 1, 2 * b - 1);
  const double z = std::sqrt(std::max(0.0, 1.0 - glm::dot(c, c)));
  return glm::normalize(c.x * t1 + c.y * t2 + z * n);
}

// Mixes p's coordinates into the seed (splitmix64's finaliser), so that neighbouring points do not
// share their jitter.
std::uint64_t point_seed(std::uint64_t seed, glm::dvec3 p) {
  std::uint64_t h = seed;
  for (int k = 0; k < 3; ++k) {
    std::uint64_t bits = 0;
    const double v = p[k] == 0 ? 0.0 : p[k];  // −0 and +0 alike
    static_assert(sizeof bits == sizeof v);
    std::memcpy(&bits, &v, sizeof bits);
    h ^= bits + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
    h = (h ^ (h >> 30)) * 0xbf58476d1ce4e5b9ull;
    h = (h ^ (h >> 27)) * 0x94d049bb133111ebull;
    h ^= h >> 31;
  }
  return h;
}

constexpr double kSurfaceOffset = 1e-4;  // metres along the facing normal, off a path vertex

}  // namespace

BounceReference::BounceReference(const InteriorReference& reference, const InteriorLighting& light, int sun_samples,
                                 int lobe_samples)
    : reference_(reference), dirs_(reference.sun_directions(light, std::max(1, sun_samples), std::max(1, lobe_samples))) {
  first_ = [this, &light](glm::dvec3 x, glm::dvec3 n) {
    const Xyz d = reference_.direct(x, n, light, dirs_), s = reference_.sky(x, n, light);
    return Xyz{d.x + s.x, d.y + s.y, d.z + s.z};
  };
}

BounceReference::BounceReference(const InteriorReference& reference, FirstLight first_light)
    : reference_(reference), first_(std::move(first_light)) {
  VITRAIL_CHECK(static_cast<bool>(first_));
}

BounceResult BounceReference::irradiance(glm::dvec3 p, glm::dvec3 n, const BounceOptions& options) const {
  VITRAIL_CHECK(options.rays >= 1 && options.bounces >= 1);
  const Interior& in = *reference_.scene().interior;
  const int nx = std::max(1, static_cast<int>(std::floor(std::sqrt(static_cast<double>(options.rays)))));
  const int ny = (options.rays + nx - 1) / nx;
  const auto cells = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
  std::mt19937_64 rng(point_seed(options.seed, p));
  std::uniform_real_distribution<double> jitter(0, 1);
  // Per depth beyond the first a permutation of the cells: path i's j-th direction lies in cell
  // perm[j][i] of its vertex's hemisphere.
  std::vector<std::vector<std::size_t>> perm(static_cast<std::size_t>(options.bounces));
  for (std::size_t j = 1; j < perm.size(); ++j) {
    perm[j].resize(cells);
    for (std::size_t i = 0; i < cells; ++i) perm[j][i] = i;
    std::shuffle(perm[j].begin(), perm[j].end(), rng);
  }
  const auto direction = [&](glm::dvec3 normal, std::size_t cell) {
    const double a = (static_cast<double>(cell % static_cast<std::size_t>(nx)) + jitter(rng)) / nx;
    const double b = (static_cast<double>(cell / static_cast<std::size_t>(nx)) + jitter(rng)) / ny;
    return cosine_direction(normal, std::min(a, std::nextafter(1.0, 0.0)), std::min(b, std::nextafter(1.0, 0.0)));
  };
  // One vertex: the first interior surface along origin + t d, or none when the ray meets nothing
  // or leaves through the glass (a pane or a came) first.
  struct Vertex {
    glm::dvec3 x{0}, n{0};
    Rho rho{};
  };
  const auto trace = [&](glm::dvec3 origin, glm::dvec3 d, Vertex& v) {
    const auto hit = reference_.intersect(origin, d);
    if (!hit) return false;
    double t_glass = std::numeric_limits<double>::infinity();
    if (reference_.exit_pane(origin, d, &t_glass) != -1 && t_glass < hit->t) return false;
    const std::uint32_t* tri = &in.mesh.triangles[3 * static_cast<std::size_t>(hit->triangle)];
    const glm::dvec3 a(in.mesh.vertices[tri[0]]), b(in.mesh.vertices[tri[1]]), c(in.mesh.vertices[tri[2]]);
    glm::dvec3 ng = glm::cross(b - a, c - a);
    const double len = glm::length(ng);
    if (!(len > 0)) return false;
    ng /= len;
    if (glm::dot(ng, d) > 0) ng = -ng;  // facing the ray's origin
    v.x = origin + hit->t * d;
    v.n = ng;
    v.rho = in.reflectance(hit->triangle);
    return true;
  };

  std::array<double, 3> mean{}, m2{};
  for (std::size_t i = 0; i < cells; ++i) {
    // v = ρ₁ (F₁ + ρ₂ (F₂ + …)): accumulate the throughput Π ρ forward.
    std::array<double, 3> value{}, through{1, 1, 1};
    glm::dvec3 origin = p + kSurfaceOffset * n, normal = n;
    for (int j = 0; j < options.bounces; ++j) {
      const glm::dvec3 d = direction(normal, j == 0 ? i : perm[static_cast<std::size_t>(j)][i]);
      Vertex v;
      if (!trace(origin, d, v)) break;
      const glm::dvec3 lifted = v.x + kSurfaceOffset * v.n;
      const Xyz f = first_(lifted, v.n);
      const std::array<double, 3> fa{f.x, f.y, f.z};
      for (int c = 0; c < 3; ++c) {
        through[c] *= v.rho[c];
        value[c] += through[c] * fa[c];
      }
      origin = lifted;
      normal = v.n;
    }
    // Welford's running mean and sum of squared deviations.
    for (int c = 0; c < 3; ++c) {
      const double delta = value[c] - mean[c];
      mean[c] += delta / static_cast<double>(i + 1);
      m2[c] += delta * (value[c] - mean[c]);
    }
  }
  BounceResult out;
  out.rays = static_cast<int>(cells);
  out.irradiance = {mean[0], mean[1], mean[2]};
  const auto se = [&](int c) {
    return cells > 1 ? std::sqrt(m2[c] / static_cast<double>(cells - 1) / static_cast<double>(cells)) : 0.0;
  };
  out.standard_error = {se(0), se(1), se(2)};
  return out;
}

BounceResult bounce_irradiance(const InteriorReference& reference, const InteriorLighting& light, glm::dvec3 p,
                               glm::dvec3 n, const BounceOptions& options) {
  const BounceReference bounce(reference, light, options.sun_samples);
  return bounce.irradiance(p, n, options);
}

}  // namespace vitrail
