// core/angles.h: safe_asin_deg/safe_acos_deg (tolerance checked before the clamp) and angle_between
// (atan2 form) against a long-double reference near 0 and 180 degrees.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include <glm/geometric.hpp>

#include "core/angles.h"
#include "core/solar.h"

namespace vitrail {
namespace {

TEST(SafeTrig, RoundingPastOneClampsExactly) {
  EXPECT_EQ(safe_asin_deg(1 + 1e-12), 90.0);
  EXPECT_EQ(safe_asin_deg(-1 - 1e-12), -90.0);
  EXPECT_EQ(safe_acos_deg(1 + 1e-12), 0.0);
  EXPECT_EQ(safe_acos_deg(-1 - 1e-12), 180.0);
  EXPECT_NEAR(safe_asin_deg(0.5), 30.0, 1e-13);
  EXPECT_NEAR(safe_acos_deg(0.5), 60.0, 1e-13);
}

TEST(SafeTrig, ToleranceIsCheckedBeforeTheClamp) {
  EXPECT_TRUE(in_safe_trig_domain(1.0));
  EXPECT_TRUE(in_safe_trig_domain(-1.0));
  EXPECT_TRUE(in_safe_trig_domain(1 + 0.5 * kSafeTrigTolerance));
  EXPECT_TRUE(in_safe_trig_domain(-1 - 0.5 * kSafeTrigTolerance));
  EXPECT_FALSE(in_safe_trig_domain(1 + 2 * kSafeTrigTolerance));
  EXPECT_FALSE(in_safe_trig_domain(-1 - 2 * kSafeTrigTolerance));
  EXPECT_FALSE(in_safe_trig_domain(1.5));
  EXPECT_FALSE(in_safe_trig_domain(std::numeric_limits<double>::quiet_NaN()));
  // A debug build stops on an argument no rounding explains (pbrt-v4 SafeASin's DCHECK); a release
  // build clamps it (EXPECT_DEBUG_DEATH then only runs the statement).
  EXPECT_DEBUG_DEATH(static_cast<void>(safe_asin_deg(1.5)), "beyond rounding");
  EXPECT_DEBUG_DEATH(static_cast<void>(safe_acos_deg(-1.01)), "beyond rounding");
}

// The angle between the double vectors a and b, evaluated in long double.
long double reference_angle(const glm::dvec3& a, const glm::dvec3& b) {
  const long double ax = a.x, ay = a.y, az = a.z, bx = b.x, by = b.y, bz = b.z;
  const long double cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
  return std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), ax * bx + ay * by + az * bz);
}

// (cos t, sin t, 0) scaled by r and turned about a skew axis, so every component is rounded.
glm::dvec3 turned(double t, double r) {
  const glm::dvec3 u = glm::normalize(glm::dvec3(0.3, -0.8, 0.52)), w = glm::normalize(glm::cross(u, glm::dvec3(0.1, 0.2, 0.9)));
  const glm::dvec3 v = glm::cross(w, u);
  return r * (std::cos(t) * u + std::sin(t) * v);
}

TEST(AngleBetween, AccurateNearZeroAndHalfTurn) {
  const double pi = std::numbers::pi;
  for (double t : {1e-12, 1e-9, 3e-8, 1e-6, 1e-4, 1e-2, 0.5, 1.5, 2.5}) {
    const glm::dvec3 a = turned(0, 3.0), b = turned(t, 0.7);  // non-unit lengths: no normalisation needed
    const long double ref = reference_angle(a, b);
    // Near 0 the error stays at rounding level (a few 1e-16 rad, the rounding of the cross product's
    // components); acos(â · b̂) is off by up to 1.5e-8 rad there (it returns 0 or 1.5e-8 below 1e-8).
    EXPECT_NEAR(angle_between(a, b), static_cast<double>(ref), 1e-15) << t;
    // Near π, π − angle keeps the digits of the short way round (acos loses half of them: ±1.5e-8 rad).
    const glm::dvec3 c = turned(pi - t, 1.3);
    const long double ref_c = reference_angle(a, c);
    EXPECT_NEAR(angle_between(a, c), static_cast<double>(ref_c), 1e-15) << "pi - " << t;
    EXPECT_NEAR(pi - angle_between(a, c), static_cast<double>(std::numbers::pi_v<long double> - ref_c), 1e-15) << "pi - " << t;
  }
  EXPECT_EQ(angle_between(glm::dvec3(1, 0, 0), glm::dvec3(2, 0, 0)), 0.0);
  EXPECT_EQ(angle_between(glm::dvec3(1, 0, 0), glm::dvec3(-2, 0, 0)), pi);
}

TEST(AngleBetween, SolarIncidenceNearNormalAndGrazingFromBehind) {
  // A vertical south-facing surface (tilt 90, azimuth 180) and a sun 1e-7° above due south: incidence
  // 1e-7°, which acos rounds to 0 (cos 1.7e-9 rad = 1 − 1.5e-18 is 1 in double).
  SolarPosition p;
  p.sun = enu_from_az_el(180, 1e-7);
  EXPECT_NEAR(incidence_angle_deg(p, 90, 180), 1e-7, 1e-13);
  // The sun 1e-7° above due north, behind the same surface: 180 − 1e-7 to the last digits of 180.
  p.sun = enu_from_az_el(0, 1e-7);
  EXPECT_NEAR(180.0 - incidence_angle_deg(p, 90, 180), 1e-7, 1e-13);
}

}  // namespace
}  // namespace vitrail
