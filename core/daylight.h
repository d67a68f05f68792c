#pragma once
// Daylight spectra: the direct solar beam through a clear atmosphere (Bird & Riordan SPCTRAL2) with
// the Kasten & Young (1989) relative air mass. The CIE general sky is in sky.h.
//
// Units: wavelength nm; spectral irradiance W m⁻² nm⁻¹; angles degrees.
#include <vector>

namespace vitrail {

/// A spectrum sampled at increasing wavelengths; linear interpolation between samples, zero outside.
struct SampledSpectrum {
  std::vector<double> wavelength_nm;
  std::vector<double> value;
  double at(double nm) const;
};

/// Clear-sky atmosphere for SPCTRAL2; the defaults are documented in docs/daylight.md.
struct Atmosphere {
  double pressure_mbar = 1013.25;
  double ozone_atm_cm = 0.34;
  double precipitable_water_cm = 1.42;
  double aerosol_turbidity_500nm = 0.084;  ///< aerosol optical depth at 500 nm
  double angstrom_alpha = 1.14;            ///< Ångström exponent
};

/// Kasten & Young (1989) relative optical air mass at an apparent zenith angle in degrees.
/// Finite for every zenith in [0, 90]; +infinity below the horizon (zenith > 90).
double air_mass_kasten_young(double zenith_deg);

/// SPCTRAL2 direct-normal spectral irradiance on the 122 SPCTRAL2 wavelengths (300-4000 nm),
/// for the sun at `zenith_deg` and an Earth-sun distance in AU. Zero at and below the horizon.
SampledSpectrum direct_normal_spectrum(double zenith_deg, double earth_sun_distance_au,
                                       const Atmosphere& atmosphere = {});

/// The SPCTRAL2 extraterrestrial spectrum (Bird & Riordan 1984, Table 1-1; 122 wavelengths,
/// 300-4000 nm) at an Earth-sun distance in AU: the mean-distance values times 1/R².
SampledSpectrum extraterrestrial_spectrum(double earth_sun_distance_au);

/// SPCTRAL2's ozone absorption coefficients a_o(λ) (1/atm-cm) on its 122 wavelengths: the Chappuis
/// band (500-700 nm) that keeps the twilight sky blue (twilight.h).
SampledSpectrum ozone_absorption_coefficients();

/// Aerosol and ground parameters of SPCTRAL2's diffuse (sky) irradiance, Bird & Riordan 1984 §3.
/// The defaults are the report's rural aerosol model and a grass-like ground (docs/daylight.md).
struct DiffuseParameters {
  double single_scattering_albedo_400nm = 0.945;  ///< ω(0.4 µm), Eq. 3-16
  double albedo_wavelength_factor = 0.095;        ///< ω′: ω(λ) = ω(0.4) exp(−ω′ ln²(λ/0.4)), Eq. 3-16
  double asymmetry = 0.65;                        ///< aerosol asymmetry factor ⟨cos θ⟩, Eq. 3-14
  double ground_albedo = 0.2;                     ///< wavelength-independent ground reflectance, Eq. 3-7
};

/// SPCTRAL2 diffuse (sky) spectral irradiance on a horizontal plane on the 122 SPCTRAL2 wavelengths:
/// Rayleigh and aerosol scattering plus the ground-sky multiple reflection term, with the
/// short-wave correction C_s (Eqs. 3-1 to 3-17, as in the report's appendix code). Zero at and
/// below the horizon. The sky's spectral shape; its angular distribution is the CIE sky (sky.h).
SampledSpectrum diffuse_horizontal_spectrum(double zenith_deg, double earth_sun_distance_au,
                                            const Atmosphere& atmosphere = {},
                                            const DiffuseParameters& diffuse = {});

/// The ASTM G173-03 reference spectra (data/atmosphere/astm_g173.csv, 2002 wavelengths, 280-4000 nm),
/// in W m⁻² nm⁻¹; loaded once.
struct AstmG173 {
  SampledSpectrum extraterrestrial;
  SampledSpectrum global_tilt;         ///< hemispherical on a sun-facing plane tilted 37°, AM1.5
  SampledSpectrum direct_circumsolar;  ///< direct normal including the circumsolar disk, AM1.5
};
const AstmG173& astm_g173();

/// Trapezoidal integral of `s` over [lo_nm, hi_nm] on its own samples (the ends of the range are
/// linearly interpolated when they fall between samples); 0 for an empty overlap.
double integrate_trapezoid(const SampledSpectrum& s, double lo_nm, double hi_nm);

}  // namespace vitrail
