#pragma once
// The CPU reference for the light inside the building (docs/interior.md), in double precision:
//  - direct sun at a point p with normal n: for each of `sun_samples` directions d over the sun's
//    0.533° disk (occlusion.h sun_disk_directions), the ray p + t d leaves through the nearest window
//    plane it crosses outward; it carries the beam of the pane whose polygon holds the crossing point
//    (exactly, no atlas), nothing where the crossing lies within half a came width of a pane border,
//    nothing when the interior mesh (piers, tracery, jambs, walls) lies before the glass, and nothing
//    when the building mesh lies beyond it (Embree). E = mean over d of beam · max(0, n · d);
//    through textured glass (scatter_exponent n < kLobeFloatExponent, fidelity lobe_spread) the
//    directions are drawn over the sun's disk convolved with the glass's forward lobe (V·L′)ⁿ instead
//    (lobe_directions), one set per distinct n, each counting only the panes of that n (docs/interior.md
//    "Textured glass");
//  - sky light through the windows: per pane, its transmitted radiance (sky and ground light,
//    pane_lighting.h) times the pane's exact projected solid angle (Lambert's formula,
//    interior_geometry.h) times, with fidelity sky_visibility, the pane's visible fraction from the
//    point: shadow rays through the interior mesh toward stratified points of the pane, weighted by
//    the form-factor kernel cos θ_p cos θ_s / r² (pane_visibility; exactly 1 when nothing blocks);
//  - the interreflected light: InteriorLighting::interreflected (the split-flux estimate).
// These are what the GPU's real-time approximations are measured against (docs/accuracy.md).
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "core/interior_geometry.h"
#include "core/pane_lighting.h"
#include "core/ray_scene.h"
#include "core/scene.h"

namespace vitrail {

/// A glass whose scatter_exponent is at least this is float glass: its beam is not spread, and its
/// pools are computed exactly as without the lobe (docs/interior.md "Textured glass").
inline constexpr double kLobeFloatExponent = 1000;
/// Directions per distinct lobe at a point (more when `sun_samples` is more).
inline constexpr int kLobeSamples = 64;
/// Per-axis RMS of the lobe's direction offsets (tangent-plane units): the density ∝ cosⁿθ per solid
/// angle on the hemisphere has ⟨sin²θ⟩ = 2/(n + 3), so σ = 1/√(n + 3).
double lobe_sigma(double n);
/// The tangent of the half-angle of the uniform disk with the second moment of the sun's disk convolved
/// with the lobe: 2 √(tan²α_sun / 4 + σ²) = tan α_sun ⊕ 2σ; tan α_sun (0.2665°) for n ≤ 0 (no lobe).
double spread_tan_radius(double n);
/// `count` stratified directions (deterministic) over the sun's disk around `sun` convolved with the
/// lobe cosⁿθ: the lobe's offset by inverting its exact cone share 1 − cos^(n+1)θ over a concentric
/// disk map, each paired with one of sun_disk_directions(sun, count) by a fixed permutation.
std::vector<glm::dvec3> lobe_directions(glm::dvec3 sun, double n, int count);
/// Per pane: its glass's scatter_exponent where the beam spreads (fidelity lobe_spread on and the
/// exponent below kLobeFloatExponent), else 0.
std::vector<double> pane_lobe_exponents(const Scene& scene);

class InteriorReference {
public:
  /// The scene must have an interior and outlive this.
  explicit InteriorReference(const Scene& scene);
  const Scene& scene() const { return scene_; }
  const std::vector<InteriorWindow>& windows() const { return windows_; }

