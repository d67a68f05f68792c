#include "core/daylight.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <string>
#include <string_view>

#include <GeographicLib/Math.hpp>

#include "core/data_path.h"
#include "core/csv.h"
#include "core/error.h"
#include "core/text.h"

namespace vitrail {

using GeographicLib::Math;

namespace {

// A CSV file of numbers with one header row: the columns, in file order. Every row must have the
// header's field count and the first column (wavelength) must strictly increase.
std::vector<std::vector<double>> read_numeric_csv(std::string_view relative,
                                                  const std::vector<std::string_view>& header) {
  const std::string path = data_file(relative).string();
  CsvReader reader = CsvReader::open(path, "data table");
  std::vector<std::vector<double>> columns(header.size());
  std::vector<std::size_t> index;  // file column of each wanted column, looked up by name
  std::vector<std::string> fields;
  std::size_t width = 0;
  while (reader.next(fields)) {
    const std::string where = reader.where();
    if (index.empty()) {
      const CsvHeader names(fields, where);
      for (std::string_view h : header) index.push_back(names.require(h));
      width = names.size();
      continue;
    }
    if (fields.size() != width)
      throw InputError(where + ": expected " + std::to_string(width) + " fields, found " + std::to_string(fields.size()));
    for (std::size_t col = 0; col < header.size(); ++col) {
      const std::string& field = fields[index[col]];
      const std::optional<double> v = parse_double(field);
      if (!v) throw InputError(where + ": column '" + std::string(header[col]) + "': '" + clip_for_message(field) + "' is not a number");
      if (col == 0 && !columns[0].empty() && *v <= columns[0].back())
        throw InputError(where + ": column '" + std::string(header[col]) + "': wavelengths must strictly increase");
      columns[col].push_back(*v);
    }
  }
  if (index.empty()) throw InputError(path + ": empty file");
  if (columns[0].size() < 2) throw InputError(path + ": fewer than two data rows");
  return columns;
}

// Bird & Riordan (1984) Table 1-1 / pvlib's _SPECTRL2_COEFFS: wavelength (µm here), extraterrestrial
// irradiance at 1 AU, and the water-vapour, ozone and mixed-gas absorption coefficients.
struct Spctral2Table {
  std::vector<double> nm, et, aw, ao, au;
};

const Spctral2Table& spctral2_table() {
  static const Spctral2Table table = [] {
    auto c = read_numeric_csv("atmosphere/spctral2_coefficients.csv",
                              {"wavelength", "et_irradiance", "aw", "ao", "au"});
    return Spctral2Table{std::move(c[0]), std::move(c[1]), std::move(c[2]), std::move(c[3]),
                         std::move(c[4])};
  }();
  return table;
}

[[noreturn]] void bad_parameter(const std::string& name, const std::string& rule, double value) {
  throw InputError(name + " must be " + rule + ", got " + std::to_string(value));
}

void validate_zenith(double zenith_deg) {
  if (!(zenith_deg >= 0 && zenith_deg <= 180)) bad_parameter("solar zenith (deg)", "in [0, 180]", zenith_deg);
}

void validate_distance(double au) {
  if (!(std::isfinite(au) && au > 0)) bad_parameter("Earth-sun distance (AU)", "finite and > 0", au);
}

void validate(const Atmosphere& a) {
  if (!(std::isfinite(a.pressure_mbar) && a.pressure_mbar > 0))
    bad_parameter("atmosphere pressure_mbar", "finite and > 0", a.pressure_mbar);
  if (!(std::isfinite(a.ozone_atm_cm) && a.ozone_atm_cm >= 0))
    bad_parameter("atmosphere ozone_atm_cm", "finite and >= 0", a.ozone_atm_cm);
  if (!(std::isfinite(a.precipitable_water_cm) && a.precipitable_water_cm >= 0))
    bad_parameter("atmosphere precipitable_water_cm", "finite and >= 0", a.precipitable_water_cm);
  if (!(std::isfinite(a.aerosol_turbidity_500nm) && a.aerosol_turbidity_500nm >= 0))
    bad_parameter("atmosphere aerosol_turbidity_500nm", "finite and >= 0", a.aerosol_turbidity_500nm);
  if (!(std::isfinite(a.angstrom_alpha) && std::abs(a.angstrom_alpha) <= 10))
    bad_parameter("atmosphere angstrom_alpha", "in [-10, 10]", a.angstrom_alpha);
}

void validate(const DiffuseParameters& d) {
  if (!(d.single_scattering_albedo_400nm >= 0 && d.single_scattering_albedo_400nm <= 1))
    bad_parameter("single_scattering_albedo_400nm", "in [0, 1]", d.single_scattering_albedo_400nm);
  if (!(std::isfinite(d.albedo_wavelength_factor) && d.albedo_wavelength_factor >= 0))
    bad_parameter("albedo_wavelength_factor", "finite and >= 0", d.albedo_wavelength_factor);
  if (!(d.asymmetry > -1 && d.asymmetry < 1)) bad_parameter("aerosol asymmetry", "in (-1, 1)", d.asymmetry);
  if (!(d.ground_albedo >= 0 && d.ground_albedo <= 1))
    bad_parameter("ground_albedo", "in [0, 1]", d.ground_albedo);
}

// Reference pressure of the Rayleigh and mixed-gas air mass M′ = M p / p0 (Bird & Riordan Eq. 2-5
// write 1013 mb; the standard atmosphere's 1013.25 makes the default pressure give M′ = M).
constexpr double kReferencePressureMbar = 1013.25;

// The spectral transmittances of Bird & Riordan §2 at one wavelength, for air mass `m` (relative),
// `m_pressure` (= m p/p0) and ozone air mass `m_ozone`.
struct Transmittance {
  double rayleigh, aerosol, water, ozone, mixed;
  double aerosol_scattering, aerosol_absorption;  // Eqs. 3-9, 3-10 (split of `aerosol`)
};

Transmittance transmittance(const Spctral2Table& t, std::size_t i, double m, double m_pressure,
                            double m_ozone, const Atmosphere& a, double omega) {
  const double um = t.nm[i] / 1000;
  const double um2 = um * um;
  Transmittance r{};
  // Eq. 2-4 (report text and appendix: 1.335; spectrl2_2.c writes 1.3366).
  r.rayleigh = std::exp(-m_pressure / (um2 * um2 * (115.6406 - 1.335 / um2)));
  // Eq. 2-7 with one Ångström exponent through the 500 nm turbidity (docs/daylight.md).
  const double tau_a = a.aerosol_turbidity_500nm * std::pow(um / 0.5, -a.angstrom_alpha);
  r.aerosol = std::exp(-tau_a * m);
  r.aerosol_scattering = std::exp(-omega * tau_a * m);
  r.aerosol_absorption = std::exp(-(1 - omega) * tau_a * m);
  const double awm = t.aw[i] * a.precipitable_water_cm * m;  // Eq. 2-8
  r.water = std::exp(-0.2385 * awm / std::pow(1 + 20.07 * awm, 0.45));
  r.ozone = std::exp(-t.ao[i] * a.ozone_atm_cm * m_ozone);  // Eq. 2-9
  const double aum = t.au[i] * m_pressure;                   // Eq. 2-11 (report: 118.93)
  r.mixed = std::exp(-1.41 * aum / std::pow(1 + 118.93 * aum, 0.45));
  return r;
}

// Eq. 2-10: ozone air mass for an ozone layer peaking at 22 km on an Earth of radius 6370 km.
double ozone_air_mass(double cos_z) {
  constexpr double h = 22.0 / 6370.0;
  return (1 + h) / std::sqrt(cos_z * cos_z + 2 * h);
}

// Eq. 3-16.
double single_scattering_albedo(double nm, const DiffuseParameters& d) {
  const double l = std::log(nm / 400);
  return d.single_scattering_albedo_400nm * std::exp(-d.albedo_wavelength_factor * l * l);
}

SampledSpectrum zero_spectrum(const Spctral2Table& t) {
  return SampledSpectrum{t.nm, std::vector<double>(t.nm.size(), 0.0)};
}

}  // namespace

double SampledSpectrum::at(double nm) const {
  VITRAIL_CHECK_OP(wavelength_nm.size(), ==, value.size());
  if (wavelength_nm.empty() || !(nm >= wavelength_nm.front() && nm <= wavelength_nm.back())) return 0;
  const auto hi = std::upper_bound(wavelength_nm.begin(), wavelength_nm.end(), nm);
  if (hi == wavelength_nm.end()) return value.back();
  const auto j = static_cast<std::size_t>(hi - wavelength_nm.begin());
  const double x0 = wavelength_nm[j - 1], x1 = wavelength_nm[j];
  const double w = (nm - x0) / (x1 - x0);
  return value[j - 1] + w * (value[j] - value[j - 1]);
}

double integrate_trapezoid(const SampledSpectrum& s, double lo_nm, double hi_nm) {
  VITRAIL_CHECK_OP(s.wavelength_nm.size(), ==, s.value.size());
  VITRAIL_CHECK(!std::isnan(lo_nm) && !std::isnan(hi_nm));
  double sum = 0;
  for (std::size_t i = 1; i < s.wavelength_nm.size(); ++i) {
    const double a = std::max(lo_nm, s.wavelength_nm[i - 1]);
    const double b = std::min(hi_nm, s.wavelength_nm[i]);
    if (b > a) sum += (b - a) * 0.5 * (s.at(a) + s.at(b));
  }
  return sum;
}

double air_mass_kasten_young(double zenith_deg) {
  validate_zenith(zenith_deg);
  if (zenith_deg > 90) return std::numeric_limits<double>::infinity();
  // Kasten & Young (1989), Appl. Opt. 28, 4735, Eq. 3; cosd(90) is exactly 0, so m(90°) = 37.92.
  return 1 / (Math::cosd(zenith_deg) + 0.50572 * std::pow(96.07995 - zenith_deg, -1.6364));
}

SampledSpectrum extraterrestrial_spectrum(double earth_sun_distance_au) {
  validate_distance(earth_sun_distance_au);
  const Spctral2Table& t = spctral2_table();
  SampledSpectrum s{t.nm, t.et};
  const double scale = 1 / (earth_sun_distance_au * earth_sun_distance_au);
  for (double& v : s.value) v *= scale;
  return s;
}

SampledSpectrum ozone_absorption_coefficients() {
  const Spctral2Table& t = spctral2_table();
  return SampledSpectrum{t.nm, t.ao};
}

SampledSpectrum direct_normal_spectrum(double zenith_deg, double earth_sun_distance_au,
                                       const Atmosphere& atmosphere) {
  validate_zenith(zenith_deg);
  validate(atmosphere);
  SampledSpectrum s = extraterrestrial_spectrum(earth_sun_distance_au);
  const Spctral2Table& t = spctral2_table();
  if (zenith_deg >= 90) return zero_spectrum(t);
  const double m = air_mass_kasten_young(zenith_deg);
  const double mp = m * atmosphere.pressure_mbar / kReferencePressureMbar;
  const double mo = ozone_air_mass(Math::cosd(zenith_deg));
  for (std::size_t i = 0; i < t.nm.size(); ++i) {
    const Transmittance tr = transmittance(t, i, m, mp, mo, atmosphere, 0);
    s.value[i] *= tr.rayleigh * tr.aerosol * tr.water * tr.ozone * tr.mixed;  // Eq. 2-1
  }
  return s;
}

SampledSpectrum diffuse_horizontal_spectrum(double zenith_deg, double earth_sun_distance_au,
                                            const Atmosphere& atmosphere, const DiffuseParameters& diffuse) {
  validate_zenith(zenith_deg);
  validate(atmosphere);
  validate(diffuse);
  SampledSpectrum s = extraterrestrial_spectrum(earth_sun_distance_au);
  const Spctral2Table& t = spctral2_table();
  if (zenith_deg >= 90) return zero_spectrum(t);
  const double cos_z = Math::cosd(zenith_deg);
  const double m = air_mass_kasten_young(zenith_deg);
  const double pressure_ratio = atmosphere.pressure_mbar / kReferencePressureMbar;
  const double mo = ozone_air_mass(cos_z);
  // Primed quantities: the transmittances at air mass 1.8 that set the sky reflectivity (Eq. 3-8).
  // T_o′ does not enter it, so the ozone air mass passed for them is immaterial.
  constexpr double kPrimeAirMass = 1.8;
  // Aerosol forward-scattering fraction, Eqs. 3-11 to 3-15.
  const double alg = std::log(1 - diffuse.asymmetry);
  const double afs = alg * (1.459 + alg * (0.1595 + alg * 0.4129));
  const double bfs = alg * (0.0783 + alg * (-0.3824 - alg * 0.5874));
  const double fs = 1 - 0.5 * std::exp((afs + bfs * cos_z) * cos_z);
  const double fs_prime = 1 - 0.5 * std::exp((afs + bfs / kPrimeAirMass) / kPrimeAirMass);
  for (std::size_t i = 0; i < t.nm.size(); ++i) {
    const double omega = single_scattering_albedo(t.nm[i], diffuse);
    const Transmittance tr = transmittance(t, i, m, m * pressure_ratio, mo, atmosphere, omega);
    const Transmittance tp = transmittance(t, i, kPrimeAirMass, kPrimeAirMass * pressure_ratio,
                                           mo, atmosphere, omega);
    const double h0 = s.value[i];
    const double direct = h0 * tr.rayleigh * tr.aerosol * tr.water * tr.ozone * tr.mixed;
    const double common = h0 * cos_z * tr.ozone * tr.mixed * tr.water * tr.aerosol_absorption;
    const double rayleigh = common * (1 - std::pow(tr.rayleigh, 0.95)) * 0.5;                     // Eq. 3-5
    const double aerosol = common * std::pow(tr.rayleigh, 1.5) * (1 - tr.aerosol_scattering) * fs;  // Eq. 3-6
    // Eq. 3-8 with T_u′ as the first factor (the report's appendix code and spectrl2_2.c; its
    // text has T_o′).
    const double sky_reflectivity =
        tp.mixed * tp.water * tp.aerosol_absorption *
        (0.5 * (1 - tp.rayleigh) + (1 - fs_prime) * tp.rayleigh * (1 - tp.aerosol_scattering));
    const double rr = sky_reflectivity * diffuse.ground_albedo;  // < 1: sky_reflectivity < 1, albedo <= 1
    const double ground = (direct * cos_z + rayleigh + aerosol) * rr / (1 - rr);  // Eq. 3-7
    // Eq. 3-17: C_s on the sum (appendix code; the text applies it to the first two terms twice).
    const double um = t.nm[i] / 1000;
    const double cs = um <= 0.45 ? std::pow(um + 0.55, 1.8) : 1.0;
    s.value[i] = (rayleigh + aerosol + ground) * cs;  // Eq. 3-1
  }
  return s;
}

const AstmG173& astm_g173() {
  static const AstmG173 data = [] {
    auto c = read_numeric_csv("atmosphere/astm_g173.csv",
                              {"wavelength", "extraterrestrial", "global_tilt", "direct_circumsolar"});
    return AstmG173{SampledSpectrum{c[0], std::move(c[1])}, SampledSpectrum{c[0], std::move(c[2])},
                    SampledSpectrum{c[0], std::move(c[3])}};
  }();
  return data;
}

}  // namespace vitrail
