#include "core/pane_lighting.h"

#include "core/quadrature.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>

#include <glm/geometric.hpp>

#include "core/error.h"
#include "core/glass.h"
#include "core/interior_geometry.h"

namespace vitrail {

namespace {

constexpr double kPi = std::numbers::pi;
// Gauss-Legendre nodes of the hemispherical transmittance. T(μ) is analytic in μ = cos θi on [0, 1]
// (cos θt = √(1 − (1 − μ²)/n²) stays ≥ √(1 − 1/n²) > 0), so the rule converges exponentially; 24 nodes
// match a 20 000-step midpoint rule to 2e-8 (test RenderCpu.HemisphericalTransmittanceConverges).
constexpr int kHemisphereNodes = 24;
// Glasses this smooth are machine-made float glass: flat, no antique detail.
constexpr double kFloatGlassExponent = 1000;
// |tau| is capped so that exp(−tau (f − 1)) stays finite for every f = 1 ± a, a ≤ 0.5.
constexpr double kMaxTau = 50;

// Gauss-Legendre on [0, 1].
void gauss_legendre_01(int n, std::vector<double>& x, std::vector<double>& w) {
  gauss_legendre(n, x, w);
  for (double& xi : x) xi = 0.5 * (1 + xi);
  for (double& wi : w) wi *= 0.5;
}

PaneGlass scaled(const PaneGlass& g, double factor) {
  PaneGlass out = g;
  for (double& d : out.optical_depth) d *= factor;
  return out;
}

std::vector<double> hemispherical(const PaneGlass& glass, OpticsModel model) {
  std::vector<double> x, w;
  gauss_legendre_01(kHemisphereNodes, x, w);
  std::vector<double> out(glass.optical_depth.size(), 0.0);
  PaneSpectra s;
  for (std::size_t k = 0; k < x.size(); ++k) {
    evaluate_pane(glass, Incidence::from_cosine(x[k]), model, s);
    for (std::size_t i = 0; i < out.size(); ++i) out[i] += w[k] * 2 * x[k] * s.transmittance[i];
  }
  return out;
}

Xyz operator*(double k, const Xyz& c) { return {k * c.x, k * c.y, k * c.z}; }
Xyz operator+(const Xyz& a, const Xyz& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }

// Secant fit of ln C(f) over [1 − a, 1 + a]: tau = ln(C(1 − a)/C(1 + a)) / (2a); 0 where a channel
// vanishes (an opaque glass, or no light).
float tau_fit(double thin, double thick, double a) {
  const double ratio = thin / thick;
  if (!(a > 0) || !(ratio > 0) || !std::isfinite(ratio)) return 0.f;
  return static_cast<float>(std::clamp(std::log(ratio) / (2 * a), -kMaxTau, kMaxTau));
}

void store(float out[3], const Xyz& c) {
  out[0] = static_cast<float>(c.x);
  out[1] = static_cast<float>(c.y);
  out[2] = static_cast<float>(c.z);
}

// The quintic fade of the value noise.
double fade(double t) { return t * t * t * (t * (t * 6 - 15) + 10); }

double lattice(std::int32_t ix, std::int32_t iy, std::uint32_t seed) {
  const std::uint32_t h =
      noise_hash(static_cast<std::uint32_t>(ix) ^ noise_hash(static_cast<std::uint32_t>(iy) ^ noise_hash(seed)));
  return static_cast<double>(h >> 8) * (1.0 / 8388608.0) - 1.0;  // k · 2⁻²³ − 1: exact in float too
}

}  // namespace

void AntiqueDetail::validate() const {
  if (!(thickness_variation >= 0 && thickness_variation <= 0.5))
    throw InputError("thickness variation " + std::to_string(thickness_variation) + " is outside [0, 0.5]");
  if (!(ripple_rad >= 0 && ripple_rad <= 0.2))
    throw InputError("ripple " + std::to_string(ripple_rad) + " rad is outside [0, 0.2]");
  if (!(cells_per_metre > 0 && cells_per_metre <= 1000))
    throw InputError("noise frequency " + std::to_string(cells_per_metre) + " per metre is outside (0, 1000]");
}

GlassTexture effective_texture(const Glass& glass, bool texture_on, const AntiqueDetail& detail) {
  if (!(glass.scatter_exponent < kFloatGlassExponent)) return {};  // float glass is flat
  GlassTexture t = texture_on ? glass.texture : GlassTexture{};
  if (detail.thickness_variation > 0 || detail.ripple_rad > 0) t.cell_mm = 1000.0 / detail.cells_per_metre;
  if (detail.thickness_variation > 0) t.thickness_variation = detail.thickness_variation;
  if (detail.ripple_rad > 0) t.hammer_rad = detail.ripple_rad;
  return t;
}

RenderFeatures render_features(const Scene& scene, const AntiqueDetail& detail) {
  RenderFeatures f;
  f.sky = scene.fidelity.sky != SkyModel::off;
  f.cames = std::any_of(scene.windows.begin(), scene.windows.end(), [](const Window& w) { return w.came_width_mm > 0; });
  f.lobe = true;
  f.thickness_noise = detail.thickness_variation > 0;
  f.ripple = detail.ripple_rad > 0;
  std::map<std::string, bool> seen;
  for (const Pane& pane : scene.panes) {
    if (!seen.try_emplace(pane.glass, true).second) continue;
    const GlassTexture t = effective_texture(find_glass(pane.glass), scene.fidelity.texture, detail);
    f.thickness_noise = f.thickness_noise || t.thickness_variation > 0 || t.streak_amplitude > 0;
    f.ripple = f.ripple || t.hammer_rad > 0;
    f.streaks = f.streaks || t.streak_amplitude > 0;
    f.seeds = f.seeds || (t.seeds_per_dm2 > 0 && t.seed_contrast > 0);
  }
  f.paint = scene.fidelity.paint &&
            std::any_of(scene.windows.begin(), scene.windows.end(), [](const Window& w) { return w.paint != nullptr; });
  f.interior = scene.interior.has_value();
  return f;
}

SceneOptics::SceneOptics(const Scene& scene, const WavelengthGrid& grid, OpticsModel model, const AntiqueDetail& detail)
    : scene_(scene), grid_(grid), model_(model), detail_(detail) {
  detail_.validate();
  std::map<std::string, std::size_t> by_id;
  pane_glass_.reserve(scene.panes.size());
  for (const Pane& pane : scene.panes) {
    auto [it, inserted] = by_id.try_emplace(pane.glass, glasses_.size());
    if (inserted) {
      const Glass& g = find_glass(pane.glass);
      GlassData d;
      d.glass = project_glass(g, grid_);
      d.texture = effective_texture(g, scene.fidelity.texture, detail_);
      d.thickness_amplitude = d.texture.thickness_variation;
      d.ripple = d.texture.hammer_rad;
      d.fit_amplitude = std::min(0.9, d.texture.thickness_variation + d.texture.streak_amplitude);
      d.hemispherical[0] = hemispherical(d.glass, model_);
      if (d.fit_amplitude > 0) {
        d.hemispherical[1] = hemispherical(scaled(d.glass, 1 - d.fit_amplitude), model_);
        d.hemispherical[2] = hemispherical(scaled(d.glass, 1 + d.fit_amplitude), model_);
      }
      glasses_.push_back(std::move(d));
    }
    pane_glass_.push_back(it->second);
  }
  // The paint over each painted pane at kInteriorPaintSamples stratified points (the interior's beams
  // and sky take the pane's mean paint transmission: frame_lighting()).
  if (scene.interior && scene.fidelity.paint) {
    pane_paint_.resize(scene.panes.size());
    for (std::size_t p = 0; p < scene.panes.size(); ++p) {
      const Pane& pane = scene.panes[p];
      const Window& w = scene.windows[static_cast<std::size_t>(pane.window)];
      if (!w.paint) continue;
      for (const glm::dvec2& q : stratified_points(pane.polygon, kInteriorPaintSamples, w.came_width_mm / 2000.0, 0x9a1d7ull + p))
        pane_paint_[p].push_back(w.paint->layer().sample(q, 0.0));
    }
  }
}

Daylight clear_sky_daylight(const SolarPosition& sun, const Atmosphere& atmosphere) {
  Daylight d;
  const glm::dvec3 s{sun.sun.east, sun.sun.north, sun.sun.up};
  VITRAIL_CHECK(glm::length(s) > 0.5);
  d.sun = glm::normalize(s);
  d.direct_normal = direct_normal_spectrum(sun.zenith_deg, sun.earth_sun_distance_au, atmosphere);
  d.sky_shape = diffuse_horizontal_spectrum(sun.zenith_deg, sun.earth_sun_distance_au, atmosphere);
  return d;
}

namespace {

// The windows' mean sky radiance, the flux through the glass and the split-flux interreflection.
void interior_totals(const Scene& scene, std::span<const PaneVisibility> visibility, InteriorLighting& in) {
  in.window_sky.assign(scene.windows.size(), Xyz{});
  std::vector<double> glass_area(scene.windows.size(), 0.0);
  in.transmitted_flux = Xyz{};
  for (std::size_t p = 0; p < scene.panes.size(); ++p) {
    const Pane& pane = scene.panes[p];
    const auto w = static_cast<std::size_t>(pane.window);
    const double area = std::abs(signed_area(pane.polygon));
    const double cos_i = std::max(0.0, glm::dot(scene.windows[w].frame.n, in.sun));
    const double sunlit = std::clamp(visibility[p].sunlit_fraction, 0.0, 1.0);
    in.window_sky[w] = in.window_sky[w] + area * in.pane_sky[p];
    glass_area[w] += area;
    in.transmitted_flux = in.transmitted_flux + area * (sunlit * cos_i * in.beam[p] + kPi * in.pane_sky[p]);
  }
  for (std::size_t w = 0; w < scene.windows.size(); ++w)
    if (glass_area[w] > 0) in.window_sky[w] = (1.0 / glass_area[w]) * in.window_sky[w];
  const double area = scene.interior->area_m2;
  const std::array<double, 3>& rho = scene.interior->mean_reflectance;
  const auto bounce = [&](double flux, double r) { return area > 0 && r < 1 ? flux * r / (area * (1 - r)) : 0.0; };
  in.interreflected = {bounce(in.transmitted_flux.x, rho[0]), bounce(in.transmitted_flux.y, rho[1]),
                       bounce(in.transmitted_flux.z, rho[2])};
  in.mean_luminance_cd_m2 =
      area > 0 && rho[1] < 1 ? kMaxLuminousEfficacy * rho[1] * in.transmitted_flux.y / (kPi * area * (1 - rho[1])) : 0.0;
}

}  // namespace

FrameLighting frame_lighting(const SceneOptics& optics, const Daylight& daylight,
                             std::span<const PaneVisibility> visibility) {
  const Scene& scene = optics.scene();
  const WavelengthGrid& grid = optics.grid();
  const OpticsModel model = optics.model();
  VITRAIL_CHECK_OP(visibility.size(), ==, optics.pane_count());
  VITRAIL_CHECK(std::abs(glm::length(daylight.sun) - 1) < 1e-9);

  FrameLighting out;
  out.lprime = -daylight.sun;
  out.panes.resize(optics.pane_count());
  const bool sun_up = daylight.sun.z > 0;
  const bool sky_on = scene.fidelity.sky != SkyModel::off;
  const std::size_t n = grid.size();

  // Per frame: the two light spectra on the grid (shared by every pane).
  std::vector<double> direct(n, 0.0), sky(n, 0.0);
  if (sun_up && !daylight.direct_normal.value.empty())
    direct = grid.project([&](double nm) { return daylight.direct_normal.at(nm); });
  double sky_y = 0;  // Y of `sky` per unit of its scale
  if (sky_on) {
    if (!daylight.sky_shape.value.empty()) {
      sky = grid.project([&](double nm) { return daylight.sky_shape.at(nm); });
      sky_y = grid.to_xyz(sky).y;
    }
    if (!(sky_y > 0) || !std::isfinite(sky_y)) {
      const SpectrumTable& d65 = cie_d65();
      sky = grid.project([&](double nm) { return d65.at(nm); });
      sky_y = grid.to_xyz(sky).y;
    }
  }

  // The ground's light (docs/daylight.md "Ground"): ρ(λ) times the beam on the ground, E_dn(λ) sin h,
  // and times the sky's horizontal irradiance; each pane takes its ground_sun and ground_sky shares.
  std::vector<double> ground_beam(n, 0.0), ground_sky(n, 0.0);
  const SampledSpectrum& albedo = scene.site.albedo;
  const auto rho = grid.project([&](double nm) { return albedo.at(nm); });
  for (std::size_t i = 0; i < n; ++i) {
    ground_beam[i] = rho[i] * direct[i] * std::max(0.0, daylight.sun.z);
    if (sky_y > 0) ground_sky[i] = rho[i] * sky[i] * daylight.diffuse_horizontal_lux / (kMaxLuminousEfficacy * sky_y);
  }

  if (scene.interior) {
    out.interior.emplace();
    out.interior->sun = daylight.sun;
    out.interior->sun_up = sun_up;
    out.interior->beam.assign(optics.pane_count(), Xyz{});
    out.interior->pane_sky.assign(optics.pane_count(), Xyz{});
  }
  InteriorLighting* interior = out.interior ? &*out.interior : nullptr;
  // Painted detail (core/paint.h): the full trace line's and the full stain's transmittance on the grid.
  const bool paint_on = scene.fidelity.paint;
  std::vector<double> trace_filter, stain_filter;
  if (paint_on && std::any_of(scene.windows.begin(), scene.windows.end(), [](const Window& w) { return w.paint != nullptr; })) {
    trace_filter = grid.project([](double nm) { return grisaille_transmittance(nm, 1.0); });
    stain_filter = grid.project([](double nm) { return stain_transmittance(nm); });
  }
  PaneSpectra spectra;
  std::vector<double> light(n);
  for (std::size_t p = 0; p < optics.pane_count(); ++p) {
    const SceneOptics::GlassData& g = optics.glass_data(p);
    const PaneVisibility& vis = visibility[p];
    const Window& window = scene.windows[static_cast<std::size_t>(scene.panes[p].window)];
    PaneShading& s = out.panes[p];
    s.exponent = static_cast<float>(g.glass.scatter_exponent);
    s.thickness_amplitude = static_cast<float>(g.thickness_amplitude);
    s.ripple_amplitude = static_cast<float>(g.ripple);
    s.noise_frequency = static_cast<float>(1000.0 / g.texture.cell_mm);
    if (g.texture.streak_amplitude > 0) {
      // Each piece is cut from the sheet at its own angle: the cords' direction is a hash of the pane.
      const double angle = kPi * 0.5 * (lattice(static_cast<std::int32_t>(p), 0, 0x5eedu) + 1.0);
      const double along = 1000.0 / g.texture.streak_length_mm, across = 1000.0 / g.texture.streak_width_mm;
      const double c = std::cos(angle), sn = std::sin(angle);
      s.streak_axes[0] = static_cast<float>(along * c);
      s.streak_axes[1] = static_cast<float>(along * sn);
      s.streak_axes[2] = static_cast<float>(-across * sn);
      s.streak_axes[3] = static_cast<float>(across * c);
      s.streak_amplitude = static_cast<float>(g.texture.streak_amplitude);
    }
    if (g.texture.seeds_per_dm2 > 0 && g.texture.seed_contrast > 0) {
      // One candidate per cell, present with probability 1/2: cells of 1/√(2 ρ), ρ seeds per m².
      const double cells = std::sqrt(2 * g.texture.seeds_per_dm2 * 100.0);
      s.seed_cells = static_cast<float>(cells);
      s.seed_radius = static_cast<float>(std::min(0.25, g.texture.seed_radius_mm * 1e-3 * cells));
      s.seed_contrast = static_cast<float>(g.texture.seed_contrast);
    }

    // Direct sun: E T s, with the view weights of view_factor() split into its two terms.
    const double cos_i = std::min(1.0, glm::dot(window.frame.n, daylight.sun));
    const double sunlit = std::clamp(vis.sunlit_fraction, 0.0, 1.0);
    const bool facing = sun_up && cos_i > 0;
    const bool lit = facing && sunlit > 0;
    const double a = g.fit_amplitude;
    const bool painted = paint_on && window.paint && !trace_filter.empty();
    Xyz direct_xyz, direct_thin, direct_thick, direct_trace, direct_stain;
    double weight_sum = 0;
    const Incidence in = facing ? Incidence::from_cosine(cos_i) : Incidence::from_cosine(1.0);
    const auto beam = [&](const PaneGlass& glass) {
      evaluate_pane(glass, in, model, spectra);
      for (std::size_t i = 0; i < n; ++i) light[i] = direct[i] * spectra.transmittance[i];
      return grid.to_xyz(light);
    };
    if (interior && facing) interior->beam[p] = beam(g.glass);
    if (lit) {
      const auto transmitted = [&](const PaneGlass& glass) { return sunlit * beam(glass); };
      direct_xyz = interior ? sunlit * interior->beam[p] : transmitted(g.glass);
      if (a > 0) {
        direct_thin = transmitted(scaled(g.glass, 1 - a));
        direct_thick = transmitted(scaled(g.glass, 1 + a));
      }
      const double nexp = g.glass.scatter_exponent, kd = g.glass.diffuse_fraction;
      const double wd = model == OpticsModel::paper ? cos_i : cos_i * kd / kPi;
      const double wl = model == OpticsModel::paper ? 1.0 : cos_i * (1 - kd) * (nexp + 2) / (2 * kPi);
      s.diffuse_weight = static_cast<float>(wd);
      s.lobe_weight = static_cast<float>(wl);
      s.sunlit = static_cast<float>(sunlit);
      weight_sum = wd + wl;
      store(s.direct, direct_xyz);
      if (painted) {
        evaluate_pane(g.glass, in, model, spectra);
        for (std::size_t i = 0; i < n; ++i) light[i] = direct[i] * spectra.transmittance[i] * trace_filter[i];
        direct_trace = sunlit * grid.to_xyz(light);
        for (std::size_t i = 0; i < n; ++i) light[i] = direct[i] * spectra.transmittance[i] * stain_filter[i];
        direct_stain = sunlit * grid.to_xyz(light);
      }
    }

    // Sky and ground: (E_sky(λ) + E_ground(λ)) T_h(λ), leaving Lambertian (full: /π). The ground's
    // spectrum is scaled so that 683 ∫ȳ E_ground = vis.ground_illuminance_lux, as the sky's is.
    Xyz sky_xyz, sky_thin, sky_thick, sky_trace, sky_stain;
    const double sky_lux = sky_on ? std::max(0.0, vis.sky_illuminance_lux) : 0.0;
    const double ground_lux = std::isfinite(vis.ground_illuminance_lux) ? std::max(0.0, vis.ground_illuminance_lux) : 0.0;
    std::vector<double> ground(n, 0.0);
    if (ground_lux > 0) {
      for (std::size_t i = 0; i < n; ++i) ground[i] = vis.ground_sun * ground_beam[i] + vis.ground_sky * ground_sky[i];
      const double y = grid.to_xyz(ground).y;
      for (double& v : ground) v = y > 0 ? v * ground_lux / (kMaxLuminousEfficacy * y) : 0.0;
    }
    if ((sky_lux > 0 && std::isfinite(sky_lux)) || ground_lux > 0) {
      const double k = std::isfinite(sky_lux) && sky_y > 0 ? sky_lux / (kMaxLuminousEfficacy * sky_y) : 0.0;
      const double scale = 1.0 / (model == OpticsModel::full ? kPi : 1.0);
      const auto through = [&](const std::vector<double>& th) {
        for (std::size_t i = 0; i < n; ++i) light[i] = (k * sky[i] + ground[i]) * th[i];
        return scale * grid.to_xyz(light);
      };
      sky_xyz = through(g.hemispherical[0]);
      if (painted) {
        std::vector<double> th(n);
        for (std::size_t i = 0; i < n; ++i) th[i] = g.hemispherical[0][i] * trace_filter[i];
        sky_trace = through(th);
        for (std::size_t i = 0; i < n; ++i) th[i] = g.hemispherical[0][i] * stain_filter[i];
        sky_stain = through(th);
      }
      if (a > 0) {
        sky_thin = through(g.hemispherical[1]);
        sky_thick = through(g.hemispherical[2]);
      }
      store(s.sky, sky_xyz);
      if (interior) interior->pane_sky[p] = (model == OpticsModel::full ? 1.0 : 1.0 / kPi) * sky_xyz;
    }

    // Paint: the optical depth per channel of the full trace line and stain over the pane's light at its
    // lobe peak (as the thickness below); 0 where the pane is dark.
    if (painted) {
      s.painted = 1;
      const Xyz plain = weight_sum * direct_xyz + sky_xyz;
      const Xyz trace = weight_sum * direct_trace + sky_trace, stain = weight_sum * direct_stain + sky_stain;
      const auto depth = [](double c, double p) {
        return c > 0 && p > 0 ? static_cast<float>(std::log(c / p)) : static_cast<float>(c > 0 ? 50.0 : 0.0);
      };
      s.paint_tau[0] = depth(plain.x, trace.x);
      s.paint_tau[1] = depth(plain.y, trace.y);
      s.paint_tau[2] = depth(plain.z, trace.z);
      s.stain_tau[0] = depth(plain.x, stain.x);
      s.stain_tau[1] = depth(plain.y, stain.y);
      s.stain_tau[2] = depth(plain.z, stain.z);
    }

    // The interior's light through a painted pane: the pane's mean paint transmission per channel.
    if (painted && interior && p < optics.pane_paint_count() && !optics.pane_paint(p).empty()) {
      double m[3] = {0, 0, 0};
      for (const PaintSample& q : optics.pane_paint(p))
        for (int c = 0; c < 3; ++c) m[c] += std::exp(-double{s.paint_tau[c]} * q.coverage - double{s.stain_tau[c]} * q.stain);
      const double inv = 1.0 / static_cast<double>(optics.pane_paint(p).size());
      const auto dim = [&](Xyz& x) { x = {x.x * m[0] * inv, x.y * m[1] * inv, x.z * m[2] * inv}; };
      dim(interior->beam[p]);
      dim(interior->pane_sky[p]);
    }

    // Thickness: fitted on the pane as seen at its lobe peak (direct at full view weight, plus sky).
    if (a > 0) {
      const Xyz thin = weight_sum * direct_thin + sky_thin, thick = weight_sum * direct_thick + sky_thick;
      s.tau[0] = tau_fit(thin.x, thick.x, a);
      s.tau[1] = tau_fit(thin.y, thick.y, a);
      s.tau[2] = tau_fit(thin.z, thick.z, a);
    }
  }
  if (interior) {
    interior_totals(scene, visibility, *interior);
    out.lead = (kLeadReflectance / kPi) * interior->interreflected;
  }
  return out;
}

// ------------------------------------------------------------------------------------- per pixel

std::uint32_t noise_hash(std::uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}

double value_noise(glm::dvec2 p, std::uint32_t seed) {
  const double fx = std::floor(p.x), fy = std::floor(p.y);
  const auto ix = static_cast<std::int32_t>(fx), iy = static_cast<std::int32_t>(fy);
  const double tx = fade(p.x - fx), ty = fade(p.y - fy);
  const double a = lattice(ix, iy, seed), b = lattice(ix + 1, iy, seed);
  const double c = lattice(ix, iy + 1, seed), d = lattice(ix + 1, iy + 1, seed);
  const double lo = a + (b - a) * tx, hi = c + (d - c) * tx;  // GLSL mix(x, y, t) = x + (y − x) t
  return lo + (hi - lo) * ty;
}

PaneDetail pane_detail(const PaneShading& s, int pane, glm::dvec2 uv, const RenderFeatures& features) {
  return pane_detail(s, pane, uv, UvFootprint{}, features);
}

PaneDetail pane_detail(const PaneShading& s, int pane, glm::dvec2 uv, const UvFootprint& fp, const RenderFeatures& features) {
  VITRAIL_CHECK(pane >= 0);
  PaneDetail d;
  const double freq = s.noise_frequency;
  const std::uint32_t seed = 4u * static_cast<std::uint32_t>(pane);
  // The pixel's extent on the glass, metres: the larger of its two steps.
  const double omega = std::max(glm::length(fp.dx), glm::length(fp.dy));
  if (features.thickness_noise) {
    d.thickness_factor = 1.0 + double{s.thickness_amplitude} * value_noise(uv * freq, seed);
    if (features.streaks) {
      const glm::dvec2 a{s.streak_axes[0], s.streak_axes[1]}, b{s.streak_axes[2], s.streak_axes[3]};
      const double band = glm::length(b) * omega;
      const double fade_out = 1.0 / (1.0 + band * band);
      d.thickness_factor += double{s.streak_amplitude} * fade_out *
                            value_noise({glm::dot(uv, a), glm::dot(uv, b)}, seed + kStreakStream);
    }
  }
  if (features.ripple) {
    const glm::dvec2 q = uv * (freq * kRippleOctave);
    d.ripple = {value_noise(q, seed + 1), value_noise(q, seed + 2), value_noise(q, seed + 3)};
  }
  if (features.seeds && s.seed_cells > 0) {
    const glm::dvec2 q = uv * double{s.seed_cells};
    const double fx = std::floor(q.x), fy = std::floor(q.y);
    const auto ix = static_cast<std::int32_t>(fx), iy = static_cast<std::int32_t>(fy);
    const std::uint32_t k = seed + kSeedStream;
    if (lattice(ix, iy, k) < 0) {  // a seed in this cell
      const double rho = s.seed_radius;
      const double radius = rho * (0.75 + 0.25 * lattice(ix, iy, k + 1));
      const glm::dvec2 centre{fx + 0.5 + (0.5 - rho) * lattice(ix, iy, k + 2), fy + 0.5 + (0.5 - rho) * lattice(ix, iy, k + 3)};
      const glm::dvec2 e = q - centre;
      const double t2 = glm::dot(e, e) / (radius * radius);
      if (t2 < 1) {
        const double spread = double{s.seed_cells} * omega / radius;
        d.seed = 1.0 + double{s.seed_contrast} / (1.0 + spread * spread) * ((3 * t2 - 1) * (1 - t2));
      }
    }
  }
  return d;
}

void window_paint(const Window& window, glm::dvec2 uv, const UvFootprint& fp, const RenderFeatures& features,
                  PaneDetail& detail) {
  if (!features.paint || !window.paint) return;
  const PaintSample p = window.paint->layer().sample(uv, std::max(glm::length(fp.dx), glm::length(fp.dy)));
  detail.paint = p.coverage;
  detail.stain = p.stain;
}

double came_coverage(double d, double r, double w) {
  if (!(r > 0)) return 0.0;
  w = std::max(w, 1e-9);
  return std::clamp((std::min(d + r, 0.5 * w) - std::max(d - r, -0.5 * w)) / w, 0.0, 1.0);
}

double lead_profile(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return 1.0 - kLeadProfileDepth * s * s;
}

Xyz with_lead(const Xyz& glass, const Xyz& lead, double coverage, double s) {
  const double k = coverage * lead_profile(s), g = 1.0 - coverage;
  return {g * glass.x + k * lead.x, g * glass.y + k * lead.y, g * glass.z + k * lead.z};
}

double lobe_power(double x, double exponent) {
  if (!(x < 1)) return 0.0;  // V·L″ ≤ 0
  // ln(1 − x): a Taylor polynomial below kLobeSeriesLimit (truncation x⁷/7, 2e-9 of the value), where a
  // float log(1 − x) would lose the digits of x; above it the plain log is accurate enough.
  const double ln = x < kLobeSeriesLimit
                        ? -x * (1 + x * (1.0 / 2 + x * (1.0 / 3 + x * (1.0 / 4 + x * (1.0 / 5 + x / 6)))))
                        : std::log(1 - x);
  return std::exp(exponent * ln);
}

double pixel_radiance_scale(const PaneShading& s, double x, const RenderFeatures& features) {
  const double h = features.lobe ? lobe_power(x, s.exponent) : 0.0;
  return double{s.diffuse_weight} + double{s.lobe_weight} * h;
}

Xyz shade_pixel(const PaneShading& s, glm::dvec3 lprime, glm::dvec3 view_dir, const PaneDetail& detail,
                const RenderFeatures& features) {
  glm::dvec3 l = lprime;
  if (features.ripple) l = glm::normalize(lprime + double{s.ripple_amplitude} * detail.ripple);
  const glm::dvec3 d = view_dir - l;
  const double k = pixel_radiance_scale(s, 0.5 * glm::dot(d, d), features);
  double g[3] = {1, 1, 1};
  if (features.thickness_noise)
    for (int c = 0; c < 3; ++c) g[c] = std::exp(-double{s.tau[c]} * (detail.thickness_factor - 1.0));
  const double sky[3] = {features.sky ? double{s.sky[0]} : 0.0, features.sky ? double{s.sky[1]} : 0.0,
                         features.sky ? double{s.sky[2]} : 0.0};
  if (features.seeds)
    for (double& c : g) c *= detail.seed;
  if (features.paint && s.painted > 0)
    for (int c = 0; c < 3; ++c) g[c] *= std::exp(-double{s.paint_tau[c]} * detail.paint - double{s.stain_tau[c]} * detail.stain);
  return {g[0] * (double{s.direct[0]} * k + sky[0]), g[1] * (double{s.direct[1]} * k + sky[1]),
          g[2] * (double{s.direct[2]} * k + sky[2])};
}

}  // namespace vitrail
