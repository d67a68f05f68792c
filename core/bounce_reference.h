#pragma once
// The Embree reference for interreflection (docs/interior.md "Interreflection"): the irradiance at a
// point p (unit normal n, toward the room) from light that has bounced diffusely off the interior's
// stone, Monte Carlo over the hemisphere, in double precision.
//
// Estimator. N cosine-weighted directions d_i over the hemisphere of n, stratified (an nx × ny grid of
// jittered cells on the unit square, Shirley & Chiu's concentric map to the disk, lifted to the
// hemisphere; deterministic seed). Each ray p + t d_i is traced to the first interior surface x₁
// (InteriorReference::intersect) with its triangle's reflectance ρ₁ (Interior::reflectance, per CIE
// XYZ channel, the same table the split-flux ρ̄ and the GPU's vertices take) and its geometric normal
// n₁ turned to face the ray's origin. The radiance leaving x₁ is ρ₁/π · (F(x₁) + B(x₁)), F the first
// light there (InteriorReference::direct, `sun_samples` over the sun's disk, plus
// InteriorReference::sky) and B the light bounced onto x₁ (0 for one bounce). With cosine weighting
// the cos θ/π density cancels: E = π/N Σ L_i. For `bounces` = k > 1 each path goes on, one direction
// per vertex (a fixed depth, no Russian roulette), drawn in the cell of a per-depth permutation of
// the same nx × ny grid, so every depth is stratified too:
//   v_i = ρ₁ (F₁ + ρ₂ (F₂ + … ρ_k F_k)),   E = mean over i of v_i   (per X, Y, Z channel).
// A ray that leaves through a window (it crosses a pane, or a came, before any interior surface) or
// that meets nothing carries 0: the light coming in from outside is the direct and sky terms already.
// The standard error is the sample standard deviation of v_i over √N (the estimate ignores the
// stratification, so it is conservative).
#include <cstdint>
#include <functional>

#include <glm/vec3.hpp>

#include "core/interior_light.h"
#include "core/pane_lighting.h"
#include "core/spectrum.h"

namespace vitrail {

/// Lobe directions per distinct lobe exponent of the first light at a path vertex.
inline constexpr int kBounceLobeSamples = 16;

struct BounceOptions {
  /// Hemisphere directions N at p: the grid is nx = ⌊√N⌋ by ny = ⌈N / nx⌉ cells, so nx · ny ≥ N
  /// rays are traced (BounceResult::rays). At least 1.
  int rays = 256;
  /// Diffuse bounces k ≥ 1 along each path (1: the first bounce only).
  int bounces = 1;
  /// Sun-disk directions of the direct first light at each path vertex (InteriorReference::direct).
  int sun_samples = 4;
  /// The random stream (with p's coordinates): the same options and point give the same estimate.
  std::uint64_t seed = 0x5eedb0u;
};

struct BounceResult {
  Xyz irradiance;      ///< W m⁻² per XYZ channel (683 · y is lux)
  Xyz standard_error;  ///< of `irradiance`, per channel
  int rays = 0;        ///< paths traced (nx · ny)
};

/// The first light at a surface point x with unit normal n (facing the room): irradiance, XYZ W m⁻².
using FirstLight = std::function<Xyz(glm::dvec3 x, glm::dvec3 n)>;

/// The bounce estimator for one frame: the reference (the interior's rays and reflectances) and the
/// first light at the path vertices. Thread-safe; the reference (and the lighting) must outlive it.
class BounceReference {
public:
  /// First light: direct (`sun_samples` disk directions and `lobe_samples` per distinct lobe of
  /// textured glass, InteriorReference::sun_directions) plus sky (InteriorReference::sky, every pane).
  /// The lobe's directions default to kBounceLobeSamples, not kLobeSamples: a bounce estimate averages
  /// the first light of many vertices, and the lobe's rays are most of a vertex's cost.
  BounceReference(const InteriorReference& reference, const InteriorLighting& light, int sun_samples = 4,
                  int lobe_samples = kBounceLobeSamples);
  /// Any first light (the tests' analytic uniform light).
  BounceReference(const InteriorReference& reference, FirstLight first_light);
  BounceReference(const BounceReference&) = delete;  // the first light may refer to this object's directions
  BounceReference& operator=(const BounceReference&) = delete;

  /// The irradiance at p (unit normal n) of BounceOptions::bounces diffuse bounces
  /// (BounceOptions::sun_samples is ignored here: the constructor's apply).
  BounceResult irradiance(glm::dvec3 p, glm::dvec3 n, const BounceOptions& options) const;
  /// The first light F at a surface point.
  Xyz first_light(glm::dvec3 x, glm::dvec3 n) const { return first_(x, n); }

private:
  const InteriorReference& reference_;
  InteriorReference::SunDirections dirs_;
  FirstLight first_;
};

/// One point: BounceReference(reference, light, options.sun_samples).irradiance(p, n, options).
BounceResult bounce_irradiance(const InteriorReference& reference, const InteriorLighting& light, glm::dvec3 p,
                               glm::dvec3 n, const BounceOptions& options = {});

}  // namespace vitrail
