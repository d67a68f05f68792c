#pragma once
// The Perez, Seals & Michalsky (1993) all-weather sky luminance distribution ("All-weather model for sky
// luminance distribution — preliminary configuration and validation", Solar Energy 50(3), 235–245):
//   l(ζ, γ) = (1 + a exp(b / cos ζ)) (1 + c exp(dγ) + e cos²γ),
// ζ the element's zenith angle and γ its angle to the sun, with a..e from the sky's clearness ε and
// brightness Δ through the paper's Table 1 (data/sky/perez1993_sky_luminance_coefficients.csv):
//   x = x1 + x2 Z + Δ (x3 + x4 Z) for each x, except in bin 1: c = exp((Δ (c1 + c2 Z))^c3) − c4 and
//   d = −exp(Δ (d1 + d2 Z)) + d3 + Δ d4, Z the sun's zenith angle in radians;
//   ε = ((D + I)/D + κ Z³)/(1 + κ Z³), κ = 1.041;  Δ = m D / I₀,
// D the diffuse horizontal and I the direct normal irradiance, m the relative air mass (Kasten & Young
// 1989) and I₀ the extraterrestrial normal irradiance. The distribution is scaled so that its integral
// over the sky is the diffuse horizontal illuminance (CieSky, with the Perez form). docs/daylight.md.
#include "core/sky.h"

namespace vitrail {

struct PerezParameters {
  int bin = 1;             ///< clearness bin 1 (overcast) .. 8 (clear)
  double epsilon = 1;      ///< sky clearness ε after the limits below
  double delta = 0.01;     ///< sky brightness Δ after the limits below
  double a = 0, b = 0, c = 0, d = 0, e = 0;
};

/// The parameters for the sun at `sun_zenith_deg` (clamped to [0, 90]) and the hour's irradiances, W/m².
/// As in Radiance's gendaylit/gendaymtx: ε limited to [1, 11.9], Δ to [0.01, 0.6], and Δ ≥ 0.2 for
/// 1.065 < ε < 2.8 (the model's limits in the lower range of brightness). InputError unless
/// D > 0, I ≥ 0, I₀ > 0 and all are finite.
PerezParameters perez_parameters(double sun_zenith_deg, double diffuse_horizontal_w_m2, double direct_normal_w_m2,
                                 double extraterrestrial_normal_w_m2);

/// The sky type carrying these parameters (CieSkyType::perez; type 0).
CieSkyType perez_sky_type(const PerezParameters& p);

/// Normalisation nodes of a Perez sky: its circumsolar peak is sharper than the CIE skies', so the
/// horizontal integral uses more nodes than kSkyNormalisationNodes (error measured in docs/daylight.md).
inline constexpr int kPerezNormalisationNodes = 32;

/// The sky for the sun at `sun` scaled to `diffuse_horizontal_lux`.
CieSky perez_sky(const PerezParameters& p, Enu sun, double diffuse_horizontal_lux);

}  // namespace vitrail