  /// The directions of the direct term for one frame: `sun_samples` over the sun's disk for float
  /// glass, and per distinct lobe exponent max(kLobeSamples, sun_samples) lobe_directions().
  struct SunDirections {
    std::vector<glm::dvec3> disk;
    std::vector<double> lobe_n;                      ///< distinct exponents of the scene's textured panes
    std::vector<std::vector<glm::dvec3>> lobe;       ///< per lobe_n
  };
  /// `lobe_samples`: the lobe's directions (the default kLobeSamples; bench_interior --accuracy
  /// measures fewer against 256).
  SunDirections sun_directions(const InteriorLighting& light, int sun_samples, int lobe_samples = kLobeSamples) const;
  /// Direct irradiance (XYZ, W m⁻²) at p with unit normal n (toward the room).
  Xyz direct(glm::dvec3 p, glm::dvec3 n, const InteriorLighting& light, int sun_samples) const;
  Xyz direct(glm::dvec3 p, glm::dvec3 n, const InteriorLighting& light, const SunDirections& dirs) const;
  /// Per pane, its lobe exponent (pane_lobe_exponents: 0 for a beam that does not spread).
  const std::vector<double>& pane_lobes() const { return lobe_; }
  /// The same for one exact direction d toward the sun (a point sun): beam · max(0, n · d) or 0.
  Xyz direct_along(glm::dvec3 p, glm::dvec3 n, glm::dvec3 d, const InteriorLighting& light) const;
  /// The pane the ray p + t d leaves the building through (its glass, not its came), or −1.
  int exit_pane(glm::dvec3 p, glm::dvec3 d, double* t_exit = nullptr) const;
  /// The pane whose beam reaches p along d: exit_pane() with nothing of the interior before the glass
  /// and nothing of the building beyond it (what direct_along() checks), or −1 (no glass, a came, or
  /// blocked). Independent of the light: the year's per-sensor sun table (core/annual.cpp).
  int sunlit_pane(glm::dvec3 p, glm::dvec3 d) const;
  /// Sky irradiance (XYZ, W m⁻²) through every pane: exact per-pane form factors times, with the
  /// scene's fidelity sky_visibility, each pane's visible fraction (pane_visibility); else no blocking.
  Xyz sky(glm::dvec3 p, glm::dvec3 n, const InteriorLighting& light) const;
  /// The same with no blocking whatever the knob: Lambert's exact form factors alone.
  Xyz sky_unblocked(glm::dvec3 p, glm::dvec3 n, const InteriorLighting& light) const;
  /// The visible fraction of pane k seen from p (normal n) whose exact Ω⊥ is `omega`: over the cell
  /// centres inside the pane of an m × m grid on its (u, v) bounds, m = sky_visibility_grid(omega)
  /// (for m = 1, or when no centre is inside, the area centroid alone), Σ w V / Σ w with
  /// w = max(0, cos θ_p) max(0, cos θ_s) / r²
  /// and V whether sees_glass(); exactly 1 when every point is seen (or every w is 0). Deterministic.
  double pane_visibility(glm::dvec3 p, glm::dvec3 n, std::size_t pane, double omega) const;
  /// Whether nothing of the interior lies on the segment from p to q, a point of a window's glass,
  /// up to 1 mm before it (the direct term's rule: tracery starts 5 mm inside the glass).
  bool sees_glass(glm::dvec3 p, glm::dvec3 q) const;
  /// The kernel-weighted (w = max(0, cos θ_p) max(0, cos θ_s) / r²) share of points of window `win`'s
  /// plane that p sees (sees_glass): the centres inside `polygon` ((u, v) metres) of an nx × ny grid
  /// on [lo, hi], the polygon's area centroid alone for a 1 × 1 grid whose polygon holds it, or when
  /// no centre is inside. Exactly 1 when every point is seen (or every w is 0). pane_visibility()'s
  /// and the renderer's (core/window_visibility.h) quadrature.
  double visible_share(glm::dvec3 p, glm::dvec3 n, const InteriorWindow& win, const Polygon& polygon, glm::dvec2 lo,
                       glm::dvec2 hi, int nx, int ny) const;
  /// The first interior surface along a ray: its triangle and distance.
  std::optional<RayScene::Hit> intersect(glm::dvec3 origin, glm::dvec3 direction) const;

private:
  const Scene& scene_;
  std::vector<InteriorWindow> windows_;
  std::unique_ptr<RayScene> interior_, building_;
  std::vector<double> lobe_;     // per pane, 0: float
  std::vector<double> lobe_n_;   // distinct nonzero lobe_ values
  /// Per window a uniform grid over its (u, v) bounds: per cell the panes whose bounding box meets it,
  /// in the window's pane order, so exit_pane() tests a few polygons, not all (the same answer).
  struct PaneBins {
    double cell = 1;
    std::int64_t nx = 1, ny = 1;
    std::vector<std::uint32_t> begin;  // nx · ny + 1
    std::vector<int> panes;
  };
  std::vector<PaneBins> bins_;
  /// Σ over panes facing p of Ω⊥ · L, times pane_visibility() when `blocked`.
  Xyz sky_sum(glm::dvec3 p, glm::dvec3 n, const InteriorLighting& light, bool blocked) const;
  /// sunlit_pane() given the exit pane and its distance t: `pane`, or −1 when blocked.
  int unblocked(glm::dvec3 p, glm::dvec3 d, int pane, double t) const;
  /// Σ over dirs of direct_along() for the panes whose lobe is `lobe`.
  Xyz direct_sum(glm::dvec3 p, glm::dvec3 n, const std::vector<glm::dvec3>& dirs, const InteriorLighting& light,
                 double lobe) const;
};

/// Sky visibility (fidelity sky_visibility, docs/interior.md "Sky visibility"): a pane or cluster
/// term gets about one shadow ray per this much of its projected solid angle (sr), at least one.
inline constexpr double kSkyVisibilitySolidAngle = 1e-3;
/// A cluster term's rays: at least this many (or its pane count), at most kSkyVisibilityClusterMax.
inline constexpr std::size_t kSkyVisibilityClusterMin = 4;
inline constexpr std::size_t kSkyVisibilityClusterMax = 64;
/// A pane's sample grid has at most this many cells per axis (256 rays).
inline constexpr int kSkyVisibilityMaxGrid = 16;
/// The cells per axis of a pane's visibility grid for Ω⊥ = omega: ⌈√(omega / kSkyVisibilitySolidAngle)⌉
/// within [1, kSkyVisibilityMaxGrid].
int sky_visibility_grid(double omega);

/// A sensor point of the floor grid.
struct Sensor {
  glm::dvec3 position{0};
  glm::dvec3 normal{0, 0, 1};
};
/// Points on a square grid of `spacing_m` over the interior's plan, `height_m` above the floor
/// (the "floor" object) wherever a vertical ray finds the floor below the point, in row-major order
/// from the south-west. InputError for a spacing outside [0.05, 50] m or a height outside [0, 100] m,
/// or more than `max_sensors` points.
std::vector<Sensor> floor_sensors(const InteriorReference& reference, double spacing_m, double height_m,
                                  std::size_t max_sensors = 4'000'000);

/// The light at one sensor, XYZ irradiance in W m⁻² (683 · Y is the illuminance in lux).
struct SensorLight {
  Xyz direct, sky, interreflected;
  Xyz total() const {
    return {direct.x + sky.x + interreflected.x, direct.y + sky.y + interreflected.y, direct.z + sky.z + interreflected.z};
  }
};

/// SensorGrid's clustered sky term: a cluster of a window's panes (a node of the window's tree)
/// farther from a sensor than this many times its diameter is one point-form term (docs/interior.md
/// "Sensor grid"); chosen so that the per-sensor sky error is under 0.5 % at the 95th percentile on
/// the bundled scenes (docs/accuracy.md).
inline constexpr double kSensorClusterFarField = 8.0;

/// Sensors with what does not change over a day cached: each sensor's sky term as a short list of
/// (node, Ω⊥ · V) terms, so an instant costs the direct rays and one multiply-add per term. V, with
/// the scene's fidelity sky_visibility (else 1): a pane's term its pane_visibility() (the
/// reference's, so far_field 0 is InteriorReference::sky); a cluster's, over n = ⌈Ω⊥ /
/// kSkyVisibilitySolidAngle⌉ of its panes (within [kSkyVisibilityClusterMin, kSkyVisibilityClusterMax]
/// and at most its pane count, evenly spaced in the tree's order), the
/// kernel-weighted share (w = A cos θ_p cos θ_s / r² at each pane's centroid) of those whose centroid
/// sees_glass().
///
/// The nodes: node k < panes is pane k; the others are clusters, per window a binary tree over its
/// panes (split at the median of the longer extent of the panes' centroids). A node has the area A
/// of its panes, their area centroid c and a diameter D (a bound on twice the distance from c to any
/// of its vertices); its radiance is the area-weighted mean of its panes' (node_means()).
class SensorGrid {
public:
  /// The reference must outlive this. `far_field` > 0: per window from the root, a node farther from
  /// the sensor than far_field × D is one term, its point form A cos θ_s cos θ_p / r²; a nearer
  /// cluster opens into its two children; a nearer pane gets Lambert's exact polygon (relative
  /// error of a lone pane's point form about (D / 2r)², 0.4 % at 8). 0: exact, every pane Lambert's
  /// polygon, one term per pane in pane order (the reference; `vitrail illuminance --exact`).
  SensorGrid(const InteriorReference& reference, std::vector<Sensor> sensors,
             double far_field = kSensorClusterFarField);
  const std::vector<Sensor>& sensors() const { return sensors_; }
  double far_field() const { return far_field_; }

