// SPA against the worked example of the report: Reda & Andreas, NREL/TP-560-34302 (rev. 2008),
// appendix A.5, Table A5.1 (October 17, 2003, 12:30:30 LST, TZ −7, 39.742476 N, 105.1786 W,
// 1830.14 m, 820 mbar, 11 °C, slope 30°, azimuth rotation −10°, ΔT = 67 s).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/civil_time.h"
#include "core/fast_trig.h"
#include "core/solar.h"
#include "core/spa.h"

namespace vitrail {
namespace {

spa::Site example_site() {
  spa::Site s;
  s.latitude = 39.742476;
  s.longitude = -105.1786;
  s.elevation = 1830.14;
  s.pressure = 820;
  s.temperature = 11;
  s.atmos_refract = 0.5667;
  return spa::prepare(s);
}

Observer example_observer() {
  Observer obs;
  obs.latitude_deg = 39.742476;
  obs.longitude_deg = -105.1786;
  obs.elevation_m = 1830.14;
  obs.pressure_mbar = 820;
  obs.temperature_c = 11;
  return obs;
}

double example_jd() { return julian_day(parse_iso8601("2003-10-17T12:30:30-07:00", Zone::utc())); }

TEST(Spa, TableRowCountsMatchTheReport) {
  // Table A4.2 and A4.3 row counts as printed in the report.
  using namespace spa_tables;
  EXPECT_EQ(kL0.size(), 64u);
  EXPECT_EQ(kL1.size(), 34u);
  EXPECT_EQ(kL2.size(), 20u);
  EXPECT_EQ(kL3.size(), 7u);
  EXPECT_EQ(kL4.size(), 3u);
  EXPECT_EQ(kL5.size(), 1u);
  EXPECT_EQ(kB0.size(), 5u);
  EXPECT_EQ(kB1.size(), 2u);
  EXPECT_EQ(kR0.size(), 40u);
  EXPECT_EQ(kR1.size(), 10u);
  EXPECT_EQ(kR2.size(), 6u);
  EXPECT_EQ(kR3.size(), 2u);
  EXPECT_EQ(kR4.size(), 1u);
  EXPECT_EQ(kNutation.size(), 63u);
  // Spot checks of transcription: first and last rows.
  EXPECT_EQ(kL0[0].a, 175347046);
  EXPECT_EQ(kR0[39].c, 10447.39);
  EXPECT_EQ(kNutation[0].a, -171996);
  EXPECT_EQ(kNutation[0].b, -174.2);
  EXPECT_EQ(kNutation[62].y[0], 2);
}

TEST(Spa, FastTrigMatchesLibmOverTheSeriesRange) {
  // The series' arguments reach |B + C·JME| ≈ 6.6e4 rad for years −2000..6000.
  double worst = 0;
  for (double x = -7e4; x < 7e4; x += 0.37) {
    double s, c;
    fast_trig::sincos(x, s, c);
    worst = std::max({worst, std::abs(s - std::sin(x)), std::abs(c - std::cos(x))});
  }
  EXPECT_LT(worst, 4e-16);
  double s, c;
  fast_trig::sincos(0.0, s, c);
  EXPECT_EQ(s, 0.0);
  EXPECT_EQ(c, 1.0);
}

TEST(Spa, JulianDayOfTheExample) {
  EXPECT_NEAR(example_jd(), 2452930.312847, 5e-7);  // Table A5.1: JD
}

TEST(Spa, GeocentricIntermediatesOfTableA51) {
  const spa::Geocentric g = spa::geocentric(example_jd(), 67.0);
  // Table A5.1. Tolerances follow the digits printed there.
  EXPECT_NEAR(g.L_terms[0], 172067561.526586, 2e-4);
  EXPECT_NEAR(g.L_terms[1], 628332010650.051147, 2e-2);
  EXPECT_NEAR(g.L_terms[2], 61368.682493, 2e-6);
  EXPECT_NEAR(g.L_terms[3], -26.902819, 2e-6);
  EXPECT_NEAR(g.L_terms[4], -121.279536, 2e-6);
  EXPECT_NEAR(g.L_terms[5], -0.999999, 2e-6);
  EXPECT_NEAR(g.L, 24.0182616917, 1e-9);
  EXPECT_NEAR(g.B_terms[0], -176.502688, 2e-6);
  EXPECT_NEAR(g.B_terms[1], 3.067582, 2e-6);
  EXPECT_NEAR(g.B, -0.0001011219, 1e-10);
  EXPECT_NEAR(g.R_terms[0], 99653849.037796, 2e-4);
  EXPECT_NEAR(g.R_terms[1], 100378.567146, 2e-6);
  EXPECT_NEAR(g.R_terms[2], -1140.953507, 2e-6);
  EXPECT_NEAR(g.R_terms[3], -141.115419, 2e-6);
  EXPECT_NEAR(g.R_terms[4], 1.232361, 2e-6);
  EXPECT_NEAR(g.R, 0.9965422974, 1e-10);
  EXPECT_NEAR(g.theta, 204.0182616917, 1e-9);
  EXPECT_NEAR(g.beta, 0.0001011219, 1e-10);
  EXPECT_NEAR(g.del_psi, -0.00399840, 1e-8);
  EXPECT_NEAR(g.del_epsilon, 0.00166657, 1e-8);
  EXPECT_NEAR(g.epsilon, 23.440465, 1e-6);
  EXPECT_NEAR(g.lambda, 204.0085519281, 1e-9);
  EXPECT_NEAR(g.alpha, 202.22741, 1e-5);
  EXPECT_NEAR(g.delta, -9.31434, 1e-5);
  EXPECT_NEAR(spa::sun_mean_longitude(g.jme), 205.8971722516, 1e-9);  // M of eq. A2, the one equation_of_time() uses
  // E, minutes. Eq. A1 with the table's own M, α, Δψ, ε gives 14.641511; the table prints 14.641503
  // (a 2e-6° difference in α would explain it): agreement to 1e-5 min = 0.6 ms of time.
  EXPECT_NEAR(spa::equation_of_time(g), 14.641503, 1e-5);
}

TEST(Spa, TopocentricResultsOfTableA51) {
  const spa::Geocentric g = spa::geocentric(example_jd(), 67.0);
  const spa::Surface surface{30.0, -10.0};
  const spa::Topocentric t = spa::topocentric(g.alpha, g.delta, g.nu, g.R, example_site(), &surface);
  EXPECT_NEAR(t.H, 11.105900, 5e-6);
  // The table's H' = 11.10629 disagrees with its own α − α' = 0.00037° (which gives H' = 11.10627);
  // zenith and azimuth below, which depend on H', match to every printed digit.
  EXPECT_NEAR(t.H_prime, 11.10629, 3e-5);
  EXPECT_NEAR(t.H - t.H_prime, -(202.22741 - 202.22704), 1e-5);
  EXPECT_NEAR(t.alpha_prime, 202.22704, 1e-5);
  EXPECT_NEAR(t.delta_prime, -9.316179, 1e-6);
  EXPECT_NEAR(t.zenith, 50.11162, 1e-5);
  EXPECT_NEAR(t.azimuth, 194.34024, 1e-5);
  EXPECT_NEAR(t.incidence, 25.18700, 1e-5);
}

TEST(Spa, PublicInterfaceReproducesTheExample) {
  const Observer obs = example_observer();
  TimeScales scales;
  scales.delta_t_s = 67;
  const SolarPosition p = solar_position(parse_iso8601("2003-10-17T12:30:30-07:00", Zone::utc()), obs, scales);
  EXPECT_NEAR(p.zenith_deg, 50.11162, 1e-5);
  EXPECT_NEAR(p.azimuth_deg, 194.34024, 1e-5);
  EXPECT_NEAR(p.equation_of_time_min, 14.641503, 1e-5);
  // The report's surface: slope 30°, rotated 10° east of south = azimuth 170° east of north.
  EXPECT_NEAR(incidence_angle_deg(p, 30.0, 170.0), 25.18700, 1e-5);
}

TEST(Spa, RiseTransitSetOfTheUtDayOfTableA51) {
  const Observer obs = example_observer();
  TimeScales scales;
  scales.delta_t_s = 67;
  const SolarCalculator calc(obs, scales);
  // SPA reports the events of the UT day 2003-10-17: its "sunset" is the previous local evening's.
  const Interval ut_day{parse_iso8601("2003-10-17T00:00:00Z", Zone::utc()), parse_iso8601("2003-10-18T00:00:00Z", Zone::utc())};
  const SunEvents ev = sun_events(ut_day, calc);
  ASSERT_TRUE(ev.transit);
  ASSERT_EQ(ev.sunrises.size(), 1u);
  ASSERT_EQ(ev.sunsets.size(), 1u);
  const auto seconds_from = [](Instant t, const char* iso) {
    return std::chrono::duration<double>(t - parse_iso8601(iso, Zone::utc())).count();
  };
  // h0' = −(0.26667 + 0.5667) = −0.83337° as A.2 derives it; the table's rise and set agree to
  // 0.02 s (with −0.8333° rounded they would agree to 0.013 s instead: the table's own rounding).
  EXPECT_NEAR(seconds_from(*ev.transit, "2003-10-17T18:46:04.97Z"), 0.0, 0.01);
  EXPECT_NEAR(seconds_from(ev.sunrises[0], "2003-10-17T13:12:43.46Z"), 0.0, 0.025);
  EXPECT_NEAR(seconds_from(ev.sunsets[0], "2003-10-17T00:20:19.19Z"), 0.0, 0.025);

  // The local civil day (UTC−7) instead has that day's evening sunset, on the next UT date.
  const SunEvents local = sun_events(CivilDate{2003, 10, 17}, Zone::fixed(std::chrono::hours{-7}), calc);
  ASSERT_EQ(local.sunsets.size(), 1u);
  EXPECT_EQ(format_local_clock(local.sunsets[0], Zone::fixed(std::chrono::hours{-7}), false), "17:18");
  EXPECT_EQ(format_iso8601(local.sunrises[0], Zone::utc()), "2003-10-17T13:12:43Z");
}

}  // namespace
}  // namespace vitrail
