#include "core/sky.h"

#include "core/quadrature.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <numbers>
#include <vector>

#include <GeographicLib/Math.hpp>

#include "core/csv.h"
#include "core/data_path.h"
#include "core/error.h"
#include "core/text.h"

namespace vitrail {

using GeographicLib::Math;

namespace {

constexpr double kPi = std::numbers::pi;


std::vector<CieSkyType> load_standard_skies() {
  const std::string path = data_file("sky/cie_general_sky.csv").string();
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open");
  const std::array<const char*, 9> header = {"type", "gradation_group", "indicatrix_group", "a", "b",
                                             "c", "d", "e", "description"};
  std::vector<CieSkyType> skies;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string where = path + ":" + std::to_string(line_no);
    if (line_no > 1 && trim(line).empty()) continue;
    const std::vector<std::string> f = csv_split_line(line, where);
    if (f.size() != header.size())
      throw InputError(where + ": expected " + std::to_string(header.size()) + " fields, found " +
                       std::to_string(f.size()));
    if (line_no == 1) {
      for (std::size_t i = 0; i < header.size(); ++i)
        if (trim(f[i]) != header[i])
          throw InputError(where + ": header column " + std::to_string(i + 1) + " is '" + f[i] +
                           "', expected '" + header[i] + "'");
      continue;
    }
    const auto integer = [&](std::size_t i, long long lo, long long hi) {
      const auto v = parse_int(f[i]);
      if (!v || *v < lo || *v > hi)
        throw InputError(where + ": " + header[i] + " must be an integer in [" + std::to_string(lo) +
                         ", " + std::to_string(hi) + "], got '" + f[i] + "'");
      return static_cast<int>(*v);
    };
    const auto number = [&](std::size_t i) {
      const auto v = parse_double(f[i]);
      if (!v) throw InputError(where + ": " + header[i] + " is not a number: '" + f[i] + "'");
      return *v;
    };
    CieSkyType s;
    s.type = integer(0, 1, 15);
    if (s.type != static_cast<int>(skies.size()) + 1)
      throw InputError(where + ": type " + std::to_string(s.type) + " out of order (expected " +
                       std::to_string(skies.size() + 1) + ")");
    s.gradation_group = integer(1, 1, 6);
    s.indicatrix_group = integer(2, 1, 6);
    s.a = number(3);
    s.b = number(4);
    s.c = number(5);
    s.d = number(6);
    s.e = number(7);
    s.description = f[8];
    // b < 0 keeps exp(b / cos Z) bounded toward the horizon (φ → 1); every standard sky has it.
    if (!(s.b < 0)) throw InputError(where + ": b must be negative, got " + f[4]);
    skies.push_back(std::move(s));
  }
  if (skies.size() != 15)
    throw InputError(path + ": expected the 15 CIE standard skies, found " + std::to_string(skies.size()));
  return skies;
}

const CieSkyType kTraditionalOvercast{16, 0, 0, 0, 0, 0, 0, 0,
                                      "CIE traditional overcast sky, (1 + 2 sin γ)/3 (Moon & Spencer 1942)"};

double dot(const Enu& p, const Enu& q) { return p.east * q.east + p.north * q.north + p.up * q.up; }
Enu cross(const Enu& p, const Enu& q) {
  return {p.north * q.up - p.up * q.north, p.up * q.east - p.east * q.up, p.east * q.north - p.north * q.east};
}
double norm(const Enu& p) { return std::sqrt(dot(p, p)); }

// φ from cos Z, with φ = 1 exactly at and below the horizon.
double gradation_cos(double cos_z, double a, double b) { return cos_z > 0 ? 1 + a * std::exp(b / cos_z) : 1.0; }

// f from χ (radians) and cos χ (passed separately so that cos²χ keeps the dot product's digits).
double indicatrix_rad(double chi, double cos_chi, double c, double d, double e) {
  return 1 + c * (std::exp(d * chi) - std::exp(d * kPi / 2)) + e * cos_chi * cos_chi;
}

// Angle between two unit vectors, accurate near 0 and π (acos is not).
double angle_between(const Enu& p, const Enu& q) { return std::atan2(norm(cross(p, q)), dot(p, q)); }

// The sun direction of the luminance pattern: unit, elevation clamped at 0. A sun at the nadir has
// no azimuth; north is taken then.
Enu pattern_sun(Enu sun) {
  const double n = norm(sun);
  if (!(n > 0) || !std::isfinite(n)) throw InputError("sun direction must be a finite nonzero vector");
  sun = {sun.east / n, sun.north / n, sun.up / n};
  if (sun.up >= 0) return sun;
  const double h = std::hypot(sun.east, sun.north);
  if (h == 0) return {0, 1, 0};
  return {sun.east / h, sun.north / h, 0};
}

double denominator(const CieSkyType& t, const Enu& sun) {
  if (t.traditional_overcast() || t.perez) return 1;
  const double zs = std::atan2(std::hypot(sun.east, sun.north), sun.up);
  return indicatrix_rad(zs, sun.up, t.c, t.d, t.e) * gradation_cos(1, t.a, t.b);
}

// L/L_z for unit vectors.
double relative_unit(const CieSkyType& t, const Enu& dir, const Enu& sun, double denom) {
  if (dir.up < 0) return 0;
  if (t.traditional_overcast()) return (1 + 2 * dir.up) / 3;
  const double chi = angle_between(dir, sun);
  if (t.perez) {
    // Perez 1993 Eq. 1; cos Z floored at 0.01 as Radiance's gendaymtx does, so that b > 0 stays finite.
    const double cos_chi = dot(dir, sun);
    const double l = (1 + t.a * std::exp(t.b / std::max(dir.up, 0.01))) *
                     (1 + t.c * std::exp(t.d * chi) + t.e * cos_chi * cos_chi);
    return std::isfinite(l) ? std::max(0.0, l) : 0.0;
  }
  return indicatrix_rad(chi, dot(dir, sun), t.c, t.d, t.e) * gradation_cos(dir.up, t.a, t.b) / denom;
}

void validate_nodes(int nodes) {
  if (nodes < 1 || nodes > 1024)
    throw InputError("sky quadrature nodes must be in [1, 1024], got " + std::to_string(nodes));
}

}  // namespace

