#pragma once
// Light shafts: single scattering of the sun's beams, coloured by the panes they crossed, in a
// homogeneous medium filling the interior (incense, dust). docs/interior.md "Light shafts".
//
// Along a view ray x(s) = o + s ω (ω unit, from the eye) to a surface at distance D:
//   L = L_surface e^{−σ_t D} + ∫₀ᴰ σ_s p(ω · L̂) E(x(s)) e^{−σ_t s} ds
// with E(x) the beam irradiance at x (normal to the beam, after the glass and every shadow: the
// interior's direct light at x for a surface facing the sun), L̂ the unit vector toward the sun and
// p the Henyey-Greenstein phase function p(μ) = (1 − g²) / (4π (1 + g² − 2 g μ)^{3/2}), 1/sr, with
// μ = ω · L̂ the cosine between the light's travel (−L̂) and the direction toward the eye (−ω).
// Not modelled: the beams' own attenuation between the glass and x (the haze does not dim the
// pools), multiple scattering, and sky light scattered by the haze.
#include <string>

#include "core/interior_light.h"

namespace vitrail {

struct Haze {
  double scattering_per_m = 0;  ///< σ_s, 1/m; 0 = no haze (nothing is computed)
  double absorption_per_m = 0;  ///< σ_a, 1/m
  double g = 0.6;               ///< Henyey-Greenstein asymmetry, (−1, 1); smoke and dust scatter forward
  double extinction_per_m() const { return scattering_per_m + absorption_per_m; }
  bool on() const { return scattering_per_m > 0; }
  /// InputError naming the field: σ_s, σ_a in [0, 1] per metre, g in (−1, 1), all finite.
  void validate() const;
};

/// `--haze S[,G[,A]]`: scattering S and absorption A per metre, asymmetry G (default 0.6, A 0);
/// "0" is no haze. InputError naming the text.
Haze parse_haze(const std::string& text);

/// The Henyey-Greenstein phase function at μ = cos θ, 1/sr (integrates to 1 over the sphere).
double henyey_greenstein(double mu, double g);

/// The closed form for one beam of constant irradiance E (any unit) crossing the view ray over
/// [s0, s1]: σ_s p(μ) E (e^{−σ_t s0} − e^{−σ_t s1}) / σ_t (σ_s p E (s1 − s0) when σ_t = 0).
double inscatter_slab(const Haze& haze, double mu, double irradiance, double s0, double s1);

/// The CPU reference of the in-scattered radiance (XYZ, W m⁻² sr⁻¹) along origin + s·direction, s in
/// [0, distance], by the midpoint rule on `steps` intervals with the point sun (InteriorReference).
Xyz inscatter_reference(const InteriorReference& reference, const InteriorLighting& light, const Haze& haze,
                        glm::dvec3 origin, glm::dvec3 direction, double distance, int steps);

}  // namespace vitrail
