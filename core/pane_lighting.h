#pragma once
// Rendering a window, split as DESIGN.md "Separability" asks: everything that depends on the glass, the
// sun and the sky but not on the view is done once per pane per frame (frame_lighting(), all spectral
// work: grid nodes → XYZ); per pixel only a scalar lobe, the procedural antique-glass detail and the
// fixed XYZ → linear sRGB matrix remain (shade_pixel()), so per-pixel cost does not grow with the
// spectral sample count.
// The GPU shader gpu/shaders/glass.frag evaluates shade_pixel() in float; docs/rendering.md derives the
// formula and states what the GPU must match.
//
// Units. A pixel is the CIE 1931 XYZ of the spectral radiance it shows, in W m⁻² sr⁻¹ (Y × 683 lm/W is
// the luminance in cd/m²), written out as linear sRGB (IEC 61966-2-1, D65; xyz_to_linear_srgb()), also in
// W m⁻² sr⁻¹. The per-pane colours are kept in XYZ, not RGB, because XYZ of a non-negative spectrum is
// never negative, so the thickness variation (an exponential per channel) is defined for every glass;
// a saturated glass's linear sRGB has negative channels. The paper model's bracket (N·L) + (V·L′)ⁿ is
// read as 1/sr, as optics.h does.
//
// The per-pixel formula, with S a pane's PaneShading, V the unit vector from the surface point toward the
// eye, L′ = −(unit sun vector) (FrameLighting::lprime; a parallel slab returns light to its incoming
// direction, so L′ is the same for every pane), f the thickness factor and w the ripple vector of
// pane_detail() (f = 1, w = 0 when those features are off):
//   L″ = ripple ? normalize(L′ + S.ripple_amplitude · w) : L′
//   x  = |V − L″|²/2  (= 1 − V·L″, with relative precision near the lobe's peak)
//   h  = lobe ? lobe_power(x, S.exponent) : 0           (= max(0, V·L″)^n)
//   g  = thickness ? exp(−S.tau · (f − 1)) : 1                         (per X, Y, Z channel)
//   XYZ = M · g · P · (S.direct · (S.diffuse_weight + S.lobe_weight · h) + (sky ? S.sky : 0))
//   P  = paint ? exp(−c · S.paint_tau − s · S.stain_tau) : 1          (per channel; core/paint.h)
//   with cames: XYZ = (1 − c) XYZ + c · p(d/r) · lead   (c = came_coverage(), p = lead_profile())
//   pixel = xyz_to_linear_srgb(XYZ),   luminance = 683 · XYZ.y
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "core/daylight.h"
#include "core/glass.h"
#include "core/occlusion.h"
#include "core/optics.h"
#include "core/scene.h"
#include "core/solar.h"
#include "core/spectrum.h"

