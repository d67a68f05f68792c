#include "core/twilight.h"

#include <array>
#include <cmath>
#include <string>

#include "core/error.h"

namespace vitrail {

namespace {

// Janiczek & DeYoung (1987), USNO Circular 171, the sun's illuminance table: for elevations above
// `lower` (degrees), log10 E(lux) = L0 + L1 x + L2 x² + L3 x³ with x = h / 90°.
struct Band {
  double lower, l0, l1, l2, l3;
};
constexpr std::array<Band, 6> kBands{{
    {20.0, 3.74, 3.97, -4.07, 1.47},
    {5.0, 3.05, 13.28, -45.98, 64.33},
    {-0.8, 2.88, 22.26, -207.64, 1034.30},
    {-5.0, 2.88, 21.81, -258.11, -858.36},
    {-12.0, 2.70, 12.17, -431.69, -1899.83},
    {-18.0, 13.84, 262.72, 1447.42, 2797.93},
}};

}  // namespace

double janiczek_horizontal_lux(double elevation_deg) {
  if (std::isnan(elevation_deg)) throw InputError("sun elevation is not a number");
  if (elevation_deg < kAstronomicalNightDeg) return 0.0;
  const double x = std::min(elevation_deg, 90.0) / 90.0;
  for (const Band& b : kBands)
    if (elevation_deg > b.lower || &b == &kBands.back())
      return std::pow(10.0, b.l0 + x * (b.l1 + x * (b.l2 + x * b.l3)));
  return 0.0;
}

double twilight_diffuse_lux(double elevation_deg) {
  if (std::isnan(elevation_deg)) throw InputError("sun elevation is not a number");
  return janiczek_horizontal_lux(std::min(elevation_deg, 0.0));
}

SampledSpectrum twilight_sky_spectrum(const Atmosphere& atmosphere) {
  SampledSpectrum s = extraterrestrial_spectrum(1.0);
  const SampledSpectrum ao = ozone_absorption_coefficients();
  // Twice the SPCTRAL2 ozone air mass at the horizon (Eq. 2-10, layer at 22 km): in and out of the layer.
  constexpr double h = 22.0 / 6370.0;
  const double m_twilight = 2 * (1 + h) / std::sqrt(2 * h);
  for (std::size_t i = 0; i < s.value.size(); ++i) {
    const double um = s.wavelength_nm[i] / 1000;
    s.value[i] *= std::pow(um / 0.55, -4.0) * std::exp(-ao.value[i] * atmosphere.ozone_atm_cm * m_twilight);
  }
  return s;
}

}  // namespace vitrail
