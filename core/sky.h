#pragma once
// The CIE general sky (ISO 15469:2004 / CIE S 011/E:2003): relative sky luminance in any direction
// for a sun position, scaled to a diffuse horizontal illuminance, and the sky illuminance on a plane
// of any tilt by quadrature over the part of the sky the plane sees (unobstructed). docs/daylight.md.
//
// Conventions: directions are vectors in the site's East-North-Up frame (solar.h), normalised here;
// angles in degrees at the interface; Z is a sky element's zenith angle, χ its angular distance to
// the sun. Only the sky above the horizon radiates (luminance 0 for up < 0; no ground reflection).
// A sun below the horizon is taken at elevation 0 for the luminance pattern (the standard covers
// the sun above the horizon only; docs/daylight.md).
#include <span>
#include <string>

#include "core/solar.h"

namespace vitrail {

/// One sky type: the 15 standard general skies (data/sky/cie_general_sky.csv) and type 16, the
/// traditional CIE overcast sky L/L_z = (1 + 2 sin γ)/3 (Moon & Spencer 1942), whose a–e are unused.
struct CieSkyType {
  int type = 0;               ///< 1–16
  int gradation_group = 0;    ///< 1–6 (the standard's I–VI); 0 for type 16
  int indicatrix_group = 0;   ///< 1–6; 0 for type 16
  double a = 0, b = 0;        ///< gradation φ(Z) = 1 + a exp(b / cos Z); b < 0
  double c = 0, d = 0, e = 0; ///< indicatrix f(χ) = 1 + c [exp(dχ) − exp(dπ/2)] + e cos²χ
  std::string description;
  /// The Perez, Seals & Michalsky (1993) all-weather form (perez_sky.h, type 0): f(χ) = 1 + c exp(dχ) +
  /// e cos²χ without the −exp(dπ/2) term, b of either sign (cos Z floored at 0.01 in φ), negative
  /// luminances clamped to 0, and no f(Z_s) φ(0) denominator (the scale comes from D_v alone).
  bool perez = false;
  bool traditional_overcast() const { return type == 16; }
};

/// The 15 standard skies in type order, read once from data/sky/cie_general_sky.csv.
std::span<const CieSkyType> cie_standard_skies();
/// Type 1–16; throws InputError for any other number.
const CieSkyType& cie_sky_type(int type);

/// Gradation φ(Z) at a zenith angle in degrees; exactly 1 at and below the horizon (Z ≥ 90°).
double cie_gradation(double zenith_deg, double a, double b);
/// Scattering indicatrix f(χ) at an angular distance to the sun in degrees.
double cie_indicatrix(double chi_deg, double c, double d, double e);
/// L/L_z of a sky element at (zenith, azimuth) for the sun at (sun zenith, sun azimuth), degrees,
/// azimuths east of north. The sun zenith is clamped to [0, 90]; elements below the horizon give 0.
double cie_relative_luminance(const CieSkyType& sky, double zenith_deg, double azimuth_deg,
                              double sun_zenith_deg, double sun_azimuth_deg);

/// Gauss-Legendre nodes per axis and panel of the sky quadratures: the fidelity knob. A plane's
/// visible sky is cut into panels at the sun and at the horizon band (up to 2 × 3 for a vertical
/// plane, 2 × 4 for a horizontal one), each with n² luminance evaluations. Measured errors and
/// times are tabled in docs/daylight.md (n = 12: median 7e-7, worst 3e-5 of 320 cases).
inline constexpr int kSkyQuadratureDefault = 12;
/// The nodes of the horizontal integral that scales L_z to the diffuse horizontal illuminance
/// (worst measured error 1.6e-6 over the 15 skies and 5 sun elevations).
inline constexpr int kSkyNormalisationNodes = 16;

/// A sky luminance distribution for one sun position and one diffuse horizontal illuminance.
class CieSky {
public:
  /// `sun`: direction toward the sun (need not be unit; must not be zero). `diffuse_horizontal_lux`:
  /// the unobstructed horizontal illuminance from the sky alone, D_v ≥ 0. `normalisation_nodes` ≥ 1.
  CieSky(const CieSkyType& type, Enu sun, double diffuse_horizontal_lux,
         int normalisation_nodes = kSkyNormalisationNodes);

  /// L/L_z toward `direction` (need not be unit; 0 for a zero vector or below the horizon).
  double relative_luminance(Enu direction) const;
  /// Luminance toward `direction` in cd/m².
  double luminance(Enu direction) const { return zenith_luminance_ * relative_luminance(direction); }
  /// L_z in cd/m², chosen so that the horizontal integral with the normalisation nodes equals D_v.
  double zenith_luminance() const { return zenith_luminance_; }
  double diffuse_horizontal_lux() const { return diffuse_horizontal_lux_; }

  /// Sky illuminance (lux) on a plane whose unit normal is `normal` (front side), integrated over
  /// the sky it sees: the lune {up > 0, direction · normal > 0}, `nodes` per axis and panel.
  double illuminance(Enu normal, int nodes = kSkyQuadratureDefault) const;
  /// The same for a plane of tilt from horizontal (0 faces up, 90 is vertical, 180 faces down)
  /// whose normal points toward `azimuth_deg` (east of north); a vertical south pane is (90, 180).
  double illuminance(double tilt_deg, double azimuth_deg, int nodes = kSkyQuadratureDefault) const;
  /// illuminance(normal) / D_v: the factor that carries the diffuse horizontal spectrum (daylight.h)
  /// onto the plane, with the sky's spectral shape taken as the same in every direction.
  double relative_illuminance(Enu normal, int nodes = kSkyQuadratureDefault) const;

  const CieSkyType& type() const { return type_; }
  /// The unit sun direction used by the luminance pattern (elevation clamped at 0).
  Enu sun() const { return sun_; }

private:
  /// ∫ (L/L_z) max(0, direction · normal) dω over the upper hemisphere.
  double relative_integral(Enu normal, int nodes) const;

  CieSkyType type_;
  Enu sun_;
  double diffuse_horizontal_lux_ = 0;
  double zenith_luminance_ = 0;
  double horizontal_integral_ = 1;  // ∫ (L/L_z) cos Z dω with the normalisation nodes
  double denominator_ = 1;          // f(Z_s) φ(0)
};

}  // namespace vitrail
