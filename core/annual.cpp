#include "core/annual.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <numbers>

#include <glm/geometric.hpp>

#include "core/error.h"
#include "core/frame.h"
#include "core/illuminance.h"
#include "core/interior_light.h"
#include "core/parallel.h"
#include "core/perez_sky.h"
#include "core/polygon.h"
#include "core/glass_tables.h"
#include "core/sky_patches.h"
#include "core/sky_shares.h"
#include "core/sun_bins.h"

namespace vitrail {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

SampledSpectrum times(const SampledSpectrum& light, const SampledSpectrum& albedo) {
  SampledSpectrum s = light;
  for (std::size_t i = 0; i < s.value.size(); ++i) s.value[i] *= albedo.at(s.wavelength_nm[i]);
  return s;
}
SampledSpectrum d65_spectrum() {
  const SpectrumTable& d = cie_d65();
  return {d.wavelength_nm, d.value};
}


/// The sun table's bins for the ground points are this many times wider than the sunlit fractions'.
constexpr double kGroundBinFactor = 4.0;
/// The sky pattern's cells (SkyShares): the pattern is smooth but for the circumsolar peak, which the
/// 12° Tregenza patches do not resolve anyway.
constexpr double kSkyCellDeg = 3.0;
/// Rays per sky patch and pane for the open shares: kPatchRays² (stratified in the patch).
constexpr int kPatchRays = 2;
/// Sensors farther than this many pane diameters see the pane as a point (SensorGrid's far field).
constexpr double kSensorFarField = 8.0;

// ------------------------------------------------------------------------------------ one step's light

/// What arrives at the site at one step, reduced to what the year needs.
struct StepLight {
  glm::dvec3 sun{0, 0, 1};
  bool beam = false;
  double beam_lux = 0, dni_wm2 = 0, beam_uv = 0;  // normal to the beam
  UvSpectrum beam_uv_spectrum{};
  std::vector<double> beam_grid;                 // E_bn on the scene grid (for the carpet)
  std::optional<CieSky> sky;                     // the pattern (direct method only)
  bool sky_lit = false;                          // D_v > 0 with the sky on
  double dv = 0;                                 // D_v, lux
  int pattern_type = 0;
  std::optional<PerezParameters> perez;
  Enu pattern_sun;
  double sky_uv_per_lux = 0;                     // the sky light's UV W/m² per lux
  UvSpectrum sky_uv_per_lux_spectrum{};
  // Ground: illuminance and UV per unit ground_sun (beam) and per unit ground_sky (sky).
  double ground_beam_lux = 0, ground_sky_lux = 0;
  UvSpectrum ground_beam_uv{}, ground_sky_uv{};
  bool lit() const { return beam || sky_lit || ground_sky_lux > 0; }
};

StepLight step_light(const SkyChoice& choice, const Scene& scene, const WavelengthGrid& grid, const SolarPosition& sun,
                     Instant t, bool build_pattern) {
  StepLight L;
  const SkyConditions c = sky_conditions(choice, scene.fidelity, sun, t, build_pattern);
  L.pattern_type = c.pattern_type;
  L.perez = c.perez;
  L.pattern_sun = sun.sun;
  L.sun = glm::normalize(glm::dvec3{sun.sun.east, sun.sun.north, sun.sun.up});
  const SampledSpectrum& albedo = scene.site.albedo;
  const double sin_h = std::max(0.0, L.sun.z);
  if (!c.direct_normal.value.empty() && sin_h > 0) {
    L.beam = true;
    L.beam_lux = c.direct_normal_lux;
    L.dni_wm2 = integrate_trapezoid(c.direct_normal, c.direct_normal.wavelength_nm.front(), c.direct_normal.wavelength_nm.back());
    L.beam_uv_spectrum = uv_samples(c.direct_normal);
    L.beam_uv = uv_total(L.beam_uv_spectrum);
    L.beam_grid = grid.project([&](double nm) { return c.direct_normal.at(nm); });
    L.ground_beam_lux = sin_h * photometric(times(c.direct_normal, albedo));
    for (int k = 0; k < kUvNodes; ++k)
      L.ground_beam_uv[static_cast<std::size_t>(k)] = sin_h * L.beam_uv_spectrum[static_cast<std::size_t>(k)] * albedo.at(uv_nm(k));
  }
  if (c.diffuse_horizontal_lux > 0) {
    // The sky's spectral shape per lux of it (D65 when the sky gives none), as frame.cpp takes it.
    const SampledSpectrum shape = c.sky_shape.value.empty() ? d65_spectrum() : c.sky_shape;
    const double y = photometric(shape);
    if (y > 0) {
      const UvSpectrum u = uv_samples(shape);
      for (int k = 0; k < kUvNodes; ++k) L.sky_uv_per_lux_spectrum[static_cast<std::size_t>(k)] = u[static_cast<std::size_t>(k)] / y;
      L.sky_uv_per_lux = uv_total(L.sky_uv_per_lux_spectrum);
      const double dv = c.diffuse_horizontal_lux;
      L.ground_sky_lux = dv * photometric(times(shape, albedo)) / y;
      for (int k = 0; k < kUvNodes; ++k)
        L.ground_sky_uv[static_cast<std::size_t>(k)] = dv * L.sky_uv_per_lux_spectrum[static_cast<std::size_t>(k)] * albedo.at(uv_nm(k));
    }
    if (c.sky) L.sky = c.sky;
    L.sky_lit = scene.fidelity.sky != SkyModel::off;
    L.dv = c.diffuse_horizontal_lux;
  }
  return L;
}

// ------------------------------------------------------------------------------------ the scene's classes

/// Panes grouped by what their light depends on besides visibility: facing and glass.
struct Classes {
  std::vector<glm::dvec3> facing;           // distinct outward normals
  std::vector<std::string> glass_id;        // distinct glasses
  std::vector<GlassTables> glass;
  std::vector<std::size_t> pane_facing, pane_glass;
};

}  // namespace