namespace vitrail {

/// Everything a pixel of one pane needs, for one frame. Plain floats, 32 of them, laid out exactly as
/// the GLSL `struct PaneShading { vec4 direct_diffuse; vec4 sky_lobe; vec4 tau_exponent; vec4 detail;
/// vec4 streak_axes; vec4 texture; vec4 paint; vec4 stain; }` in a std430 SSBO (stride 128 bytes); the
/// byte offsets are in the comments.
struct PaneShading {
  /// s · XYZ of E(λ) T(λ, θi), E the direct-normal spectral irradiance and s the sunlit fraction,
  /// W m⁻² (times the view weight below, in 1/sr, it is a radiance). Zero unless the sun is up and in
  /// front of the pane. Offset 0.
  float direct[3] = {0, 0, 0};
  /// Weight of the view-independent part: full (N·L) k_d/π, paper (N·L). 1/sr. Offset 12.
  float diffuse_weight = 0;
  /// The transmitted sky light, XYZ radiance W m⁻² sr⁻¹ (see frame_lighting()). Offset 16.
  float sky[3] = {0, 0, 0};
  /// Weight of max(0, V·L′)ⁿ: full (N·L)(1 − k_d)(n + 2)/(2π), paper 1. 1/sr. Offset 28.
  float lobe_weight = 0;
  /// Per X, Y, Z channel the effective optical depth per unit relative thickness change: a pixel whose
  /// glass is f times the nominal thickness is scaled by exp(−tau (f − 1)); the secant of ln C(f) over
  /// [1 − a, 1 + a], C the pane's XYZ at its lobe peak (worst luminance error 2.2 % at a = 0.15, cobalt
  /// blue; docs/rendering.md). Offset 32.
  float tau[3] = {0, 0, 0};
  /// Lobe exponent n (the glass's scatter_exponent). Offset 44.
  float exponent = 0;
  /// Sunlit fraction of the pane in [0, 1] (the AOV; already folded into `direct`). Offset 48.
  float sunlit = 0;
  /// Relative thickness amplitude a: f = 1 + a · noise, noise in [−1, 1]. Offset 52.
  float thickness_amplitude = 0;
  /// Ripple tilt of the exit direction, radians (small-angle). Offset 56.
  float ripple_amplitude = 0;
  /// Lattice cells per metre of the thickness noise (the ripple uses kRippleOctave times as many). Offset 60.
  float noise_frequency = 0;
  /// Streaks: the noise argument is (uv · A, uv · B), A = (streak_axes[0], [1]) along the cord in cells
  /// per metre, B = (streak_axes[2], [3]) across it. Offset 64.
  float streak_axes[4] = {0, 0, 0, 0};
  /// Relative thickness amplitude of the streaks (added to f). Offset 80.
  float streak_amplitude = 0;
  /// Seeds: lattice cells per metre S (one candidate seed per cell, present with probability 1/2). Offset 84.
  float seed_cells = 0;
  /// Largest seed radius in cells (≤ 1/4, so that a seed lies inside its cell). Offset 88.
  float seed_radius = 0;
  /// Seed contrast c: the core transmits 1 − c, the halo up to 1 + c/3, the mean over the seed 1. Offset 92.
  float seed_contrast = 0;
  /// Painted detail (core/paint.h): per X, Y, Z channel the effective Napierian optical depth of a full
  /// trace line (coverage 1) over this pane's light, τ_g = ln(C / C_painted), C the pane's XYZ at its
  /// lobe peak; a pixel of coverage c is scaled by exp(−c τ_g). Offset 96.
  float paint_tau[3] = {0, 0, 0};
  /// 1 when the pane's window has a paint layer (and the scene's fidelity paint is on), else 0. Offset 108.
  float painted = 0;
  /// The same for the full-strength silver stain, τ_s: exp(−s τ_s). Offset 112.
  float stain_tau[3] = {0, 0, 0};
  float unused = 0;  ///< Offset 124.
};
static_assert(sizeof(PaneShading) == 128, "PaneShading must match the std430 layout of glass.frag");
// Every field at the std430 offset of its glass.frag component (a vec4 is 16-aligned, its components
// follow at +4): a reordered or resized field fails to compile instead of shading with the wrong value.
static_assert(offsetof(PaneShading, direct) == 0, "glass.frag direct_diffuse.xyz");
static_assert(offsetof(PaneShading, diffuse_weight) == 12, "glass.frag direct_diffuse.w");
static_assert(offsetof(PaneShading, sky) == 16, "glass.frag sky_lobe.xyz");
static_assert(offsetof(PaneShading, lobe_weight) == 28, "glass.frag sky_lobe.w");
static_assert(offsetof(PaneShading, tau) == 32, "glass.frag tau_exponent.xyz");
static_assert(offsetof(PaneShading, exponent) == 44, "glass.frag tau_exponent.w");
static_assert(offsetof(PaneShading, sunlit) == 48, "glass.frag detail.x");
static_assert(offsetof(PaneShading, thickness_amplitude) == 52, "glass.frag detail.y");
static_assert(offsetof(PaneShading, ripple_amplitude) == 56, "glass.frag detail.z");
static_assert(offsetof(PaneShading, noise_frequency) == 60, "glass.frag detail.w");
static_assert(offsetof(PaneShading, streak_axes) == 64, "glass.frag streak_axes");
static_assert(offsetof(PaneShading, streak_amplitude) == 80, "glass.frag texture.x");
static_assert(offsetof(PaneShading, seed_cells) == 84, "glass.frag texture.y");
static_assert(offsetof(PaneShading, seed_radius) == 88, "glass.frag texture.z");
static_assert(offsetof(PaneShading, seed_contrast) == 92, "glass.frag texture.w");
static_assert(offsetof(PaneShading, paint_tau) == 96, "glass.frag paint.xyz");
static_assert(offsetof(PaneShading, painted) == 108, "glass.frag paint.w");
static_assert(offsetof(PaneShading, stain_tau) == 112, "glass.frag stain.xyz");
static_assert(alignof(PaneShading) <= 16 && sizeof(PaneShading) % 16 == 0, "std430 array stride of a vec4 struct");

/// The ripple noise runs this many times finer than the thickness noise.
inline constexpr double kRippleOctave = 4.0;

/// Antique-glass detail: hand-blown glass varies in thickness and its surface ripples, so a pane is not a
/// flat colour. Applied to every pane whose glass is not machine-made (scatter_exponent < 1000; float glass
/// is flat).
struct AntiqueDetail {
  double thickness_variation = 0;  ///< relative amplitude a in [0, 0.5]: the glass is d (1 ± a) thick
  double ripple_rad = 0;           ///< tilt of the exit direction, radians, [0, 0.2]
  double cells_per_metre = 8;      ///< thickness-noise lattice frequency, (0, 1000] per metre
  /// Throws InputError naming the field when one is out of range (NaN included).
  void validate() const;
};

/// The texture a glass shows in a scene: its own GlassTexture when the scene's fidelity has `texture`
/// on, with AntiqueDetail's non-zero amplitudes (FrameOptions::detail, the tests' knob) replacing the
/// thickness variation (and its cell) and the hammered tilt; none for float glass (scatter_exponent ≥ 1000).
GlassTexture effective_texture(const Glass& glass, bool texture_on, const AntiqueDetail& detail);

/// Lead seen from inside is lit by the room only: radiance (kLeadReflectance/π) E_room, E_room the
/// interior's interreflected irradiance (InteriorLighting::interreflected; 0 without an interior).
inline constexpr double kLeadReflectance = 0.10;
/// The rounded face of the came: its radiance falls to 1 − kLeadProfileDepth of the centre's at the
/// came's edges (s = distance from the border / half width, p(s) = 1 − kLeadProfileDepth s²).
inline constexpr double kLeadProfileDepth = 0.35;
/// The lead's share of a pixel: the came is the strip of half width r about the pane border, d ≥ 0 the
/// distance of the pixel centre from the border, w the pixel's extent across the border (the
/// border-normal footprint |g · ∂uv/∂x| + |g · ∂uv/∂y|): the box filter of the strip,
///   coverage = clamp((min(d + r, w/2) − max(d − r, −w/2)) / w, 0, 1),
/// 1 inside a wide came, 2r/w on the centre line of a came narrower than a pixel (so a far came still
/// darkens by the area it covers), 0 beyond r + w/2. 0 when r ≤ 0.
double came_coverage(double d, double r, double w);
/// p(s) of kLeadProfileDepth, s clamped to [0, 1].
double lead_profile(double s);

/// The window-local (u, v) metres one pixel step spans at a point of a window plane: dx for one pixel
/// to the right, dy for one pixel down (window_geometry.h uv_footprint()).
struct UvFootprint {
  glm::dvec2 dx{0}, dy{0};
};

/// Shader features; each is a `#define` of the GLSL variant (gpu shader_defines()) and a switch of the CPU
/// renderer, so both compute the same image.
struct RenderFeatures {
  bool sky = true;               ///< VITRAIL_SKY: the transmitted sky term
  bool cames = true;             ///< VITRAIL_CAMES: the lead; the GPU draws WindowGeometry::came_indices only
                                 ///< when on, and the shader cuts the joints to their disks
  bool lobe = true;              ///< VITRAIL_LOBE: the view-dependent lobe
  bool thickness_noise = false;  ///< VITRAIL_THICKNESS_NOISE
  bool ripple = false;           ///< VITRAIL_RIPPLE (the hammered surface)
  bool streaks = false;          ///< VITRAIL_STREAKS: streaks and cords (with VITRAIL_THICKNESS_NOISE)
  bool seeds = false;            ///< VITRAIL_SEEDS: seeds and bubbles
  bool paint = false;            ///< VITRAIL_PAINT: the windows' painted detail (core/paint.h)
  bool interior = false;         ///< the lit interior (GPU: gpu/interior_pass.h; the CPU renderer draws
                                 ///< windows only and ignores it, docs/interior.md)
};
/// Only what the scene uses: no sky term when its fidelity turns the sky off, no cames when every window's
/// came width is 0, texture features only for non-zero amplitudes of the effective_texture() of a glass
/// in the scene, the interior only when the scene has one.
/// The lobe is on (a caller may turn it off).
RenderFeatures render_features(const Scene& scene, const AntiqueDetail& detail);
// The GLSL side of RenderFeatures (its #defines) and of this header's constants (kLeadProfileDepth,
// kRippleOctave, kLobeSeriesLimit, the hash streams) is gpu/shader_defines.h.

/// Points per painted pane for its mean paint transmission in the interior's light.
inline constexpr int kInteriorPaintSamples = 32;

/// Per scene, per glass: what does not change from frame to frame (the glass on the grid and its
/// hemispherical transmittance). The scene must outlive this.
class SceneOptics {
public:
  /// Glasses are looked up in the bundled library (InputError if unknown); `detail` is validated.
  SceneOptics(const Scene& scene, const WavelengthGrid& grid, OpticsModel model, const AntiqueDetail& detail = {});

