// Pane optics: Fresnel, the paper and full models, energy conservation, edge cases and the lobe.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include <GeographicLib/Math.hpp>

#include "core/error.h"
#include "core/glass.h"
#include "core/optics.h"
#include "core/spectrum.h"

namespace vitrail {
namespace {

using GeographicLib::Math;
constexpr double kInf = std::numeric_limits<double>::infinity();

Fresnel fresnel_deg(double theta, double n) { return fresnel(Incidence::from_degrees(theta), n); }

TEST(Optics, FresnelAtNormalIncidence) {
  for (double n : {1.33, 1.52, 2.4}) {
    const Fresnel f = fresnel_deg(0, n);
    const double r = std::pow((n - 1) / (n + 1), 2);
    EXPECT_NEAR(f.rs, r, 1e-16);
    EXPECT_NEAR(f.rp, r, 1e-16);
    EXPECT_NEAR(f.ts, 1 - r, 1e-15);
    EXPECT_EQ(f.cos_t, 1.0);
  }
}

TEST(Optics, FresnelEqualsTheTanSinFormOfEquation3) {
  // DESIGN.md eq. (3): R∥ = tan²(θi−θt)/tan²(θi+θt), R⊥ = sin²(θi−θt)/sin²(θi+θt), defined for 0 < θi < 90°.
  const double n = 1.52;
  for (double deg = 0.5; deg < 90; deg += 2.5) {
    const double ti = deg * std::numbers::pi / 180, tt = std::asin(std::sin(ti) / n);
    const double rpar = std::pow(std::tan(ti - tt) / std::tan(ti + tt), 2);
    const double rperp = std::pow(std::sin(ti - tt) / std::sin(ti + tt), 2);
    const Fresnel f = fresnel_deg(deg, n);
    EXPECT_NEAR(f.rp, rpar, 1e-13) << deg;
    EXPECT_NEAR(f.rs, rperp, 1e-13) << deg;
    EXPECT_NEAR(f.ts + f.rs, 1, 1e-15);
    EXPECT_NEAR(f.tp + f.rp, 1, 1e-15);
  }
  // Brewster's angle atan(n): the p reflectance vanishes.
  EXPECT_LT(fresnel(Incidence::from_cosine(1 / std::hypot(1.0, n)), n).rp, 1e-30);
}

TEST(Optics, FresnelAtGrazing) {
  const Fresnel f = fresnel_deg(90, 1.52);
  EXPECT_EQ(f.rs, 1.0);
  EXPECT_EQ(f.rp, 1.0);
  EXPECT_EQ(f.ts, 0.0);
  EXPECT_EQ(f.tp, 0.0);
  EXPECT_NEAR(f.cos_t, std::sqrt(1 - 1 / (1.52 * 1.52)), 1e-15);  // the critical angle inside
  const Fresnel g = fresnel_deg(89.999, 1.52);
  EXPECT_GT(g.average(), 0.999);
  EXPECT_GT(g.ts, 0);  // and keeps its digits: 1 − R is not rounded to 0
  EXPECT_NEAR(g.ts, 1 - g.rs, 1e-12);
}

TEST(Optics, NonAbsorbingPaneAtNormalIncidence) {
  // Two faces, incoherent multiple reflections: T = (1 − r)/(1 + r), r = ((n−1)/(n+1))²; T ≈ 0.9183 for n = 1.52.
  const double r = normal_reflectance(1.52);
  const SlabRta s = slab_full(fresnel_deg(0, 1.52), 0);
  EXPECT_NEAR(s.t, (1 - r) / (1 + r), 1e-15);
  EXPECT_NEAR(s.t, 0.9183, 5e-5);
  EXPECT_NEAR(s.r, 2 * r / (1 + r), 1e-15);
  EXPECT_EQ(s.a, 0.0);
  // The paper model has one face: T = 1 − r.
  EXPECT_NEAR(slab_paper(fresnel_deg(0, 1.52), 0).t, 1 - r, 1e-15);
}

TEST(Optics, DoublingThicknessSquaresTheInternalTransmittance) {
  const double n = 1.52, r = normal_reflectance(n);
  for (double depth : {0.01, 0.3, 2.0, 7.0}) {
    const double t1 = slab_full(fresnel_deg(0, n), depth).t, t2 = slab_full(fresnel_deg(0, n), 2 * depth).t;
    const double tau1 = internal_transmittance(t1, r), tau2 = internal_transmittance(t2, r);
    EXPECT_NEAR(tau1, std::exp(-depth), 1e-14);
    EXPECT_NEAR(tau2, tau1 * tau1, 1e-14) << depth;
  }
  // Paper model, oblique: T/(1 − F) = exp(−α d / cos θt) squares too.
  const Fresnel f = fresnel_deg(50, n);
  const double k1 = slab_paper(f, 0.4).t / (1 - f.average()), k2 = slab_paper(f, 0.8).t / (1 - f.average());
  EXPECT_NEAR(k2, k1 * k1, 1e-15);
  EXPECT_NEAR(k1, std::exp(-0.4 / f.cos_t), 1e-15);
}

TEST(Optics, GrazingIncidenceTransmitsNothing) {
  for (double depth : {0.0, 0.05, 3.0}) {
    const SlabRta near = slab_full(fresnel_deg(89.999, 1.52), depth);
    EXPECT_LT(near.t, 1e-4) << depth;
    EXPECT_GT(near.t, 0);
    const SlabRta at = slab_full(fresnel_deg(90, 1.52), depth);
    EXPECT_EQ(at.t, 0.0);
    EXPECT_EQ(at.r, 1.0);
    EXPECT_EQ(at.a, 0.0);
    EXPECT_EQ(slab_paper(fresnel_deg(90, 1.52), depth).t, 0.0);
  }
}

TEST(Optics, FullModelIsTheWindowFormulaPerPolarisation) {
  // DESIGN.md: τ = a(1−ρ)²/(1 − a²ρ²), ρ_tot = ρ(1 + aτ), a = exp(−αd/cosθt), per s and p, then averaged.
  const double n = 1.52, depth = 0.7;
  for (double deg : {0.0, 20.0, 45.0, 70.0, 85.0}) {
    const Fresnel f = fresnel_deg(deg, n);
    const double a = std::exp(-depth / f.cos_t);
    const auto tau = [&](double rho) { return a * (1 - rho) * (1 - rho) / (1 - a * a * rho * rho); };
    const double ts = tau(f.rs), tp = tau(f.rp);
    const double expected_t = 0.5 * (ts + tp);
    const double expected_r = 0.5 * (f.rs * (1 + a * ts) + f.rp * (1 + a * tp));
    const SlabRta s = slab_full(f, depth);
    EXPECT_NEAR(s.t, expected_t, 1e-15) << deg;
    EXPECT_NEAR(s.r, expected_r, 1e-15) << deg;
    if (deg >= 45) {
      // Averaging F before the sum is a different (wrong) model: the test can tell them apart.
      EXPECT_GT(std::abs(tau(f.average()) - expected_t), 1e-4) << deg;
    }
  }
}

TEST(Optics, PaperModelIsEquation7) {
  // (1 − F) exp(−α l), F = (R∥ + R⊥)/2 from the tan/sin form, l = d / cos θt.
  const double n = 1.52, deg = 40, depth = 0.9;
  const double ti = deg * std::numbers::pi / 180, tt = std::asin(std::sin(ti) / n);
  const double F = 0.5 * (std::pow(std::tan(ti - tt) / std::tan(ti + tt), 2) + std::pow(std::sin(ti - tt) / std::sin(ti + tt), 2));
  const SlabRta s = slab_paper(fresnel_deg(deg, n), depth);
  EXPECT_NEAR(s.t, (1 - F) * std::exp(-depth / std::cos(tt)), 1e-14);
  EXPECT_NEAR(s.r, F, 1e-14);
  // The bracket of eq. (7): (N·L) + (V·L')ⁿ, no normalisation.
  EXPECT_DOUBLE_EQ(view_factor(OpticsModel::paper, 0.6, 0.9, 10, 0.3), 0.6 + std::pow(0.9, 10));
  EXPECT_DOUBLE_EQ(view_factor(OpticsModel::paper, 0.6, -0.2, 10, 0.3), 0.6);
  EXPECT_EQ(view_factor(OpticsModel::paper, -0.1, 0.9, 10, 0.3), 0.0);  // the sun behind the pane
}

TEST(Optics, EnergyIsConservedForEveryGlassAndAngle) {
  const WavelengthGrid ref = WavelengthGrid::reference();
  for (const Glass& glass : bundled_glasses()) {
    const PaneGlass pane = project_glass(glass, ref);
    for (OpticsModel model : {OpticsModel::paper, OpticsModel::full}) {
      for (double deg = 0; deg <= 90.5; deg += 1) {
        const double theta = std::min(deg, 90.0);
        for (double t : {theta, std::min(90.0, theta + 0.999)}) {
          const PaneSpectra s = evaluate_pane(pane, Incidence::from_degrees(t), model);
          for (std::size_t i = 0; i < s.transmittance.size(); ++i) {
            const double r = s.reflectance[i], tr = s.transmittance[i], a = s.absorptance[i];
            ASSERT_NEAR(r + tr + a, 1, 1e-12) << glass.id << " " << t << " " << ref.wavelength_nm()[i];
            ASSERT_TRUE(r >= 0 && tr >= 0 && a >= 0 && r <= 1 && tr <= 1 && a <= 1) << glass.id << " " << t;
          }
        }
      }
    }
  }
}

TEST(Optics, NoNanOrNegativeAtTheEdges) {
  const double angles[] = {0, 1e-9, 30, 60, 89, 89.999, 89.9999999, 90};
  const double depths[] = {0, 1e-300, 1e-12, 1e-3, 1, 700, 1e5, 1e308, kInf};
  for (double n : {1.0001, 1.52, 3.0})
    for (double deg : angles)
      for (double depth : depths)
        for (const SlabRta& s : {slab_full(fresnel_deg(deg, n), depth), slab_paper(fresnel_deg(deg, n), depth)}) {
          ASSERT_TRUE(std::isfinite(s.r) && std::isfinite(s.t) && std::isfinite(s.a)) << n << " " << deg << " " << depth;
          ASSERT_TRUE(s.r >= 0 && s.t >= 0 && s.a >= 0) << n << " " << deg << " " << depth;
          ASSERT_NEAR(s.r + s.t + s.a, 1, 1e-12) << n << " " << deg << " " << depth;
        }
  // Thin absorption keeps its digits: A = (1 − ρ)(1 − a)/(1 − aρ) → x as x = α d → 0 (each pass absorbs x,
  // and the passes add up to 1/(1 − ρ) of the 1 − ρ that entered). 1 − R − T would be rounding noise here.
  const SlabRta thin = slab_full(fresnel_deg(0, 1.52), 1e-12);
  EXPECT_NEAR(thin.a / 1e-12, 1.0, 1e-6);
  // Opaque glass: nothing through, the front face still reflects.
  const SlabRta opaque = slab_full(fresnel_deg(0, 1.52), 1e5);
  EXPECT_EQ(opaque.t, 0.0);
  EXPECT_NEAR(opaque.r, normal_reflectance(1.52), 1e-16);
  // Out-of-range input is a user error, not a NaN.
  EXPECT_THROW(Incidence::from_degrees(-0.001), InputError);
  EXPECT_THROW(Incidence::from_degrees(90.0001), InputError);
  EXPECT_THROW(Incidence::from_degrees(std::nan("")), InputError);
  EXPECT_THROW(Incidence::from_cosine(1.0001), InputError);
  EXPECT_THROW(parse_optics_model("exact"), InputError);
}

TEST(Optics, PaneEvaluationFollowsDispersionAndGrids) {
  // clear-float has a Cauchy term: n changes from node to node, and every node must use its own n.
  const Glass& glass = find_glass("clear-float");
  for (const char* name : {"rgb", "4", "16"}) {
    const WavelengthGrid grid = WavelengthGrid::parse(name);
    const PaneGlass pane = project_glass(glass, grid);
    const Incidence in = Incidence::from_degrees(50);
    const PaneSpectra s = evaluate_pane(pane, in, OpticsModel::full);
    ASSERT_EQ(s.transmittance.size(), grid.size());
    for (std::size_t i = 0; i < grid.size(); ++i) {
      EXPECT_EQ(s.transmittance[i], slab_full(fresnel(in, pane.ior[i]), pane.optical_depth[i]).t) << name << " " << i;
      EXPECT_NEAR(s.reflectance[i] + s.transmittance[i] + s.absorptance[i], 1, 1e-12);
    }
    EXPECT_GT(pane.ior.front(), pane.ior.back() + 0.005) << name;  // normal dispersion: n falls to the red
  }
}

TEST(Optics, ThicknessZeroIsTwoBareFaces) {
  Glass g = find_glass("cobalt-blue");
  g.thickness_mm = 0;
  const PaneSpectra s = evaluate_pane(project_glass(g, WavelengthGrid::sampled(16)), Incidence::from_degrees(30),
                                      OpticsModel::full);
  const Fresnel f = fresnel_deg(30, 1.52);
  const double expected = 0.5 * ((1 - f.rs) / (1 + f.rs) + (1 - f.rp) / (1 + f.rp));
  for (double t : s.transmittance) EXPECT_NEAR(t, expected, 1e-15);
  for (double a : s.absorptance) EXPECT_EQ(a, 0.0);
}

TEST(Optics, FlashedLayerAbsorbsAlongItsOwnPath) {
  const Glass& ruby = find_glass("copper-ruby");
  ASSERT_TRUE(ruby.flash);
  const double nm = 600;
  const double depth = ruby.alpha_per_mm.at(nm) * ruby.thickness_mm + ruby.flash->alpha_per_mm.at(nm) * ruby.flash->thickness_mm;
  EXPECT_DOUBLE_EQ(ruby.optical_depth_at(nm), depth);
  // Thickening the substrate alone changes only the substrate's share.
  Glass thick = ruby;
  thick.thickness_mm *= 2;
  EXPECT_NEAR(thick.optical_depth_at(nm) - ruby.optical_depth_at(nm), ruby.alpha_per_mm.at(nm) * ruby.thickness_mm, 1e-14);
  const double t = slab_full(fresnel_deg(35, ruby.ior), depth).t;
  const PaneGlass pane = project_glass(ruby, WavelengthGrid::parse("reference"));
  const PaneSpectra s = evaluate_pane(pane, Incidence::from_degrees(35), OpticsModel::full);
  EXPECT_NEAR(s.transmittance[static_cast<std::size_t>(nm - 360)], t, 1e-15);
}

// ∫ over the inside hemisphere of lobe(V·L') (V·N') dω, by the midpoint rule in (θ, φ) about N'.
double lobe_integral(double incidence_deg, double exponent) {
  double st, ct;
  Math::sincosd(incidence_deg, st, ct);
  // N' = (0, 0, 1); L' = (sin θi, 0, cos θi) — the transmitted direction, leaning away from N'.
  const int nt = 1500, np = 720;
  const double dt = std::numbers::pi / 2 / nt, dp = 2 * std::numbers::pi / np;
  double sum = 0;
  for (int i = 0; i < nt; ++i) {
    const double t = (i + 0.5) * dt, sin_t = std::sin(t), cos_t = std::cos(t);
    for (int j = 0; j < np; ++j) {
      const double p = (j + 0.5) * dp;
      const double v_dot_l = sin_t * std::cos(p) * st + cos_t * ct;
      sum += lobe(std::min(v_dot_l, 1.0), exponent) * cos_t * sin_t * dt * dp;
    }
  }
  return sum;
}

// ∫ over the inside hemisphere of view_factor(full, cos θi, V·L', n, k_d) (V·N') dω (same rule and
// geometry as lobe_integral).
double view_factor_integral(double incidence_deg, double exponent, double kd) {
  double st, ct;
  Math::sincosd(incidence_deg, st, ct);
  const int nt = 1500, np = 720;
  const double dt = std::numbers::pi / 2 / nt, dp = 2 * std::numbers::pi / np;
  double sum = 0;
  for (int i = 0; i < nt; ++i) {
    const double t = (i + 0.5) * dt, sin_t = std::sin(t), cos_t = std::cos(t);
    for (int j = 0; j < np; ++j) {
      const double v_dot_l = sin_t * std::cos((j + 0.5) * dp) * st + cos_t * ct;
      sum += view_factor(OpticsModel::full, ct, std::min(v_dot_l, 1.0), exponent, kd) * cos_t * sin_t * dt * dp;
    }
  }
  return sum;
}

TEST(Optics, LobeNeverCreatesEnergy) {
  for (double exponent : {0.0, 1.0, 20.0, 200.0}) {
    EXPECT_NEAR(lobe_integral(0, exponent), 1.0, 2e-3) << exponent;  // normalised at normal incidence
    double previous = 1.0 + 2e-3;
    for (double deg : {20.0, 45.0, 70.0, 89.0}) {
      const double integral = lobe_integral(deg, exponent);
      EXPECT_LE(integral, previous) << exponent << " " << deg;
      previous = integral;
    }
  }
  // The full model's per-pixel factor, diffuse share + lobe times N·L, integrated over the inside
  // hemisphere against V·N': N·L at normal incidence, less at oblique incidence, at least the diffuse
  // share k_d N·L; and it rises with N·L (the same view, the sun more head-on).
  for (double kd : {0.0, 0.25, 1.0}) {
    EXPECT_NEAR(view_factor_integral(0, 50, kd), 1.0, 2e-3) << kd;
    for (double deg : {30.0, 60.0}) {
      const double cos_i = std::cos(deg * std::numbers::pi / 180), integral = view_factor_integral(deg, 50, kd);
      EXPECT_LE(integral, cos_i * (1 + 2e-3)) << kd << " " << deg;
      EXPECT_GE(integral, kd * cos_i * (1 - 2e-3)) << kd << " " << deg;
    }
  }
  EXPECT_LT(view_factor(OpticsModel::full, 0.5, 0.9, 50, 0.25), view_factor(OpticsModel::full, 0.6, 0.9, 50, 0.25));
  EXPECT_EQ(view_factor(OpticsModel::full, 0.5, -0.3, 50, 0.0), 0.0);
  EXPECT_EQ(lobe(0.0, 0.0), 0.0);
}

TEST(Optics, PaneColourConvergesWithSpectralSamples) {
  // Cobalt blue at 40° under D65: the coarse grids approach the 1 nm result.
  const Glass& glass = find_glass("cobalt-blue");
  const auto colour = [&](const WavelengthGrid& g) {
    const PaneSpectra s = evaluate_pane(project_glass(glass, g), Incidence::from_degrees(40), OpticsModel::full);
    const auto light = g.project([](double nm) { return cie_d65().at(nm); });
    std::vector<double> p(light.size());
    for (std::size_t i = 0; i < p.size(); ++i) p[i] = light[i] * s.transmittance[i];
    return std::pair{g.to_xyz(p), g.to_xyz(light)};
  };
  const auto [ref, white] = colour(WavelengthGrid::reference());
  const auto de = [&](const WavelengthGrid& g) {
    return ciede2000(xyz_to_lab(colour(g).first, white), xyz_to_lab(ref, white));
  };
  const double de8 = de(WavelengthGrid::sampled(8)), de32 = de(WavelengthGrid::sampled(32)),
               de81 = de(WavelengthGrid::sampled(81));
  EXPECT_LT(de32, de8);
  EXPECT_LT(de81, de32);
  EXPECT_LT(de81, 0.2);
  EXPECT_TRUE(std::isfinite(de(WavelengthGrid::rgb())));
}

}  // namespace
}  // namespace vitrail