YearSeries compute_year(const Scene& scene, const YearOptions& o, YearStats* stats) {
  if (o.step < std::chrono::minutes{1} || o.step > std::chrono::hours{1})
    throw InputError("--step: the year takes steps from 1 min to 1 h");
  if (!(o.sun_bin_deg > 0 && o.sun_bin_deg <= 10)) throw InputError("--sun-bin: expected degrees in (0, 10]");
  if (o.shard_count < 1 || o.shard_index < 0 || o.shard_index >= o.shard_count) throw InputError("--shard: expected I/N with 0 <= I < N");
  YearStats local_stats;
  YearStats& st = stats ? *stats : local_stats;
  st = {};

  FrameOptions fo;
  fo.optics = o.optics;
  fo.sky = o.sky;
  const FramePipeline pipe(scene, fo);
  const Occlusion& occ = pipe.occlusion();
  const SceneOptics& optics = pipe.optics();
  const WavelengthGrid& grid = optics.grid();
  const Zone zone = Zone::parse(scene.site.zone);
  const std::size_t panes = scene.panes.size();

  YearSeries y;
  y.scene = scene.file.string();
  y.sky = o.sky.to_string();
  y.zone = zone.name();
  y.year = o.year;
  y.step = o.step;
  for (const Window& w : scene.windows) y.window_id.push_back(w.name);
  for (const Pane& p : scene.panes) {
    y.pane_id.push_back(p.id);
    y.pane_glass.push_back(p.glass);
    y.pane_window.push_back(scene.windows[static_cast<std::size_t>(p.window)].name);
    y.pane_area_m2.push_back(std::abs(signed_area(p.polygon)));
  }

  // Classes: facing × glass.
  Classes cl;
  for (std::size_t i = 0; i < panes; ++i) {
    const glm::dvec3 n = occ.normal(i);
    auto f = std::find(cl.facing.begin(), cl.facing.end(), n);
    if (f == cl.facing.end()) f = cl.facing.insert(cl.facing.end(), n);
    cl.pane_facing.push_back(static_cast<std::size_t>(f - cl.facing.begin()));
    auto g = std::find(cl.glass_id.begin(), cl.glass_id.end(), scene.panes[i].glass);
    if (g == cl.glass_id.end()) {
      g = cl.glass_id.insert(cl.glass_id.end(), scene.panes[i].glass);
      cl.glass.push_back(glass_tables(find_glass(scene.panes[i].glass), optics.glass(i), grid, o.optics));
    }
    cl.pane_glass.push_back(static_cast<std::size_t>(g - cl.glass_id.begin()));
  }
  const std::size_t facings = cl.facing.size(), glasses = cl.glass_id.size(), nodes = grid.size();

  // The year's days and steps.
  struct DayPlan {
    CivilDate date;
    Interval span;
    std::size_t first_step = 0;
    int steps = 0;
  };
  std::vector<DayPlan> plan;
  std::vector<Instant> instants;
  for (CivilDate d{o.year, 1, 1}; d.year == o.year; d = next_day(d)) {
    DayPlan p;
    p.date = d;
    p.span = local_day(d, zone);
    p.first_step = instants.size();
    for (Instant t = p.span.begin; t < p.span.end; t += o.step) instants.push_back(t);
    p.steps = static_cast<int>(instants.size() - p.first_step);
    plan.push_back(p);
  }
  std::vector<std::size_t> mine;
  for (std::size_t d = 0; d < plan.size(); ++d)
    if (static_cast<int>(d % static_cast<std::size_t>(o.shard_count)) == o.shard_index) mine.push_back(d);

  // The sun at every step of the year (the bins need every shard's suns).
  const auto t_sun = Clock::now();
  const bool coefficients = o.method == YearMethod::coefficients;
  const bool all_year = coefficients;
  std::vector<SolarPosition> sun(instants.size());
  std::vector<std::uint8_t> needed(instants.size(), all_year ? 1 : 0);
  for (std::size_t d : mine)
    for (int k = 0; k < plan[d].steps; ++k) needed[plan[d].first_step + static_cast<std::size_t>(k)] = 1;
  parallel_for(instants.size(), [&](std::size_t i) {
    if (needed[i]) sun[i] = pipe.solar().position(instants[i]);
  });
  st.sun_positions = static_cast<std::size_t>(std::count(needed.begin(), needed.end(), std::uint8_t{1}));

  // Coefficients: the sun bins of the whole year, evaluated where this shard's days need them: the
  // sunlit fractions on bins of sun_bin_deg with the disk's centre only (the bin is wider than the
  // disk), the ground points' sun on bins kGroundBinFactor times as wide (the ground's share of a pane's
  // light is small and its shadow edges are not resolved by its points anyway).
  SunTable sunlit_table, ground_table;
  std::vector<glm::dvec3> dirs;
  std::vector<std::size_t> wanted;
  if (coefficients) {
    dirs.resize(instants.size());
    for (std::size_t i = 0; i < instants.size(); ++i) dirs[i] = {sun[i].sun.east, sun[i].sun.north, sun[i].sun.up};
    for (std::size_t d : mine)
      for (int k = 0; k < plan[d].steps; ++k) wanted.push_back(plan[d].first_step + static_cast<std::size_t>(k));
    sunlit_table = sun_table(occ, dirs, wanted, o.sun_bin_deg, {1, true, false});
    ground_table = sun_table(occ, dirs, wanted, o.sun_bin_deg * kGroundBinFactor, {1, false, true});
    st.sun_bins = sunlit_table.evaluated + ground_table.evaluated;
  }
  st.seconds_sun_table = seconds_since(t_sun);

  // Coefficients: each pane's open share of each sky patch, traced once.
  const SkyPatches patches;
  constexpr std::size_t P = SkyPatches::kCount;
  std::vector<float> open_share;  // [pane * P + p]
  if (coefficients) {
    // kPatchRays² rays per patch in front of the pane, from its sample points in turn; a patch with
    // none in front (it straddles the pane's plane at a grazing angle) counts as open.
    open_share.assign(panes * P, 1.0f);
    std::vector<std::vector<glm::dvec3>> patch_dirs(P);
    for (std::size_t p = 0; p < P; ++p) patch_dirs[p] = patches.directions(p, kPatchRays, 0x5eed);
    parallel_for(panes, [&](std::size_t i) {
      const glm::dvec3 n = occ.normal(i);
      std::vector<glm::dvec3> dirs;
      std::vector<std::size_t> owner;
      for (std::size_t p = 0; p < P; ++p)
        for (const glm::dvec3& d : patch_dirs[p])
          if (glm::dot(d, n) > 0) {
            dirs.push_back(d);
            owner.push_back(p);
          }
      const std::vector<bool> open = occ.open_directions(i, dirs);
      std::array<int, P> n_open{}, n_all{};
      for (std::size_t k = 0; k < dirs.size(); ++k) {
        ++n_all[owner[k]];
        if (open[k]) ++n_open[owner[k]];
      }
      for (std::size_t p = 0; p < P; ++p)
        if (n_all[p] > 0) open_share[i * P + p] = static_cast<float>(n_open[p]) / static_cast<float>(n_all[p]);
    });
  }

  // Per window: glass area, and the carpet's sky and ground-sky weights.
  const std::size_t windows = scene.windows.size();
  std::vector<double> window_area(windows, 0.0), window_ground_sky(windows, 0.0);
  std::vector<std::array<double, P>> window_sky(windows);
  for (auto& a : window_sky) a.fill(0.0);
  std::vector<std::size_t> window_facing(windows, 0);
  for (std::size_t i = 0; i < panes; ++i) {
    const auto w = static_cast<std::size_t>(scene.panes[i].window);
    const double a = y.pane_area_m2[i], th = cl.glass[cl.pane_glass[i]].luminous_hemispherical;
    window_area[w] += a;
    window_facing[w] = cl.pane_facing[i];
    window_ground_sky[w] += a * occ.ground_sky(i) * th;
    if (coefficients)
      for (std::size_t p = 0; p < P; ++p) window_sky[w][p] += a * open_share[i * P + p] * th;
  }

  // The facing × glass pairs the scene has (the transmitted sky UV is summed per pair).
  std::vector<std::pair<std::size_t, std::size_t>> classes;
  std::vector<std::size_t> pane_class(panes);
  for (std::size_t i = 0; i < panes; ++i) {
    const std::pair<std::size_t, std::size_t> fg{cl.pane_facing[i], cl.pane_glass[i]};
    auto it = std::find(classes.begin(), classes.end(), fg);
    if (it == classes.end()) it = classes.insert(classes.end(), fg);
    pane_class[i] = static_cast<std::size_t>(it - classes.begin());
  }
  SkyShares sky_shares(patches, cl.facing, kSkyCellDeg);

  // The floor sensors (docs/year.md "Floor sensors"): interior_light.h's grid with each sensor's Ω⊥
  // of every pane; for the coefficients also a sun table per sensor: per sun bin (the panes' bins) the
  // pane whose beam reaches the sensor along the bin's direction, or −1.
  const auto t_sensors = Clock::now();
  std::unique_ptr<InteriorReference> reference;
  std::unique_ptr<SensorGrid> sensor_grid;
  std::vector<std::size_t> sensor_bin;  // per instant: the bin (kNoBin: sun down or not this run's)
  std::vector<int> sensor_pane;         // [bin * sensors + s]
  if (scene.interior && o.sensor_grid_m) {
    reference = std::make_unique<InteriorReference>(scene);
    // The coefficients take the clustered sky term: a pane or cluster of panes farther than 8 of its
    // diameters is one point-form term (interior_light.h SensorGrid); the reference path is exact.
    sensor_grid = std::make_unique<SensorGrid>(*reference, floor_sensors(*reference, *o.sensor_grid_m, o.sensor_height_m),
                                               coefficients ? kSensorFarField : 0.0);
    y.sensor_grid_m = *o.sensor_grid_m;
    y.sensor_height_m = o.sensor_height_m;
    for (const Sensor& sn : sensor_grid->sensors()) y.sensor_position.push_back({sn.position.x, sn.position.y, sn.position.z});
    st.seconds_sensor_grid = seconds_since(t_sensors);
    if (coefficients) {
      const SunBins bins = bin_suns(dirs, o.sun_bin_deg);
      sensor_bin.assign(instants.size(), kNoBin);
      std::vector<std::uint8_t> used(bins.direction.size(), 0);
      for (std::size_t i : wanted)
        if (dirs[i].z > 0) used[sensor_bin[i] = bins.index.at(bins.key(dirs[i]))] = 1;
      std::vector<std::size_t> lit_bins;
      for (std::size_t b = 0; b < used.size(); ++b)
        if (used[b]) lit_bins.push_back(b);
      const std::size_t ns = y.sensors();
      sensor_pane.assign(bins.direction.size() * ns, -1);
      parallel_for(lit_bins.size() * ns, [&](std::size_t k) {
        const std::size_t b = lit_bins[k / ns], i = k % ns;
        const Sensor& sn = sensor_grid->sensors()[i];
        if (glm::dot(sn.normal, bins.direction[b]) > 0) sensor_pane[b * ns + i] = reference->sunlit_pane(sn.position, bins.direction[b]);
      });
      st.sensor_sun_bins = lit_bins.size();
    }
  }
  const std::size_t sensors = y.sensors();
  st.sensors = sensors;
  st.seconds_sensors = seconds_since(t_sensors);
  // The split-flux estimate's illuminance per unit of transmitted luminous flux (pane_lighting.cpp
  // interior_totals, its Y channel): ρ̄ / (A (1 − ρ̄)).
  const double bounce_per_lm = [&] {
    if (!scene.interior) return 0.0;
    const double a = scene.interior->area_m2, r = scene.interior->mean_reflectance[1];
    return a > 0 && r < 1 ? r / (a * (1 - r)) : 0.0;
  }();

  // The days.
  y.days.resize(mine.size());
  y.cells.assign(mine.size() * panes, PaneDay{});
  y.carpet.assign(windows, std::vector<std::vector<float>>(mine.size()));
  y.sensor_cells.assign(mine.size() * sensors, SensorDay{});
  std::vector<double> day_radiance(sensors && coefficients ? panes * mine.size() : 0);  // [pane * days + day]
  const double hours = std::chrono::duration<double, std::ratio<3600>>(o.step).count();
  const auto t_days = Clock::now();
  std::atomic<std::size_t> done{0};
  std::atomic<std::size_t> lit_steps{0};
  parallel_for(mine.size(), [&](std::size_t di) {
    const DayPlan& dp = plan[mine[di]];
    YearSeries::Day& day = y.days[di];
    day.date = dp.date;
    day.first = dp.span.begin;
    day.steps = dp.steps;
    const SunEvents ev = sun_events(dp.span, pipe.solar());
    const LocalTime midnight{days_from_civil(dp.date).time_since_epoch()};
    const auto local_hours = [&](Instant t) { return std::chrono::duration<double, std::ratio<3600>>(zone.to_local(t) - midnight).count(); };
    if (!ev.sunrises.empty()) day.sunrise_h = local_hours(ev.sunrises.front());
    if (!ev.sunsets.empty()) day.sunset_h = local_hours(ev.sunsets.back());
    for (auto& c : y.carpet) c[di].assign(static_cast<std::size_t>(dp.steps), 0.0f);
    PaneDay* cells = &y.cells[di * panes];
    SensorDay* scells = sensors ? &y.sensor_cells[di * sensors] : nullptr;
    // Coefficients with sensors: per pane the day's transmitted beam (lux h · per m² of glass) and the
    // incident sky and ground light (lux h), for the sensors' sky term and the interreflection.
    std::vector<double> pane_beam_t(panes, 0.0), pane_diffuse_in(panes, 0.0);
    std::vector<double> beam_tv(facings * glasses, 0.0);  // the beam after the glass, lux normal to it

    // Day sums of the sky through the patches (coefficients): per facing, lux h, UV W h, and per
    // facing × glass the transmitted UV; and of the ground's sky part.
    std::vector<double> b_lux(facings * P, 0.0), b_uv(facings * P, 0.0), b_tuv(classes.size() * P, 0.0);
    double g_lux = 0, g_uv = 0;
    std::vector<double> g_tuv(glasses, 0.0);
    std::vector<double> dir_tuv(facings * glasses), dir_tv(facings * glasses), cos_f(facings);
    std::vector<double> sky_tuv(glasses), gb_tuv(glasses), gs_tuv(glasses);
    std::vector<double> row(std::max<std::size_t>(nodes, kUvNodes));
    std::vector<double> b(facings * P);
    std::vector<double> win(windows);
    PaneSpectra spectra;
    for (int k = 0; k < dp.steps; ++k) {
      const std::size_t si = dp.first_step + static_cast<std::size_t>(k);
      const StepLight L = step_light(o.sky, scene, grid, sun[si], instants[si], !coefficients);
      if (!L.lit()) continue;
      lit_steps.fetch_add(1, std::memory_order_relaxed);
      // Per facing × glass: the beam's transmitted UV and light per unit sunlit area, normal to the pane.
      for (std::size_t f = 0; f < facings; ++f) cos_f[f] = L.beam ? std::max(0.0, glm::dot(cl.facing[f], L.sun)) : 0.0;
      for (std::size_t g = 0; g < glasses; ++g) {
        const GlassTables& gt = cl.glass[g];
        sky_tuv[g] = uv_dot(L.sky_uv_per_lux_spectrum, gt.uv_hemispherical.data());
        gb_tuv[g] = uv_dot(L.ground_beam_uv, gt.uv_hemispherical.data());
        gs_tuv[g] = uv_dot(L.ground_sky_uv, gt.uv_hemispherical.data());
        for (std::size_t f = 0; f < facings; ++f) {
          double tuv = 0, tv = 0;
          if (cos_f[f] > 0) {
            if (coefficients) {
              glass_table_at(gt.uv, kUvNodes, cos_f[f], row.data());
              tuv = uv_dot(L.beam_uv_spectrum, row.data());
              glass_table_at(gt.vis, nodes, cos_f[f], row.data());
            } else {
              const Incidence inc = Incidence::from_cosine(std::min(1.0, cos_f[f]));
              evaluate_pane(gt.uv_glass, inc, o.optics, spectra);
              tuv = uv_dot(L.beam_uv_spectrum, spectra.transmittance.data());
              evaluate_pane(gt.grid_glass, inc, o.optics, spectra);
              std::copy(spectra.transmittance.begin(), spectra.transmittance.end(), row.begin());
            }
            for (std::size_t n = 0; n < nodes; ++n) tv += L.beam_grid[n] * row[n] * grid.weights()[n].y;
            tv *= kMaxLuminousEfficacy;
          }
          beam_tv[f * glasses + g] = tv;
          dir_tuv[f * glasses + g] = tuv * cos_f[f];
          dir_tv[f * glasses + g] = tv * cos_f[f];
        }
      }
      // The sky: per pane exact (direct) or per facing per patch (coefficients).
      std::vector<PaneVisibility> vis;
      if (!coefficients && (L.beam || L.sky)) vis = occ.evaluate(Enu{L.sun.x, L.sun.y, L.sun.z}, L.sky ? &*L.sky : nullptr);
      std::fill(win.begin(), win.end(), 0.0);
      if (coefficients && L.sky_lit) {
        const std::shared_ptr<const std::vector<float>> beta = sky_shares.get(L.pattern_type, L.perez, L.pattern_sun);
        const double dv = L.dv;
        for (std::size_t f = 0; f < facings; ++f)
          for (std::size_t p = 0; p < P; ++p) {
            const double lux = dv * (*beta)[f * P + p];  // this patch's share of the facing's sky
            b[f * P + p] = lux;
            b_lux[f * P + p] += lux * hours;
            b_uv[f * P + p] += lux * L.sky_uv_per_lux * hours;
          }
        for (std::size_t c = 0; c < classes.size(); ++c) {
          const double t = sky_tuv[classes[c].second] * hours;
          const double* bf = &b[classes[c].first * P];
          double* out = &b_tuv[c * P];
          for (std::size_t p = 0; p < P; ++p) out[p] += bf[p] * t;
        }
        for (std::size_t w = 0; w < windows; ++w) {
          double s = 0;
          for (std::size_t p = 0; p < P; ++p) s += b[window_facing[w] * P + p] * window_sky[w][p];
          win[w] += s;
        }
      }
      g_lux += L.ground_sky_lux * hours;
      g_uv += uv_total(L.ground_sky_uv) * hours;
      for (std::size_t g = 0; g < glasses; ++g) g_tuv[g] += gs_tuv[g] * hours;
      for (std::size_t w = 0; w < windows; ++w) win[w] += window_ground_sky[w] * L.ground_sky_lux;

      const bool sunshine = L.beam && L.dni_wm2 >= kSunshineDni;
      const double beam_ground_uv = uv_total(L.ground_beam_uv);
      // Without a beam the coefficients' panes get nothing per step (their sky is summed per day).
      for (std::size_t i = 0; i < ((coefficients && !L.beam) ? 0 : panes); ++i) {
        const std::size_t f = cl.pane_facing[i], g = cl.pane_glass[i], c = f * glasses + g;
        double s = 0, gs = 0, sky = 0;
        if (coefficients) {
          s = sunlit_table.at(si, i);
          if (s == kSunBehind) s = cos_f[f] > 0 ? occ.sunlit_fraction(i, Enu{L.sun.x, L.sun.y, L.sun.z}, 1) : 0.0;
          gs = ground_table.at(si, i);
        } else if (!vis.empty()) {
          s = vis[i].sunlit_fraction;
          gs = vis[i].ground_sun;
          sky = vis[i].sky_illuminance_lux;
        }
        if (!L.beam) s = gs = 0;
        PaneDay& cell = cells[i];
        const double direct = s * L.beam_lux * cos_f[f];
        const double ground = gs * L.ground_beam_lux;
        cell.luminous_exposure_lxh += (direct + ground + sky) * hours;
        cell.uv_exposure_wh_m2 += (s * cos_f[f] * L.beam_uv + gs * beam_ground_uv + sky * L.sky_uv_per_lux) * hours;
        cell.transmitted_uv_wh_m2 += (s * dir_tuv[c] + gs * gb_tuv[g] + sky * sky_tuv[g]) * hours;
        if (sunshine && cos_f[f] > 0) cell.direct_sun_hours += s * hours;
        const double th = cl.glass[g].luminous_hemispherical;
        win[static_cast<std::size_t>(scene.panes[i].window)] += y.pane_area_m2[i] * (s * dir_tv[c] + (ground + sky) * th);
        pane_beam_t[i] += s * dir_tv[c] * hours;
        pane_diffuse_in[i] += ground * hours;
      }
      if (sensors && coefficients && L.beam && sensor_bin[si] != kNoBin) {
        // The sun at each sensor: its bin's pane, that pane's beam after its glass at this step, × cos.
        const int* sp = &sensor_pane[sensor_bin[si] * sensors];
        for (std::size_t j = 0; j < sensors; ++j) {
          if (sp[j] < 0) continue;
          const auto i = static_cast<std::size_t>(sp[j]);
          const double cos_s = std::max(0.0, glm::dot(sensor_grid->sensors()[j].normal, L.sun));
          const double e = beam_tv[cl.pane_facing[i] * glasses + cl.pane_glass[i]] * cos_s;
          scells[j].direct_lxh += e * hours;
          if (sunshine && e > 0) scells[j].direct_sun_hours += hours;
        }
      } else if (sensors && !coefficients) {
        // The reference: the frame's InteriorLighting and SensorGrid::evaluate at this instant (a point sun).
        const Frame fr = pipe.at(instants[si]);
        const std::vector<SensorLight> light = sensor_grid->evaluate(*fr.lighting.interior, 1);
        for (std::size_t j = 0; j < sensors; ++j) {
          SensorDay& c = scells[j];
          c.direct_lxh += kMaxLuminousEfficacy * light[j].direct.y * hours;
          c.sky_lxh += kMaxLuminousEfficacy * light[j].sky.y * hours;
          c.interreflected_lxh += kMaxLuminousEfficacy * light[j].interreflected.y * hours;
          if (sunshine && light[j].direct.y > 0) c.direct_sun_hours += hours;
        }
      }
      for (std::size_t w = 0; w < windows; ++w)
        y.carpet[w][di][static_cast<std::size_t>(k)] = window_area[w] > 0 ? static_cast<float>(win[w] / window_area[w]) : 0.0f;
    }
    // The day's sky through the coefficients, and the ground's sky part.
    for (std::size_t i = 0; i < panes; ++i) {
      const std::size_t f = cl.pane_facing[i], g = cl.pane_glass[i];
      PaneDay& cell = cells[i];
      const double gsky = occ.ground_sky(i);
      cell.luminous_exposure_lxh += gsky * g_lux;
      cell.uv_exposure_wh_m2 += gsky * g_uv;
      cell.transmitted_uv_wh_m2 += gsky * g_tuv[g];
      pane_diffuse_in[i] += gsky * g_lux;
      if (!coefficients) continue;
      const float* share = &open_share[i * P];
      double lux = 0, uv = 0, tuv = 0;
      const double* bl = &b_lux[f * P];
      const double* bu = &b_uv[f * P];
      const double* bt = &b_tuv[pane_class[i] * P];
      for (std::size_t p = 0; p < P; ++p) {
        lux += share[p] * bl[p];
        uv += share[p] * bu[p];
        tuv += share[p] * bt[p];
      }
      cell.luminous_exposure_lxh += lux;
      cell.uv_exposure_wh_m2 += uv;
      cell.transmitted_uv_wh_m2 += tuv;
      pane_diffuse_in[i] += lux;
    }
    if (sensors && coefficients) {
      // Linear in the day's light: each pane's transmitted sky and ground radiance summed over the day,
      // E T_h / π (lux h per sr, as InteriorLighting::pane_sky), for the sensors' sky term after the
      // days; the interreflection from the day's transmitted flux.
      double flux = 0;
      for (std::size_t i = 0; i < panes; ++i) {
        const double et = pane_diffuse_in[i] * cl.glass[cl.pane_glass[i]].luminous_hemispherical;
        day_radiance[i * mine.size() + di] = et / std::numbers::pi;
        flux += y.pane_area_m2[i] * (pane_beam_t[i] + et);
      }
      for (std::size_t j = 0; j < sensors; ++j) scells[j].interreflected_lxh = flux * bounce_per_lm;
    }
    const std::size_t n = done.fetch_add(1) + 1;
    if (o.progress) o.progress(n, mine.size());
  });
  // The sensors' sky (coefficients): Σ_pane Ω⊥(sensor, pane) × the pane's day of transmitted radiance,
  // for every day at once (per sensor and day the same sum in pane order, whatever days the run holds).
  const std::size_t nd = mine.size();
  // Through the grid's sky terms (a pane or a cluster of panes, its area-weighted mean radiance).
  const std::vector<double> node_radiance = coefficients && sensors ? sensor_grid->node_means(day_radiance, nd) : std::vector<double>{};
  parallel_for(sensors, [&](std::size_t j) {
    if (coefficients) {
      std::vector<double> sky(nd, 0.0);
      for (const SensorGrid::SkyTerm& t : sensor_grid->sky_terms(j)) {
        const double f = t.factor;
        const double* r = &node_radiance[t.node * nd];
        for (std::size_t d = 0; d < nd; ++d) sky[d] += f * r[d];
      }
      for (std::size_t d = 0; d < nd; ++d) y.sensor_cells[d * sensors + j].sky_lxh = sky[d];
    }
    for (std::size_t d = 0; d < nd; ++d) {
      SensorDay& c = y.sensor_cells[d * sensors + j];
      c.luminous_exposure_lxh = c.direct_lxh + c.sky_lxh + c.interreflected_lxh;
    }
  });
  st.steps = 0;
  for (std::size_t d : mine) st.steps += static_cast<std::size_t>(plan[d].steps);
  st.lit_steps = lit_steps.load();
  st.seconds_days = seconds_since(t_days);
  return y;
}

}  // namespace vitrail
