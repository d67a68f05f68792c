#pragma once
// A glass: its absorption α(λ), thickness, refractive index and surface scatter, the bundled library
// of historical colours (data/glass/*.toml) and the import of a measured transmittance spectrum.
//
// Units: wavelength nm; α in 1/mm (Napierian: internal transmittance τ = exp(−α d)); thickness mm.
// The spectral tables cover 300-830 nm (the CIE range and the near-UV edge); beyond a table's ends its
// end values hold.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/spectrum.h"

namespace vitrail {

/// A Gaussian absorption band in wavenumber (energy), the usual shape of a ligand-field or plasmon band
/// on an energy axis: α(ν̃) = peak · exp(−4 ln 2 (ν̃ − ν̃₀)² / w²), ν̃ = 10⁷/λ[nm] cm⁻¹.
struct AbsorptionBand {
  double centre_nm = 0;   ///< band centre ν̃₀ = 10⁷/centre_nm
  double fwhm_cm1 = 0;    ///< full width at half maximum w, cm⁻¹ (> 0)
  double peak_per_mm = 0; ///< α at the centre, 1/mm (≥ 0)
  std::string species;    ///< e.g. "Co2+"; documentation only
  double alpha_at(double nm) const;
};

/// An Urbach (exponential) absorption edge, the near-UV edge of the base glass or a charge-transfer edge
/// (Fe³⁺, Fe³⁺–S²⁻): α(E) = α_ref · exp((E − E_ref)/E_u), E = hc/λ in eV. α is capped at kEdgeCapPerMm.
struct UrbachEdge {
  double wavelength_nm = 0;   ///< λ_ref, where α = alpha_per_mm
  double alpha_per_mm = 0;    ///< α_ref ≥ 0
  double urbach_ev = 0.1;     ///< E_u > 0 (steepness; smaller is sharper)
  static constexpr double kEdgeCapPerMm = 1e4;
  double alpha_at(double nm) const;
};

/// An absorption recipe: background + edges + bands, sampled at 1 nm on 300-830 nm.
struct AbsorptionModel {
  double background_per_mm = 0;
  std::vector<UrbachEdge> edges;
  std::vector<AbsorptionBand> bands;
  double alpha_at(double nm) const;
  SpectrumTable tabulate() const;
};

/// A thin coloured layer fused onto clear glass (flashed glass: how medieval reds were made).
struct FlashedLayer {
  SpectrumTable alpha_per_mm;
  double thickness_mm = 0;
};

/// The texture of a hand-made glass (a `[texture]` table of its TOML), all physical: what the glass
/// is, not how it is drawn (docs/rendering.md "Glass texture" gives the per-pixel model). Machine-made
/// float glass (scatter_exponent ≥ 1000) has none. Zero amplitudes switch a feature off.
struct GlassTexture {
  /// Thickness variation of blown glass: the glass is d (1 + a · noise) thick, noise ∈ [−1, 1] on a
  /// lattice of `cell_mm` (the existing antique-glass thickness noise, per glass). a ∈ [0, 0.5].
  double thickness_variation = 0;
  double cell_mm = 125;            ///< thickness-noise cell, mm (1000/cell = AntiqueDetail::cells_per_metre)
  /// Hammered / rolled surface: the exit direction tilts by up to this many radians (surface slope
  /// noise at a quarter of `cell_mm`), moving the lobe's highlight across the pane. [0, 0.2]
  double hammer_rad = 0;
  /// Streaks and cords: an anisotropic thickness variation, relative amplitude [0, 0.5], cells of
  /// streak_length_mm along the cord and streak_width_mm across it; the direction is random per pane
  /// (each piece is cut from the sheet at its own angle).
  double streak_amplitude = 0;
  double streak_length_mm = 80;
  double streak_width_mm = 4;
  /// Seeds (small gas bubbles): mean number per dm², the largest radius (mm; radii are uniform in
  /// [r/2, r]) and the contrast c ∈ [0, 1] of the scattering spot (dark core 1 − c, bright halo).
  double seeds_per_dm2 = 0;
  double seed_radius_mm = 0.8;
  double seed_contrast = 0.5;
  bool any() const { return thickness_variation > 0 || hammer_rad > 0 || streak_amplitude > 0 || seeds_per_dm2 > 0; }
};

struct Glass {
  std::string id;            ///< library key (file stem), e.g. "cobalt-blue"
  std::string name;          ///< display name
  std::string provenance;    ///< where its numbers come from
  SpectrumTable alpha_per_mm;///< base (substrate) glass absorption coefficient
  double thickness_mm = 3;   ///< base glass thickness; a flashed layer adds its own
  double ior = 1.52;         ///< refractive index at 589.3 nm (sodium D)
  double cauchy_b_um2 = 0;   ///< Cauchy dispersion: n(λ) = ior + B (λ⁻² − λ_D⁻²) + C (λ⁻⁴ − λ_D⁻⁴), λ in µm
  double cauchy_c_um4 = 0;
  std::optional<FlashedLayer> flash;
  double scatter_exponent = 200;  ///< n of the forward lobe (V·L')ⁿ; larger is a smoother surface
  double diffuse_fraction = 0.1;  ///< full model: share of the transmitted light scattered Lambertian
  GlassTexture texture;           ///< seeds, streaks, hammered surface, thickness variation (none by default)

  /// n(λ); InputError-free: validate() has checked the result stays in (1, 3].
  double ior_at(double nm) const;
  /// Napierian optical depth at normal incidence, α_base d_base + α_flash d_flash.
  double optical_depth_at(double nm) const;
  /// Total thickness (base + flash), mm.
  double total_thickness_mm() const;
  /// Throws InputError (prefixed with `where`) if a field is out of range.
  void validate(const std::string& where) const;
};

/// A bundled glass by id; InputError listing the ids (with a did-you-mean) if unknown.
const Glass& find_glass(std::string_view id);
/// All bundled glasses (data/glass/*.toml), sorted by id; loaded once.
const std::vector<Glass>& bundled_glasses();
/// Parses one glass description (TOML). Errors name file:line:column and the field; unknown keys get
/// a did-you-mean. `source_name` is used in messages; the id is the file stem.
Glass parse_glass_toml(std::string_view toml_text, const std::string& source_name);
Glass load_glass_toml(const std::string& path);

/// Single-face normal-incidence reflectance r = ((n − 1)/(n + 1))².
double normal_reflectance(double n);
/// Normal-incidence transmittance of a slab with two identical faces and internal transmittance τ,
/// incoherent multiple reflections: T = τ (1 − r)² / (1 − r² τ²).
double slab_transmittance(double tau, double r);
/// The inverse of slab_transmittance for τ ∈ [0, 1]: the positive root of r² T τ² + (1 − r)² τ − T = 0,
/// written as 2T / ((1 − r)² + √((1 − r)⁴ + 4 r² T²)) so that it has no cancellation (and τ = T at r = 0).
double internal_transmittance(double transmittance, double r);

/// A glass from a measured normal-incidence transmittance CSV (columns wavelength_nm,transmittance in
/// [0, 1], any order; '#' comments). α = −ln τ / d with τ from internal_transmittance and r from n(λ).
/// The table must cover 380-780 nm. T ≤ 0, T ≥ 1 and T above the non-absorbing limit (1 − r)/(1 + r)
/// are InputErrors naming file:line and the column.
Glass glass_from_transmittance_csv(const std::string& path, double thickness_mm, double ior = 1.52);

}  // namespace vitrail
