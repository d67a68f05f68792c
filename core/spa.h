#pragma once
// The NREL Solar Position Algorithm (SPA), written from the report:
// Reda, I. and Andreas, A., "Solar Position Algorithm for Solar Radiation Applications",
// NREL/TP-560-34302, revised January 2008. Section and equation numbers below are the report's.
// Stated uncertainty ±0.0003° for years −2000..6000.
//
// This header exposes the algorithm with its intermediate values (for the Table A5.1 tests and for
// readers following the report); users call solar_position() in solar.h.
// Units: angles in degrees, distance in AU, time in Julian Days and seconds.
#include "core/spa_tables.h"

namespace vitrail::spa {

/// Geocentric apparent quantities of the sun at one instant (sections 3.1-3.9).
struct Geocentric {
  double jd = 0, jde = 0, jc = 0, jce = 0, jme = 0;         // 3.1
  double L_terms[6] = {}, B_terms[2] = {}, R_terms[5] = {};  // L0..L5, B0..B1, R0..R4 (eq. 10)
  double L = 0, B = 0, R = 0;                                // heliocentric, deg, deg, AU (3.2)
  double theta = 0, beta = 0;                                // geocentric longitude, latitude (3.3)
  double x[5] = {};                                          // X0..X4 (3.4.1-3.4.5)
  double del_psi = 0, del_epsilon = 0;                       // nutation (3.4.7-8)
  double epsilon0 = 0, epsilon = 0;                          // obliquity, arcsec and deg (3.5)
  double del_tau = 0, lambda = 0;                            // aberration, apparent longitude (3.6-7)
  double nu0 = 0, nu = 0;                                    // Greenwich sidereal time (3.8)
  double alpha = 0, delta = 0;                               // right ascension, declination (3.9-10)
};

/// The observer-dependent part (sections 3.11-3.16).
struct Topocentric {
  double H = 0;                       // local hour angle (3.11)
  double xi = 0;                      // equatorial horizontal parallax (3.12.1)
  double del_alpha = 0;               // parallax in right ascension (3.12.5)
  double alpha_prime = 0, delta_prime = 0, H_prime = 0;
  double e0 = 0, del_e = 0, e = 0;    // elevation unrefracted, refraction, refracted (3.14)
  double zenith = 0;                  // topocentric zenith angle
  double azimuth_astro = 0;           // westward from south (3.15.1)
  double azimuth = 0;                 // eastward from north (3.15.2)
  double incidence = 0;               // on the surface of the input (3.16)
};

/// An observer prepared once for many instants: the trigonometry of its latitude and its
/// geocentric position (3.12.2-3.12.4).
struct Site {
  double latitude = 0, longitude = 0, elevation = 0;  // deg, deg (east +), m
  double pressure = 1013.25;                          // mbar
  double temperature = 12;                            // °C
  double atmos_refract = 0.5667;                      // refraction at sunrise/sunset, deg
  // Derived by prepare():
  double sin_lat = 0, cos_lat = 1, x = 1, y = 0;
};
Site prepare(Site site);

/// Surface for the incidence angle: slope from the horizontal, and azimuth rotation measured from
/// south, positive toward west (the report's γ).
struct Surface {
  double slope = 0;
  double azimuth_rotation = 0;
};

Geocentric geocentric(double jd_ut1, double delta_t_s);
/// Steps 3.11-3.15 from an apparent geocentric (α, δ, ν, R), and 3.16 when `surface` is given
/// (incidence stays 0 otherwise).
Topocentric topocentric(double alpha, double delta, double nu, double R, const Site& site,
                        const Surface* surface = nullptr);
/// Eq. 42: atmospheric refraction (deg) for an unrefracted elevation e0 (deg), zero once the sun
/// (with its radius) is below the horizon, as the report's reference code does.
double refraction(double e0, const Site& site);
/// The sun's mean longitude M in degrees, [0, 360), of the Julian ephemeris millennium `jme` (A.2).
double sun_mean_longitude(double jme);
/// Equation of time in minutes (A.1) with M = sun_mean_longitude(g.jme), limited to ±20 min.
double equation_of_time(const Geocentric& g);

/// Sunrise, transit and sunset of one UT day by appendix A.2, as fractions of that day from 0 UT
/// (before the A.2.7 limits are undone, a result may lie slightly outside [0, 1)).
struct RiseTransitSet {
  double transit = 0, sunrise = 0, sunset = 0;
  double h_transit = 0;    // sun altitude at transit, deg (A12, i = 0)
  bool rises_and_sets = true;  // false when |cos H0| > 1 (A.2.4): the sun stays up or down all day
  double cos_h0 = 0;           // the argument of A.2.4's arccos (beyond ±1: no rise or set)
};
/// `alpha`, `delta`: apparent right ascension and declination at 0 TT of the days D−1, D, D+1;
/// `nu`: apparent sidereal time at 0 UT of day D; `delta_t_s`: TT − UT1.
/// `day_offset` (−1, 0 or +1) is added to the approximate times after A.2.7 folds them into the
/// day, to find from day D the event that A.2.7 would fold away: a UT day can hold two sunrises
/// near the polar circles (they drift across 0 UT), and the report's procedure returns only one.
RiseTransitSet rise_transit_set(const double alpha[3], const double delta[3], double nu, double delta_t_s,
                                const Site& site, int day_offset = 0);

/// Degrees reduced to [0, 360) as step 3.2.6 (and [0, 1) for fractions with period 1).
double limit_degrees(double deg);

}  // namespace vitrail::spa
