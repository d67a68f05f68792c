#include "core/spa.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <GeographicLib/Math.hpp>

#include "core/angles.h"  // safe_asin_deg, safe_acos_deg: tolerate rounding past ±1, assert beyond it
#include "core/fast_trig.h"

namespace vitrail::spa {

namespace {

using GeographicLib::Math;
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kRad = 180.0 / std::numbers::pi;

double limit_180(double deg) {  // [-180, 180), as A.2.11
  deg = limit_degrees(deg);
  return deg >= 180.0 ? deg - 360.0 : deg;
}
double limit_zero_one(double v) { return v - std::floor(v); }

// A periodic-term table transposed into columns, so the series loop vectorises.
template <std::size_t N>
struct Columns {
  std::array<double, N> a{}, b{}, c{};
  constexpr explicit Columns(const std::array<spa_tables::PeriodicTerm, N>& rows) {
    for (std::size_t i = 0; i < N; ++i) a[i] = rows[i].a, b[i] = rows[i].b, c[i] = rows[i].c;
  }
};

// Equation 9-10: Σ A cos(B + C·JME).
// The terms are evaluated in one loop (vectorised) and summed in a second one in table order:
// a strict-IEEE reduction cannot be vectorised, and summing in order keeps the result exact to
// the table's own rounding.
template <std::size_t N>
double sum_terms(const Columns<N>& t, double jme) {
  std::array<double, N> term;
  for (std::size_t i = 0; i < N; ++i) term[i] = t.a[i] * fast_trig::cos(t.b[i] + t.c[i] * jme);
  double sum = 0;
  for (std::size_t i = 0; i < N; ++i) sum += term[i];
  return sum;
}

struct NutationColumns {
  std::array<double, 63> y[5]{}, a{}, b{}, c{}, d{};
  constexpr NutationColumns() {
    for (std::size_t i = 0; i < 63; ++i) {
      const auto& t = spa_tables::kNutation[i];
      for (int j = 0; j < 5; ++j) y[j][i] = t.y[j];
      a[i] = t.a, b[i] = t.b, c[i] = t.c, d[i] = t.d;
    }
  }
};

constexpr Columns kL0{spa_tables::kL0};
constexpr Columns kL1{spa_tables::kL1};
constexpr Columns kL2{spa_tables::kL2};
constexpr Columns kL3{spa_tables::kL3};
constexpr Columns kL4{spa_tables::kL4};
constexpr Columns kL5{spa_tables::kL5};
constexpr Columns kB0{spa_tables::kB0};
constexpr Columns kB1{spa_tables::kB1};
constexpr Columns kR0{spa_tables::kR0};
constexpr Columns kR1{spa_tables::kR1};
constexpr Columns kR2{spa_tables::kR2};
constexpr Columns kR3{spa_tables::kR3};
constexpr Columns kR4{spa_tables::kR4};
constexpr NutationColumns kNutation{};

double polynomial(const double* terms, int n, double jme) {  // eq. 11 (Horner)
  double v = 0;
  for (int i = n - 1; i >= 0; --i) v = v * jme + terms[i];
  return v;
}

}  // namespace

double limit_degrees(double deg) {
  // floor instead of fmod: fmod is exact but several times slower, and the rounding of the
  // product (≤ 1 ulp of |deg|, 1e-13° for |deg| ~ 1e3) is far below SPA's 1e-4°.
  const double d = deg - 360.0 * std::floor(deg * (1.0 / 360.0));
  return d >= 360.0 ? d - 360.0 : (d < 0.0 ? d + 360.0 : d);
}

Site prepare(Site s) {
  Math::sincosd(s.latitude, s.sin_lat, s.cos_lat);
  // 3.12.2-3.12.4: geocentric position of the observer, with the report's flattening constant.
  // atan2 form of u = atan(0.99664719 tan φ), finite at the poles.
  const double u = std::atan2(0.99664719 * s.sin_lat, s.cos_lat);
  const double h = s.elevation / 6378140.0;
  s.x = std::cos(u) + h * s.cos_lat;
  s.y = 0.99664719 * std::sin(u) + h * s.sin_lat;
  return s;
}

Geocentric geocentric(double jd, double delta_t_s) {
  Geocentric g;
  // 3.1 Julian day, century, millennium.
  g.jd = jd;
  g.jde = jd + delta_t_s / 86400.0;
  g.jc = (jd - 2451545.0) / 36525.0;
  g.jce = (g.jde - 2451545.0) / 36525.0;
  g.jme = g.jce / 10.0;
  const double jme = g.jme;

  // 3.2 Earth heliocentric longitude, latitude, radius vector (Table A4.2).
  g.L_terms[0] = sum_terms(kL0, jme);
  g.L_terms[1] = sum_terms(kL1, jme);
  g.L_terms[2] = sum_terms(kL2, jme);
  g.L_terms[3] = sum_terms(kL3, jme);
  g.L_terms[4] = sum_terms(kL4, jme);
  g.L_terms[5] = sum_terms(kL5, jme);
  g.B_terms[0] = sum_terms(kB0, jme);
  g.B_terms[1] = sum_terms(kB1, jme);
  g.R_terms[0] = sum_terms(kR0, jme);
  g.R_terms[1] = sum_terms(kR1, jme);
  g.R_terms[2] = sum_terms(kR2, jme);
  g.R_terms[3] = sum_terms(kR3, jme);
  g.R_terms[4] = sum_terms(kR4, jme);
  g.L = limit_degrees(polynomial(g.L_terms, 6, jme) / 1e8 * kRad);
  g.B = polynomial(g.B_terms, 2, jme) / 1e8 * kRad;
  g.R = polynomial(g.R_terms, 5, jme) / 1e8;

  // 3.3 Geocentric longitude and latitude.
  g.theta = limit_degrees(g.L + 180.0);
  g.beta = -g.B;

  // 3.4 Nutation in longitude and obliquity (Table A4.3).
  const double jce = g.jce, jce2 = jce * jce, jce3 = jce2 * jce;
  g.x[0] = 297.85036 + 445267.111480 * jce - 0.0019142 * jce2 + jce3 / 189474.0;
  g.x[1] = 357.52772 + 35999.050340 * jce - 0.0001603 * jce2 - jce3 / 300000.0;
  g.x[2] = 134.96298 + 477198.867398 * jce + 0.0086972 * jce2 + jce3 / 56250.0;
  g.x[3] = 93.27191 + 483202.017538 * jce - 0.0036825 * jce2 + jce3 / 327270.0;
  g.x[4] = 125.04452 - 1934.136261 * jce + 0.0020708 * jce2 + jce3 / 450000.0;
  double xr[5];
  for (int j = 0; j < 5; ++j) xr[j] = limit_degrees(g.x[j]) * kDeg;
  const NutationColumns& n = kNutation;
  std::array<double, 63> psi_terms, eps_terms;
  for (std::size_t i = 0; i < 63; ++i) {
    const double arg = xr[0] * n.y[0][i] + xr[1] * n.y[1][i] + xr[2] * n.y[2][i] + xr[3] * n.y[3][i] + xr[4] * n.y[4][i];
    double s, c;
    fast_trig::sincos(arg, s, c);
    psi_terms[i] = (n.a[i] + n.b[i] * jce) * s;
    eps_terms[i] = (n.c[i] + n.d[i] * jce) * c;
  }
  double sum_psi = 0, sum_eps = 0;
  for (std::size_t i = 0; i < 63; ++i) sum_psi += psi_terms[i], sum_eps += eps_terms[i];
  g.del_psi = sum_psi / 36000000.0;
  g.del_epsilon = sum_eps / 36000000.0;

  // 3.5 True obliquity of the ecliptic; eq. 24 in arc seconds with U = JME/10.
  const double u = jme / 10.0;
  g.epsilon0 =
      84381.448 +
      u * (-4680.93 + u * (-1.55 + u * (1999.25 + u * (-51.38 + u * (-249.67 + u * (-39.05 + u * (7.12 + u * (27.87 + u * (5.79 + u * 2.45)))))))));
  g.epsilon = g.epsilon0 / 3600.0 + g.del_epsilon;

  // 3.6-3.7 Aberration and apparent sun longitude.
  g.del_tau = -20.4898 / (3600.0 * g.R);
  g.lambda = g.theta + g.del_psi + g.del_tau;

  // 3.8 Apparent sidereal time at Greenwich.
  g.nu0 = limit_degrees(280.46061837 + 360.98564736629 * (jd - 2451545.0) + 0.000387933 * g.jc * g.jc -
                        g.jc * g.jc * g.jc / 38710000.0);
  double sin_eps, cos_eps, sin_lambda, cos_lambda, sin_beta, cos_beta;
  Math::sincosd(g.epsilon, sin_eps, cos_eps);
  Math::sincosd(g.lambda, sin_lambda, cos_lambda);
  Math::sincosd(g.beta, sin_beta, cos_beta);
  g.nu = g.nu0 + g.del_psi * cos_eps;

  // 3.9-3.10 Geocentric right ascension and declination.
  g.alpha = limit_degrees(std::atan2(sin_lambda * cos_eps - (sin_beta / cos_beta) * sin_eps, cos_lambda) * kRad);
  g.delta = safe_asin_deg(sin_beta * cos_eps + cos_beta * sin_eps * sin_lambda);
  return g;
}

double refraction(double e0, const Site& site) {
  if (e0 < -(0.26667 + site.atmos_refract)) return 0.0;  // the elevation jumps by ≈0.5° there
  return (site.pressure / 1010.0) * (283.0 / (273.0 + site.temperature)) * 1.02 /
         (60.0 * std::tan((e0 + 10.3 / (e0 + 5.11)) * kDeg));
}

Topocentric topocentric(double alpha, double delta, double nu, double R, const Site& site, const Surface* surface) {
  Topocentric t;
  // 3.11 Observer local hour angle.
  t.H = limit_degrees(nu + site.longitude - alpha);
  // 3.12 Topocentric right ascension and declination. Angles here are small multiples of 360°,
  // so radians and fast_trig lose nothing against Math::sincosd.
  t.xi = 8.794 / (3600.0 * R);
  double sin_xi, cos_xi, sin_H, cos_H, sin_delta, cos_delta;
  fast_trig::sincos(t.xi * kDeg, sin_xi, cos_xi);
  fast_trig::sincos(t.H * kDeg, sin_H, cos_H);
  fast_trig::sincos(delta * kDeg, sin_delta, cos_delta);
  const double denom = cos_delta - site.x * sin_xi * cos_H;
  const double del_alpha_rad = std::atan2(-site.x * sin_xi * sin_H, denom);
  t.del_alpha = del_alpha_rad * kRad;
  t.alpha_prime = alpha + t.del_alpha;
  double sin_da, cos_da;
  fast_trig::sincos(del_alpha_rad, sin_da, cos_da);
  const double delta_prime_rad = std::atan2((sin_delta - site.y * sin_xi) * cos_da, denom);
  t.delta_prime = delta_prime_rad * kRad;
  // 3.13 Topocentric local hour angle.
  t.H_prime = t.H - t.del_alpha;
  // 3.14 Topocentric elevation and zenith.
  double sin_dp, cos_dp, sin_Hp, cos_Hp;
  fast_trig::sincos(delta_prime_rad, sin_dp, cos_dp);
  fast_trig::sincos(t.H_prime * kDeg, sin_Hp, cos_Hp);
  t.e0 = safe_asin_deg(site.sin_lat * sin_dp + site.cos_lat * cos_dp * cos_Hp);
  t.del_e = refraction(t.e0, site);
  t.e = t.e0 + t.del_e;
  t.zenith = 90.0 - t.e;
  // 3.15 Topocentric azimuth (astronomers' westward from south, then eastward from north).
  t.azimuth_astro =
      limit_degrees(std::atan2(sin_Hp, cos_Hp * site.sin_lat - (sin_dp / cos_dp) * site.cos_lat) * kRad);
  t.azimuth = limit_degrees(t.azimuth_astro + 180.0);
  // 3.16 Incidence angle on the surface.
  if (surface) {
    double sin_z, cos_z, sin_w, cos_w;
    Math::sincosd(t.zenith, sin_z, cos_z);
    Math::sincosd(surface->slope, sin_w, cos_w);
    t.incidence =
        safe_acos_deg(cos_z * cos_w + sin_w * sin_z * Math::cosd(t.azimuth_astro - surface->azimuth_rotation));
  }
  return t;
}

double sun_mean_longitude(double jme) {
  return limit_degrees(
      280.4664567 + jme * (360007.6982779 + jme * (0.03032028 + jme * (1.0 / 49931.0 + jme * (-1.0 / 15300.0 + jme * (-1.0 / 2000000.0))))));
}

double equation_of_time(const Geocentric& g) {
  const double M = sun_mean_longitude(g.jme);
  double minutes = 4.0 * (M - 0.0057183 - g.alpha + g.del_psi * std::cos(g.epsilon * kDeg));
  minutes -= 1440.0 * std::trunc(minutes / 1440.0);
  if (minutes > 20.0) minutes -= 1440.0;
  if (minutes < -20.0) minutes += 1440.0;
  return minutes;
}

RiseTransitSet rise_transit_set(const double alpha[3], const double delta[3], double nu, double delta_t_s,
                                const Site& site, int day_offset) {
  RiseTransitSet r;
  const double h0_prime = -(0.26667 + site.atmos_refract);  // A.2: −0.8333° for the default refraction
  // A.2.3 Approximate transit.
  const double m0 = (alpha[1] - site.longitude - nu) / 360.0;
  // A.2.4 Hour angle at the sunrise/sunset altitude.
  double sin_d0, cos_d0;
  Math::sincosd(delta[1], sin_d0, cos_d0);
  const double cos_H0 = (Math::sind(h0_prime) - site.sin_lat * sin_d0) / (site.cos_lat * cos_d0);
  r.cos_h0 = cos_H0;
  r.rises_and_sets = std::abs(cos_H0) <= 1.0;  // false at the poles too (cos φ = 0 gives ±inf)
  const double H0 = r.rises_and_sets ? std::fmod(safe_acos_deg(cos_H0), 180.0) : 0.0;
  // A.2.5-A.2.7.
  double m[3] = {limit_zero_one(m0) + day_offset, limit_zero_one(m0 - H0 / 360.0) + day_offset,
                 limit_zero_one(m0 + H0 / 360.0) + day_offset};
  // A.2.10 interpolation coefficients; differences over ±2 (a wrap of α through 360°) are reduced.
  auto wrap = [](double v) { return std::abs(v) > 2.0 ? limit_zero_one(v) : v; };
  const double a = wrap(alpha[1] - alpha[0]), b = wrap(alpha[2] - alpha[1]), c = b - a;
  const double ap = wrap(delta[1] - delta[0]), bp = wrap(delta[2] - delta[1]), cp = bp - ap;
  double H_prime[3], delta_prime[3], h[3];
  for (int i = 0; i < 3; ++i) {
    const double nu_i = nu + 360.985647 * m[i];        // A.2.8
    const double n_i = m[i] + delta_t_s / 86400.0;      // A.2.9
    const double alpha_i = alpha[1] + n_i * (a + b + c * n_i) / 2.0;
    delta_prime[i] = delta[1] + n_i * (ap + bp + cp * n_i) / 2.0;
    H_prime[i] = limit_180(nu_i + site.longitude - alpha_i);  // A.2.11
    double sin_di, cos_di;
    Math::sincosd(delta_prime[i], sin_di, cos_di);
    h[i] = safe_asin_deg(site.sin_lat * sin_di + site.cos_lat * cos_di * Math::cosd(H_prime[i]));  // A.2.12
  }
  r.h_transit = h[0];
  r.transit = m[0] - H_prime[0] / 360.0;  // A.2.13
  if (r.rises_and_sets) {
    // A.2.14-15: one Newton step from the approximate times.
    r.sunrise = m[1] + (h[1] - h0_prime) / (360.0 * Math::cosd(delta_prime[1]) * site.cos_lat * Math::sind(H_prime[1]));
    r.sunset = m[2] + (h[2] - h0_prime) / (360.0 * Math::cosd(delta_prime[2]) * site.cos_lat * Math::sind(H_prime[2]));
  }
  return r;
}

}  // namespace vitrail::spa
