#pragma once
// Twilight: the light of the sky while the sun is between the horizon and 18° below it, when there is
// no direct beam but the upper atmosphere is still sunlit. docs/daylight.md "Twilight".
//
// Illuminance: Janiczek & DeYoung (1987), "Computer programs for sun and moon illuminance with
// contingent tables and diagrams", U.S. Naval Observatory Circular 171: the total horizontal
// illuminance of a clear sky as log10 E = L0 + L1 x + L2 x² + L3 x³, x = h / 90°, with one set of
// coefficients per band of the sun's elevation h. Below the horizon it is all sky light. The moon,
// starlight, airglow and city light are not modelled: the sky is black below −18°.
// Colour: see twilight_sky_spectrum().
#include "core/daylight.h"

namespace vitrail {

/// Astronomical night: the sun this far below the horizon (degrees) or lower gives no sky light.
inline constexpr double kAstronomicalNightDeg = -18.0;

/// Janiczek & DeYoung (1987) clear-sky horizontal illuminance from sun and sky, lux, for the sun at
/// an elevation in degrees (refracted): 0 below −18°. 759 lux at 0°, 3.4 lux at −6°, 0.0081 at −12°.
/// Continuous across every band edge to 1e-3 in log10 E (the published fit's own mismatch).
double janiczek_horizontal_lux(double elevation_deg);

/// The sky's horizontal illuminance (lux) during twilight: janiczek_horizontal_lux for an elevation
/// in [−18°, 0°]; 0 below −18°. Above the horizon it is held at its 0° value (the floor that
/// daylight_diffuse_lux joins); NaN throws InputError.
double twilight_diffuse_lux(double elevation_deg);

/// The relative spectral shape of the twilight sky (any scale) on SPCTRAL2's wavelengths: sunlight
/// scattered by air (Rayleigh, λ⁻⁴) after a grazing path through the ozone layer,
///   S(λ) = H₀(λ) λ⁻⁴ exp(−a_o(λ) O₃ M_tw),  M_tw = 2 M_o(90°) ≈ 24,
/// M_o the SPCTRAL2 ozone air mass (Eq. 2-10). The Chappuis band then removes orange and yellow and
/// the sky is blue at the zenith through the whole of twilight (Hulburt 1953, J. Opt. Soc. Am. 43,
/// 113: ozone, not Rayleigh scattering alone, makes the twilight zenith blue). One shape for every
/// depression: the reddening near the horizon toward the sun is not modelled.
SampledSpectrum twilight_sky_spectrum(const Atmosphere& atmosphere = {});

}  // namespace vitrail