std::span<const CieSkyType> cie_standard_skies() {
  static const std::vector<CieSkyType> skies = load_standard_skies();
  return skies;
}

const CieSkyType& cie_sky_type(int type) {
  if (type == 16) return kTraditionalOvercast;
  if (type < 1 || type > 16)
    throw InputError("CIE sky type must be 1-15 (ISO 15469) or 16 (traditional overcast), got " +
                     std::to_string(type));
  return cie_standard_skies()[static_cast<std::size_t>(type - 1)];
}

double cie_gradation(double zenith_deg, double a, double b) {
  if (std::isnan(zenith_deg)) throw InputError("zenith angle is not a number");
  if (!(b < 0)) throw InputError("gradation parameter b must be negative, got " + std::to_string(b));
  return zenith_deg >= 90 ? 1.0 : gradation_cos(Math::cosd(zenith_deg), a, b);
}

double cie_indicatrix(double chi_deg, double c, double d, double e) {
  if (std::isnan(chi_deg)) throw InputError("angular distance to the sun is not a number");
  return indicatrix_rad(chi_deg * Math::degree(), Math::cosd(chi_deg), c, d, e);
}

double cie_relative_luminance(const CieSkyType& sky, double zenith_deg, double azimuth_deg,
                              double sun_zenith_deg, double sun_azimuth_deg) {
  if (std::isnan(zenith_deg) || std::isnan(azimuth_deg) || std::isnan(sun_zenith_deg) ||
      std::isnan(sun_azimuth_deg))
    throw InputError("sky luminance: an angle is not a number");
  if (zenith_deg > 90) return 0;
  const Enu sun = enu_from_az_el(sun_azimuth_deg, 90 - std::clamp(sun_zenith_deg, 0.0, 90.0));
  const Enu dir = enu_from_az_el(azimuth_deg, 90 - zenith_deg);
  return relative_unit(sky, dir, sun, denominator(sky, sun));
}

CieSky::CieSky(const CieSkyType& type, Enu sun, double diffuse_horizontal_lux, int normalisation_nodes)
    : type_(type), sun_(pattern_sun(sun)), diffuse_horizontal_lux_(diffuse_horizontal_lux) {
  if (!(std::isfinite(diffuse_horizontal_lux) && diffuse_horizontal_lux >= 0))
    throw InputError("diffuse horizontal illuminance must be finite and >= 0 lux, got " +
                     std::to_string(diffuse_horizontal_lux));
  validate_nodes(normalisation_nodes);
  denominator_ = denominator(type_, sun_);
  VITRAIL_CHECK_OP(denominator_, >, 0);
  horizontal_integral_ = relative_integral({0, 0, 1}, normalisation_nodes);
  VITRAIL_CHECK_OP(horizontal_integral_, >, 0);
  zenith_luminance_ = diffuse_horizontal_lux_ / horizontal_integral_;
}

double CieSky::relative_luminance(Enu direction) const {
  const double n = norm(direction);
  if (!(n > 0) || !std::isfinite(n)) return 0;
  return relative_unit(type_, {direction.east / n, direction.north / n, direction.up / n}, sun_, denominator_);
}

double CieSky::illuminance(Enu normal, int nodes) const {
  return zenith_luminance_ * relative_integral(normal, nodes);
}

double CieSky::illuminance(double tilt_deg, double azimuth_deg, int nodes) const {
  if (!(tilt_deg >= 0 && tilt_deg <= 180)) throw InputError("plane tilt must be in [0, 180] degrees");
  if (!std::isfinite(azimuth_deg)) throw InputError("plane azimuth must be finite");
  return illuminance(enu_from_az_el(azimuth_deg, 90 - tilt_deg), nodes);
}

double CieSky::relative_illuminance(Enu normal, int nodes) const {
  // Independent of D_v (defined even for D_v = 0).
  return relative_integral(normal, nodes) / horizontal_integral_;
}