  const Scene& scene() const { return scene_; }
  const WavelengthGrid& grid() const { return grid_; }
  OpticsModel model() const { return model_; }
  const AntiqueDetail& detail() const { return detail_; }
  std::size_t pane_count() const { return pane_glass_.size(); }
  const PaneGlass& glass(std::size_t pane) const { return glasses_[pane_glass_[pane]].glass; }
  /// Hemispherical transmittance T_h(λ) = ∫₀¹ T(μ) 2μ dμ per grid node at the nominal thickness.
  std::span<const double> hemispherical_transmittance(std::size_t pane) const {
    return glasses_[pane_glass_[pane]].hemispherical[0];
  }

  /// One glass of the scene with its texture and T_h at the thickness factors 1, 1 − a_fit, 1 + a_fit
  /// (the last two only when a_fit > 0), a_fit = thickness_variation + streak_amplitude.
  struct GlassData {
    PaneGlass glass;
    GlassTexture texture;  ///< effective_texture()
    double thickness_amplitude = 0, ripple = 0, fit_amplitude = 0;
    std::vector<double> hemispherical[3];
  };
  const GlassData& glass_data(std::size_t pane) const { return glasses_[pane_glass_[pane]]; }
  /// The paint at kInteriorPaintSamples points of a painted pane (scenes with an interior and paint on;
  /// empty otherwise): the interior's light through the pane takes their mean transmission.
  std::size_t pane_paint_count() const { return pane_paint_.size(); }
  const std::vector<PaintSample>& pane_paint(std::size_t pane) const { return pane_paint_[pane]; }

private:
  const Scene& scene_;
  WavelengthGrid grid_;
  OpticsModel model_;
  AntiqueDetail detail_;
  std::vector<GlassData> glasses_;
  std::vector<std::size_t> pane_glass_;
  std::vector<std::vector<PaintSample>> pane_paint_;
};

/// The light arriving at the building for one frame.
struct Daylight {
  glm::dvec3 sun{0, 0, 1};       ///< unit vector toward the sun, ENU; the sun is up when sun.z > 0
  SampledSpectrum direct_normal; ///< direct-normal spectral irradiance, W m⁻² nm⁻¹ (ignored when the sun is down)
  SampledSpectrum sky_shape;     ///< the sky's spectral shape, any scale (SPCTRAL2 diffuse horizontal); empty or
                                 ///< zero: CIE D65 is used for a sky that is lit anyway (e.g. measured lux at dusk)
  double diffuse_horizontal_lux = 0;  ///< D_v: sets the sky's share of the ground light (PaneVisibility::ground_sky)
};
/// SPCTRAL2 direct-normal and diffuse-horizontal spectra for the sun at `sun` (zenith, Earth-sun distance).
Daylight clear_sky_daylight(const SolarPosition& sun, const Atmosphere& atmosphere = {});

/// The light the windows let into the building for one frame (scenes with an interior only;
/// docs/interior.md). Colours are CIE XYZ.
struct InteriorLighting {
  glm::dvec3 sun{0, 0, 1};  ///< unit vector toward the sun, ENU
  bool sun_up = false;
  /// Per pane: XYZ of E(λ) T(λ, θi), the direct-normal irradiance after the glass, W m⁻² on a plane
  /// normal to the beam, before any shadow (the building's shadow is per point). Zero when the sun is
  /// down or behind the pane.
  std::vector<Xyz> beam;
  /// Per pane: the transmitted sky radiance leaving the pane into the room, Lambertian,
  /// E_sky(λ) T_h(λ) / π, W m⁻² sr⁻¹ (both optics models). `beam` and this are scaled by the pane's
  /// mean paint transmission when its window is painted (per pane, not per point: docs/model.md).
  std::vector<Xyz> pane_sky;
  /// Per window: the glass-area mean of pane_sky (the real-time sky term's source radiance).
  std::vector<Xyz> window_sky;
  /// Flux through all the glass, W (XYZ): Σ A (s · beam · cos θi + π · pane_sky).
  Xyz transmitted_flux;
  /// The interreflected irradiance of the split-flux (integrating-sphere) estimate, uniform over the
  /// interior: Φ ρ̄ / (A (1 − ρ̄)) per channel, A the interior's area and ρ̄ its mean reflectance.
  Xyz interreflected;
  /// The room's mean luminance in the same model, cd/m²: 683 ρ̄ Φ / (π A (1 − ρ̄)) of the Y channel
  /// (first light plus interreflections, spread evenly). What the exposure meter takes for the stone.
  double mean_luminance_cd_m2 = 0;
};

struct FrameLighting {
  glm::dvec3 lprime{0, 0, -1};      ///< L′ = −sun: the direction transmitted sunlight travels (a uniform)
  Xyz lead;                         ///< the came's radiance at its centre line, XYZ W m⁻² sr⁻¹ (a uniform):
                                    ///< (kLeadReflectance/π) E_room, 0 without an interior
  std::vector<PaneShading> panes;   ///< one per Scene::panes entry, in order (the SSBO contents)
  std::optional<InteriorLighting> interior;  ///< present when the scene has an interior
};

/// One frame's lighting. `visibility` is Occlusion::evaluate()'s, one per pane. Per pane:
///  - direct: s E(λ) T(λ, θi) with T from evaluate_pane() at cos θi = N·L, only for N·L > 0 and the sun up;
///  - sky: the pane's sky illuminance E_sky (visibility.sky_illuminance_lux) carries the sky's spectral
///    shape (same colour in every direction, as CieSky::relative_illuminance assumes), scaled on the grid
///    so that 683 ∫ȳ = E_sky; it passes the glass with the hemispherical transmittance T_h (isotropic
///    incidence) and leaves Lambertian: radiance E_sky(λ) T_h(λ)/π (full); paper, whose diffuse term
///    has no 1/π, E_sky(λ) T_h(λ). Zero when the scene's sky is off.
/// With the sun down and no sky illuminance every PaneShading colour is exactly zero.
FrameLighting frame_lighting(const SceneOptics& optics, const Daylight& daylight,
                             std::span<const PaneVisibility> visibility);

// ------------------------------------------------------------------------------------- per pixel

/// The 32-bit integer hash of the noise (Wellons' "lowbias32"), the same bits in C++ and GLSL.
std::uint32_t noise_hash(std::uint32_t x);
/// Value noise on the integer lattice: lattice values are exact multiples of 2⁻²³ in [−1, 1) (identical in
/// float and double), blended with the quintic fade 6t⁵ − 15t⁴ + 10t³, so the noise is C² everywhere and
/// float and double differ only by rounding, also across cell boundaries.
double value_noise(glm::dvec2 p, std::uint32_t seed);

/// The procedural detail at one point of a pane.
struct PaneDetail {
  double thickness_factor = 1;  ///< f: the glass is f × its nominal thickness here
  glm::dvec3 ripple{0};         ///< w in [−1, 1]³: the exit direction tilts by ripple_amplitude · w
  double seed = 1;              ///< M: the seed's redistribution of the transmitted light (1 off seeds)
  double paint = 0;             ///< c: grisaille coverage (core/paint.h PaintLayer::sample; 0 without paint)
  double stain = 0;             ///< s: silver-stain strength
};
/// Hash streams of the noise: thickness 4·pane, ripple 4·pane + 1..3, streaks 4·pane + kStreakStream,
/// seeds 4·pane + kSeedStream + 0..3 (uint arithmetic, wrapping, as in GLSL).
inline constexpr std::uint32_t kStreakStream = 0x40000000u;
inline constexpr std::uint32_t kSeedStream = 0x80000000u;
/// Detail of pane `pane` at window-local (u, v) metres seen through a pixel of footprint `fp`
/// (docs/rendering.md "Glass texture"):
///   f = 1 + a · noise(uv · F, 4·pane) + a_s · φ_s · noise((uv·A, uv·B), 4·pane + kStreakStream),
///       φ_s = 1 / (1 + (|B| ω)²), ω = max(|fp.dx|, |fp.dy|) (the streaks fade where a pixel spans a cord);
///   w_k = noise(uv · 4F, 4·pane + k), k = 1..3 (F = noise_frequency);
///   M = 1 + c · φ · b(t) inside a seed, b(t) = (3t² − 1)(1 − t²), t the distance from its centre over
///       its radius R (cells), φ = 1 / (1 + (S ω / R)²); 1 elsewhere.
/// Features that are off give f = 1, w = 0, M = 1. The footprint-free overload uses ω = 0.
/// The paint (c, s) is not set here: the renderer samples the window's PaintLayer (window_paint()).
PaneDetail pane_detail(const PaneShading& s, int pane, glm::dvec2 uv, const UvFootprint& fp, const RenderFeatures& features);
PaneDetail pane_detail(const PaneShading& s, int pane, glm::dvec2 uv, const RenderFeatures& features);

/// Below this x, lobe_power() takes ln(1 − x) from its Taylor polynomial.
inline constexpr double kLobeSeriesLimit = 0.05;
/// (1 − x)ⁿ for x = |V − L″|²/2 ≥ 0, i.e. max(0, V·L″)ⁿ; 0 for x ≥ 1. Written so that float keeps its
/// digits where n is large: 1 − V·L″ in float has an absolute error of ~1e-7, which n = 5000 would turn
/// into 5e-4 of the lobe; x from the difference vector has a relative one. exp(n ln(1 − x)) with ln(1 − x)
/// from a polynomial for x < kLobeSeriesLimit (GLSL has no log1p).
double lobe_power(double x, double exponent);
/// The scalar that multiplies `direct`: diffuse_weight + lobe_weight · h, h = lobe_power(x, exponent) (1/sr).
double pixel_radiance_scale(const PaneShading& s, double x, const RenderFeatures& features);
/// The pixel's XYZ radiance (W m⁻² sr⁻¹), the formula of this header's comment (times detail.seed), in double; the pixel is
/// xyz_to_linear_srgb() of it and its luminance 683 × Y. `view_dir` is the unit vector from the surface
/// point toward the eye; `lprime` FrameLighting::lprime.
Xyz shade_pixel(const PaneShading& s, glm::dvec3 lprime, glm::dvec3 view_dir, const PaneDetail& detail,
                const RenderFeatures& features);

/// The paint of a window at uv for a pixel of footprint fp (ω = max(|fp.dx|, |fp.dy|)), written into
/// detail.paint and detail.stain; nothing without a layer or with the feature off.
void window_paint(const Window& window, glm::dvec2 uv, const UvFootprint& fp, const RenderFeatures& features,
                  PaneDetail& detail);

/// The pixel with its lead: (1 − c) glass + c · lead_profile(s) · lead, c = coverage (came_coverage()),
/// s = distance from the border / half came width.
Xyz with_lead(const Xyz& glass, const Xyz& lead, double coverage, double s);

}  // namespace vitrail
