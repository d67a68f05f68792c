#pragma once
// Ashlar masonry on the interior's stone (docs/interior.md "Masonry"): courses of blocks with mortar
// joints and a per-block albedo variation, as a factor on the material's reflectance. This is the
// CPU mirror of gpu/shaders/interior.frag `masonry_factor()` (VITRAIL_MASONRY), line for line, so
// that tests and docs can hold the pattern to its normalisation: over blocks and joints the
// AREA-MEAN factor is exactly 1 per channel (in expectation over the block hash), so the
// interreflection and the sensors (core/interior_light), which use the material's reflectance, need
// no change. Change both together.
//
// A pattern is a set of courses of height H along v; each course c has blocks of one length
// L_c ∈ kLengths (chosen by a hash of c) along u, offset by a hashed fraction of L_c. Joints of width
// w (10 mm) lie centred on the course and block boundaries. Over a pixel the joints are box-filtered
// by the pixel's footprint (fu, fv: the shader's fwidth of u and v), analytically, so they never
// alias and at a distance their coverage tends to the mean joint share. With the mean stone share
//   S = (1 − w/H) (1 − w · mean(1/L))
// and mortar reflectance k = kMortarRatio times the stone's, the stone is ρ_s = ρ / (S + k (1 − S))
// and a pixel shows ρ_s [(1 − m) b + m k], m the filtered joint coverage, b the block's factor
// (1 + a₁)(1 + a₂ h), a₁ uniform in ±kLuminanceVariation, a₂ uniform in ±kHueVariation, h = (+1, 0, −1)
// on (X, Y, Z): a warmer or cooler block at the same luminance. b tends to 1 when the footprint
// covers whole blocks (it would otherwise flicker from frame to frame).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "core/pane_lighting.h"

namespace vitrail::masonry {

inline constexpr double kJointM = 0.010;               ///< mortar joint width
inline constexpr double kMortarRatio = 0.75;           ///< mortar reflectance / the stone's
inline constexpr double kLuminanceVariation = 0.08;    ///< per-block luminance: uniform in ±8 %
inline constexpr double kHueVariation = 0.03;          ///< per-block X/Z shift: uniform in ±3 %

struct Pattern {
  double course_m;                  ///< H
  std::array<double, 4> lengths_m;  ///< L_c, one chosen per course by its hash
  std::uint32_t salt;               ///< separates the patterns' hashes
};

/// Walls, piers, jambs and the steep part of vaults: (u, v) = (along the face's horizontal, z).
inline constexpr Pattern kWall{0.35, {0.55, 0.65, 0.75, 0.85}, 0x9e3779b9u};
/// Floor: flagstones, (u, v) = (x, y).
inline constexpr Pattern kFloor{0.70, {0.60, 0.75, 0.90, 1.00}, 0x85ebca6bu};
/// Vault crowns and ceilings (|n_z| ≥ kVaultNz): (u, v) = (x, y).
inline constexpr Pattern kVault{0.40, {0.50, 0.60, 0.70, 0.80}, 0xc2b2ae35u};
inline constexpr double kVaultNz = 0.7;

/// The mean stone share S of a pattern (above).
inline double stone_share(const Pattern& p) {
  double inv = 0;
  for (double l : p.lengths_m) inv += 1.0 / l;
  inv /= static_cast<double>(p.lengths_m.size());
  return (1.0 - kJointM / p.course_m) * (1.0 - kJointM * inv);
}

/// ρ_s / ρ: the stone's reflectance over the material's, so that the area mean is the material's.
inline double stone_scale(const Pattern& p) {
  const double s = stone_share(p);
  return 1.0 / (s + kMortarRatio * (1.0 - s));
}

/// The hash of the shader (a 32-bit integer mix, "lowbias32" by C. Wellons): the glass detail's
/// noise_hash (core/pane_lighting.h), which interior.frag's masonry_hash mirrors.
inline std::uint32_t hash(std::uint32_t x) { return noise_hash(x); }

/// A hash in [0, 1): 2^16 equally likely levels k / 65536 + 1/131072 (mean exactly 1/2).
inline double unit(std::uint32_t h) { return (static_cast<double>(h >> 16) + 0.5) / 65536.0; }

/// Joint coverage of [x − f/2, x + f/2] by joints of width w centred on multiples of period P:
/// the box filter of the pulse train, from its running integral.
inline double joint_coverage(double x, double period, double f) {
  const double w = kJointM;
  f = std::max(f, 1e-5);
  const auto below = [&](double y) {  // joint length in [−∞, y] modulo whole periods: n w + clamp(..)
    const double z = y + 0.5 * w;
    const double n = std::floor(z / period);
    return n * w + std::clamp(z - n * period, 0.0, w);
  };
  return std::clamp((below(x + 0.5 * f) - below(x - 0.5 * f)) / f, 0.0, 1.0);
}

/// The factor on the material's reflectance (X, Y, Z) at pattern coordinates (u, v) with pixel
/// footprints (fu, fv), metres.
inline std::array<double, 3> factor(const Pattern& p, double u, double v, double fu, double fv) {
  const double h = p.course_m;
  const double cf = std::floor(v / h);
  const auto course = static_cast<std::uint32_t>(static_cast<std::int32_t>(cf));
  const std::uint32_t hc = hash(course ^ p.salt);
  const double len = p.lengths_m[(hc >> 8) & 3u];
  const double offset = unit(hc) * len;
  const double bed = joint_coverage(v, h, fv);
  const double head = joint_coverage(u - offset, len, fu);
  const double m = 1.0 - (1.0 - bed) * (1.0 - head);
  const auto block = static_cast<std::uint32_t>(static_cast<std::int32_t>(std::floor((u - offset) / len)));
  const std::uint32_t hb = hash(block * 0x27d4eb2du ^ hash(course + p.salt));
  const double a1 = kLuminanceVariation * (2.0 * unit(hb) - 1.0);
  const double a2 = kHueVariation * (2.0 * unit(hash(hb)) - 1.0);
  // Footprint over a quarter to a whole block: the variation fades to its mean (1).
  const double t = std::clamp((std::max(fu, fv) / h - 0.25) / 0.75, 0.0, 1.0);
  const double keep = 1.0 - t * t * (3.0 - 2.0 * t);
  const double lum = 1.0 + keep * a1, hue = keep * a2;
  const double s = stone_scale(p);
  const double stone = (1.0 - m) * s, mortar = m * kMortarRatio * s;
  return {stone * lum * (1.0 + hue) + mortar, stone * lum + mortar, stone * lum * (1.0 - hue) + mortar};
}

}  // namespace vitrail::masonry