  /// One term of a sensor's sky sum: Ω⊥ (sr) of a node times that node's mean radiance.
  struct SkyTerm {
    std::uint32_t node = 0;
    float factor = 0;
  };
  /// Sensor i's terms: its sky is Σ factor · node_means(pane_sky)[node].
  std::span<const SkyTerm> sky_terms(std::size_t sensor) const {
    return {terms_.data() + term_begin_[sensor], terms_.data() + term_begin_[sensor + 1]};
  }
  std::size_t term_count() const { return terms_.size(); }
  std::size_t node_count() const { return node_area_.size(); }
  /// Per node the area-weighted mean of per-pane rows of `width` values (pane k's row at
  /// pane_values[k · width]): a pane's node is its own row exactly, a cluster's Σ A_k row_k / Σ A_k.
  std::vector<double> node_means(std::span<const double> pane_values, std::size_t width) const;
  /// Every sensor's light for one frame, `sun_samples` directions over the sun's disk (in parallel).
  std::vector<SensorLight> evaluate(const InteriorLighting& light, int sun_samples) const;

private:
  const InteriorReference& reference_;
  std::vector<Sensor> sensors_;
  double far_field_ = 0;
  // The nodes (panes first), children before parents.
  std::vector<double> node_area_;
  std::vector<std::array<std::int32_t, 2>> node_child_;  // −1: a pane
  std::vector<SkyTerm> terms_;                          // sensor-major
  std::vector<std::size_t> term_begin_;                 // sensors + 1
};

}  // namespace vitrail
