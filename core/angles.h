#pragma once
// Angles from vectors and from sines and cosines, accurate over their whole range (docs/solar.md,
// "Angles"). The reference is pbrt-v4 (src/pbrt/util/math.h SafeASin/SafeACos, vecmath.h AngleBetween).
#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace vitrail {

/// How far past ±1 a sine or cosine may come from rounding alone. The double-precision formulas that
/// call safe_asin_deg()/safe_acos_deg() (a sum of products of sines and cosines, each a few ulps from
/// exact) stay within 1e-15 of [−1, 1]; a value beyond this tolerance is a wrong formula, not rounding.
inline constexpr double kSafeTrigTolerance = 1e-9;

/// Whether `x` is a sine or cosine up to rounding: |x| ≤ 1 + kSafeTrigTolerance (false for NaN).
constexpr bool in_safe_trig_domain(double x) { return x >= -1.0 - kSafeTrigTolerance && x <= 1.0 + kSafeTrigTolerance; }

/// asin in degrees of a value that rounding may push just past ±1, as pbrt-v4 SafeASin: the tolerance is
/// checked before the clamp (a debug build asserts in_safe_trig_domain(x), release builds clamp), so a
/// bug that yields 1.5 fails loudly in debug instead of reading as 90°.
inline double safe_asin_deg(double x) {
  assert(in_safe_trig_domain(x) && "safe_asin_deg: argument beyond rounding of [-1, 1]");
  return std::asin(std::clamp(x, -1.0, 1.0)) * (180.0 / std::numbers::pi);
}
/// acos in degrees, with the check of safe_asin_deg() (pbrt-v4 SafeACos).
inline double safe_acos_deg(double x) {
  assert(in_safe_trig_domain(x) && "safe_acos_deg: argument beyond rounding of [-1, 1]");
  return std::acos(std::clamp(x, -1.0, 1.0)) * (180.0 / std::numbers::pi);
}

/// The angle between two non-zero vectors, radians in [0, π]: atan2(|a × b|, a · b). Unlike
/// acos(a · b), whose slope is infinite at 0 and π (an angle of 1e-8 rad has a cosine of 1 − 5e-17,
/// which rounds to 1), this keeps full relative accuracy near 0 and π, and needs no normalisation.
/// pbrt-v4 AngleBetween gets the same accuracy from 2 asin(|a − b| / 2) for unit vectors.
inline double angle_between(const glm::dvec3& a, const glm::dvec3& b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

}  // namespace vitrail
