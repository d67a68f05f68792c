#pragma once
// Spectra and colour: wavelength grids with quadrature weights, the CIE 1931 2° observer and D65,
// spectrum → XYZ → linear sRGB (IEC 61966-2-1, D65 white), luminance, display encoding, CIE Lab and
// CIEDE2000.
//
// Units: wavelength nm. A spectrum on a grid is one value per grid node; XYZ of a spectrum in units U
// per nm is in U (∫ value · cmf dλ). Luminance in cd/m² is 683 lm/W × Y when the spectrum is a spectral
// radiance in W m⁻² sr⁻¹ nm⁻¹ (illuminance in lux for an irradiance in W m⁻² nm⁻¹).
//
// Quadrature. Every grid is a set of basis functions φᵢ(λ) that sum to one at every wavelength of the
// CIE table (360-830 nm, 1 nm). A spectrum given by its node values vᵢ stands for Σ vᵢ φᵢ(λ), and its
// tristimulus values are Σ vᵢ wᵢ with wᵢ = ∫ φᵢ(λ) cmf(λ) dλ, integrated by the trapezoid rule on the
// 1 nm CIE samples. Because the φᵢ sum to one, a constant spectrum integrates exactly on every grid.
//  - reference: the 471 CIE wavelengths 360-830 nm, 1 nm; φᵢ is 1 at node i (the trapezoid rule).
//  - sampled N (4 ≤ N ≤ 81): N nodes evenly spaced over 380-780 nm (N = 81 is the CIE 5 nm grid);
//    φᵢ are the piecewise-linear "hat" functions, the first held constant down to 360 nm and the last
//    up to 830 nm. Node values are point samples of the spectrum (project()). The result converges to
//    the reference as N grows (second order in the node spacing for smooth spectra).
//  - rgb: the paper's coarse model, three box bands, blue 360-490 nm, green 490-590 nm, red 590-830 nm
//    (a boundary wavelength counts half to each side). A band's value is the average of the spectrum
//    over the band weighted by the observer's sensitivity x̄ + ȳ + z̄ (project()), as a colour picked
//    by eye or camera would be, and the band's weight is the CMF integral over it. A plain (unweighted)
//    band average was tried first: through cobalt blue under a 2° sun it overstated Y sevenfold, because
//    the red band's ȳ sits on its dark short-wave end (docs/accuracy.md). The representative
//    wavelengths (for a refractive index) are the band midpoints within 380-780 nm: 435, 540 and
//    685 nm. Band values stay non-negative, unlike sRGB-primary projections, so an absorption colour
//    exp(−α l) per band is always defined.
#include <array>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace vitrail {

struct Xyz {
  double x = 0, y = 0, z = 0;
};
struct Rgb {
  double r = 0, g = 0, b = 0;
};
struct Lab {
  double l = 0, a = 0, b = 0;
};

/// A tabulated spectrum: strictly increasing wavelengths, linear interpolation between samples, the
/// end values held beyond the ends.
struct SpectrumTable {
  std::vector<double> wavelength_nm;
  std::vector<double> value;
  double at(double nm) const;
};

/// The CIE 1931 2° standard observer, 360-830 nm at 1 nm (data/spectra/cie1931_2deg_cmf.csv).
struct CieObserver {
  std::vector<double> wavelength_nm, xbar, ybar, zbar;
};
/// Loaded once from the data directory (thread-safe); throws InputError if the file is missing or bad.
const CieObserver& cie1931_observer();
/// CIE standard illuminant D65, relative, 100 at 560 nm, 300-830 nm at 1 nm (data/spectra/cie_d65.csv).
const SpectrumTable& cie_d65();

/// Reads a CSV table with a header row: the first column is the wavelength, then `columns` more
/// (named by the header). Errors (InputError) name file:line and the column.
std::vector<SpectrumTable> read_spectrum_csv(const std::string& path, std::size_t columns);

/// A reflectance spectrum seen under daylight, per CIE XYZ channel: ρ_c = ∫ D65 ρ c̄ dλ / ∫ D65 c̄ dλ
/// for c̄ = x̄, ȳ, z̄ (360-830 nm at 1 nm). A flat ρ gives ρ in all three.
std::array<double, 3> d65_reflectance(const SpectrumTable& reflectance);