// The visible sky of a plane with normal n is the lune between two great circles through the
// horizontal axis v = n × up: the horizon and the plane's own. In spherical coordinates about v,
//   d(β, ψ) = cos β v + sin β (cos ψ up + sin ψ w),  w = v × up,  dω = sin β dβ dψ,
// both circles are meridians ψ = const, so the lune is the rectangle β ∈ [0, π] ×
// ψ ∈ [max(−π/2, ψ_n − π/2), min(π/2, ψ_n + π/2)] with n = cos ψ_n up + sin ψ_n w, and
// d · n = sin β cos(ψ − ψ_n). The integrand is smooth on the closed rectangle except for the cusp of
// exp(dχ) at the sun, so the rectangle is cut at the sun's (β, ψ) to put the cusp on panel corners,
// and at the horizon band below; each panel gets an n × n product Gauss-Legendre rule.
double CieSky::relative_integral(Enu normal, int nodes) const {
  validate_nodes(nodes);
  const double nn = norm(normal);
  if (!(nn > 0) || !std::isfinite(nn)) throw InputError("plane normal must be a finite nonzero vector");
  const Enu n{normal.east / nn, normal.north / nn, normal.up / nn};
  const Enu up{0, 0, 1};
  Enu v = cross(n, up);
  const double vn = norm(v);
  if (vn < 1e-12) {
    if (n.up < 0) return 0;  // facing straight down: sees no sky
    v = {1, 0, 0};
  } else {
    v = {v.east / vn, v.north / vn, v.up / vn};
  }
  const Enu w = cross(v, up);
  const double psi_n = std::atan2(dot(n, w), dot(n, up));
  const double psi_lo = std::max(-kPi / 2, psi_n - kPi / 2);
  const double psi_hi = std::min(kPi / 2, psi_n + kPi / 2);
  if (!(psi_hi > psi_lo)) return 0;

  std::vector<double> beta_cuts{0, kPi}, psi_cuts{psi_lo, psi_hi};
  const bool cusp = !type_.traditional_overcast() && type_.c != 0;
  if (cusp) {
    const double psi_s = std::atan2(dot(sun_, w), dot(sun_, up));
    const double beta_s = angle_between(sun_, v);
    // β is cut at the sun even when the sun lies on or beyond the lune's edge: the cusp (or its
    // nearest point) then sits on a panel edge instead of inside a panel.
    if (psi_s > psi_lo && psi_s < psi_hi) psi_cuts.push_back(psi_s);
    if (beta_s > 0 && beta_s < kPi) beta_cuts.insert(beta_cuts.begin() + 1, beta_s);
  }
  // The gradation 1 + a exp(b / cos Z) climbs steeply within cos Z ≲ |b| of the horizon (turbid
  // skies, b = −0.15); a cut at cos ψ = |b| gives that band its own panel.
  if (!type_.traditional_overcast() && type_.a != 0) {
    const double band = std::acos(std::clamp(-type_.b, 0.1, 0.7));
    for (double c : {-band, band})
      if (c > psi_lo && c < psi_hi) psi_cuts.push_back(c);
    // A Perez sky with b > 0 brightens toward the horizon as exp(b / cos Z) down to the cos Z = 0.01
    // floor: geometric cuts toward the horizon give that sliver panels of its own.
    if (type_.perez && type_.b > 0)
      for (double cz : {0.3, 0.1, 0.03, 0.01, 0.003})
        for (double c : {-std::acos(cz), std::acos(cz)})
          if (c > psi_lo && c < psi_hi) psi_cuts.push_back(c);
  }
  std::sort(psi_cuts.begin(), psi_cuts.end());

  std::vector<double> gx, gw;
  gauss_legendre(nodes, gx, gw);
  double sum = 0;
  for (std::size_t bi = 0; bi + 1 < beta_cuts.size(); ++bi) {
    const double b0 = beta_cuts[bi], bh = 0.5 * (beta_cuts[bi + 1] - b0);
    for (std::size_t pi = 0; pi + 1 < psi_cuts.size(); ++pi) {
      const double p0 = psi_cuts[pi], ph = 0.5 * (psi_cuts[pi + 1] - p0);
      double panel = 0;
      for (std::size_t i = 0; i < gx.size(); ++i) {
        const double beta = b0 + bh * (gx[i] + 1);
        const double sb = std::sin(beta), cb = std::cos(beta);
        double row = 0;
        for (std::size_t j = 0; j < gx.size(); ++j) {
          const double psi = p0 + ph * (gx[j] + 1);
          const double sp = std::sin(psi), cp = std::cos(psi);
          // v and w are horizontal, so d.up = sin β cos ψ.
          const Enu d{cb * v.east + sb * sp * w.east, cb * v.north + sb * sp * w.north, sb * cp};
          const double cos_incidence = sb * std::cos(psi - psi_n);
          row += gw[j] * relative_unit(type_, d, sun_, denominator_) * std::max(0.0, cos_incidence);
        }
        panel += gw[i] * sb * row;
      }
      sum += bh * ph * panel;
    }
  }
  return sum;
}

}  // namespace vitrail
