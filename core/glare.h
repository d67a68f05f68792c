#pragma once
// The eye's disability glare on a frame (docs/rendering.md "Glare"): the light the eye's media scatter
// from a bright window over the stone around it, the veil that makes a sunlit lancet blaze and hides the
// tracery beside it.
//
// The point spread is the CIE's age-adjusted Stiles-Holladay equation (CIE 146:2002; Vos 2003, "On the
// cause of disability glare and its dependence on glare angle, age and ocular pigmentation", Clin Exp
// Optom 86(6) 363-370): a source giving the illuminance E at the eye, θ degrees off the line of sight,
// adds the veiling luminance
//     L_veil = 10 (1 + (A/70)⁴) E / θ²    (cd/m², lx, degrees; valid 1° < θ < 30°),
// i.e. a spread of c/θ² per steradian with c = 10 (1 + (A/70)⁴) (π/180)² in radians. The light it moves
// leaves the source's own image, so the frame's energy is kept: out = (1 − s) L + L ⊛ K, s = ∫ K.
//
// K is approximated by Gaussians one octave apart: ∫ G_σ(θ) d ln σ = 1/(2π θ²) for the normalised 2-D
// Gaussian G_σ, so c/θ² ≈ Σ_k w G_{σ_k}(θ) with w = 2π c ln 2 (each octave carries the same share of
// the light) and σ_k = 1°, 2°, …, 32°: within 6.4 % of 1/θ² from 2° to 16° (test
// Glare.APointSourcesVeilFollowsTheEquationAndKeepsTheEnergy), flat inside 1° (there the equation is not
// valid; its small-angle terms and the eye's optical blur fall within a few pixels), falling past 30°;
// s = 8.1 % at 25 years. Each Gaussian is blurred at the level of a [1 3 3 1]/8 pyramid where it spans
// two texels or more and brought back by bilinear interpolation, out of frame counting as black (light
// from outside the view is not known; that scattered out of it is lost).
// gpu/display.cpp's glare passes are the same arithmetic in float (tested equal).
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace vitrail {

/// The observer's age the glare uses by default, years: a young adult's eye (the age factor 1.016).
inline constexpr double kGlareDefaultAge = 25;
/// The octaves of the Gaussian sum: σ_k = kGlareSigma0Deg · 2^k, k < kGlareOctaves.
inline constexpr int kGlareOctaves = 6;
inline constexpr double kGlareSigma0Deg = 1.0;
/// Each Gaussian is blurred at the coarsest level where σ spans at least this many texels: with 1 the
/// veil is within 6.0 % of the equation from 2° to 16°, with 2 within 5.2 % at more GPU time
/// (docs/rendering.md "Glare", docs/performance.md "Display").
inline constexpr double kGlareMinTexels = 1;

/// `--glare`: on (the observer kGlareDefaultAge years old), off (nullopt), or the observer's age in
/// years, a number in [1, 100]. InputError "--glare 'TEXT': …" otherwise.
std::optional<double> parse_glare(std::string_view text);
/// "on", "off" or the age, read back by parse_glare.
std::string glare_to_string(std::optional<double> age_years);

/// Stiles-Holladay's spread, sr⁻¹: 10 (1 + (A/70)⁴) / θ² with θ in degrees (the equation's own form).
double glare_spread(double theta_deg, double age_years = kGlareDefaultAge);

/// One Gaussian of the sum, in a frame's pixels.
struct GlareOctave {
  double sigma_px = 0;  ///< σ_k over the pixel pitch
  double weight = 0;    ///< its share of the light, w = 2π c ln 2
  int level = 0;        ///< the pyramid level it is blurred at (2^level pixels a texel)
  double level_sigma = 0;  ///< its σ there, texels, less the pyramid's own spread
  int radius = 0;       ///< taps each side, ⌈3 level_sigma⌉
};

/// The octave's normalised Gaussian taps at its level, i = −radius … radius (the CPU's and the GPU's).
std::vector<float> glare_taps(const GlareOctave& o);

/// The sum for a frame whose pixel subtends `pixel_deg` at its centre (> 0).
struct GlareKernel {
  std::vector<GlareOctave> octaves;
  double scattered = 0;  ///< s = Σ w: what leaves each pixel's own image
};
GlareKernel glare_kernel(double pixel_deg, double age_years = kGlareDefaultAge, double min_texels = kGlareMinTexels);
/// The kernel for a pinhole view: glare_kernel(pixel_pitch_deg(fov_deg, height), age_years) (what the PNG
/// writers and the GUI take for their camera and image).
GlareKernel view_glare_kernel(double fov_deg, int height, double age_years = kGlareDefaultAge);

/// The angle one pixel subtends at the centre of a pinhole image `height` pixels tall with vertical
/// field of view `fov_deg`: atan(2 tan(fov/2) / height), degrees.
double pixel_pitch_deg(double fov_deg, int height);

/// The glare applied in place to `rgb` (3 floats a pixel, rows top to bottom, width × height): any
/// linear radiometric or photometric scale, since glare is linear. A negative channel (a glass outside
/// the sRGB gamut) sends no veil but keeps (1 − s) of itself; a non-finite one sends none and is left
/// to the display transform.
void apply_glare(std::span<float> rgb, int width, int height, const GlareKernel& kernel);

}  // namespace vitrail