class WavelengthGrid {
public:
  enum class Kind { rgb, sampled, reference };
  static constexpr int kMinSamples = 4;
  static constexpr int kMaxSamples = 81;

  static WavelengthGrid rgb();
  /// N nodes over 380-780 nm; InputError unless kMinSamples ≤ n ≤ kMaxSamples.
  static WavelengthGrid sampled(int n);
  /// The 1 nm CIE grid (360-830 nm): the reference every other grid is measured against.
  static WavelengthGrid reference();
  /// "rgb", an integer 4..81, or "reference"/"1nm"; InputError otherwise.
  static WavelengthGrid parse(std::string_view text);

  Kind kind() const { return kind_; }
  std::size_t size() const { return nodes_.size(); }
  /// "rgb", "8", "reference".
  std::string name() const;
  /// The node wavelengths (rgb: the band midpoints 435, 540, 685 nm).
  std::span<const double> wavelength_nm() const { return nodes_; }
  /// Tristimulus weight of each node: XYZ = Σ vᵢ weights()[i].
  std::span<const Xyz> weights() const { return weights_; }

  /// The node values of a spectrum: point samples (sampled, reference) or observer-weighted band
  /// averages over the 1 nm CIE wavelengths (rgb).
  std::vector<double> project(const std::function<double(double)>& f) const;
  /// rgb only: −ln of the (observer-weighted) band average of exp(−g(λ)), the band's effective optical depth for a spectrum
  /// of optical depths g ≥ 0; computed without underflow. Other grids: the point samples of g.
  std::vector<double> project_optical_depth(const std::function<double(double)>& g) const;
  /// Σ vᵢ wᵢ; values.size() must equal size().
  Xyz to_xyz(std::span<const double> values) const;

private:
  Kind kind_ = Kind::reference;
  std::vector<double> nodes_;
  std::vector<Xyz> weights_;
  // rgb only: band membership (0, 0.5 or 1) of each CIE wavelength, per band.
  std::array<std::vector<double>, 3> band_;
};

/// K_cd = 683 lm/W, the luminous efficacy of monochromatic radiation of frequency 540 THz (≈ 555 nm),
/// by which the SI defines the candela (SI Brochure, 9th edition, 2019, §2.3.1); the CIE photometric
/// quantities are K_cd ∫ ȳ(λ) S(λ) dλ. The only copy of the number: the GLSL gets it as VITRAIL_EFFICACY
/// (gpu/shader_defines.h).
inline constexpr double kMaxLuminousEfficacy = 683.0;
/// 683 lm/W × Y: cd/m² for a spectral radiance (W m⁻² sr⁻¹ nm⁻¹), lux for an irradiance.
double luminance(const WavelengthGrid& grid, std::span<const double> values);

/// The IEC 61966-2-1 matrix XYZ → linear sRGB (rows R, G, B; D65 white): xyz_to_linear_srgb()'s, and the
/// shaders' as VITRAIL_XYZ_TO_LINEAR_SRGB (gpu/shader_defines.h).
inline constexpr double kXyzToLinearSrgb[3][3] = {
    {3.2406, -1.5372, -0.4986}, {-0.9689, 1.8758, 0.0415}, {0.0557, -0.2040, 1.0570}};
/// XYZ → linear sRGB with kXyzToLinearSrgb (Y = 1 white → RGB ≈ 1, 1, 1).
Rgb xyz_to_linear_srgb(const Xyz& xyz);
/// Linear sRGB → XYZ, the inverse IEC 61966-2-1 matrix.
Xyz linear_srgb_to_xyz(const Rgb& rgb);
/// The IEC 61966-2-1 transfer function for one channel; the input is clamped to [0, 1] first (a display
/// value), so out-of-gamut channels show as 0 or 1.
double srgb_encode(double linear);
/// x, y chromaticity; 0, 0 for black.
std::array<double, 2> chromaticity(const Xyz& xyz);
/// CIE 1976 L*a*b* relative to `white` (same scale as xyz).
Lab xyz_to_lab(const Xyz& xyz, const Xyz& white);
/// CIEDE2000 colour difference, the formulation and conventions of Sharma, Wu & Dalal (2005),
/// "The CIEDE2000 color-difference formula: implementation notes, supplementary test data, and
/// mathematical observations", Color Res. Appl. 30(1) 21-30; kL = kC = kH = 1.
double ciede2000(const Lab& a, const Lab& b);

}  // namespace vitrail
