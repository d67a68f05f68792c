// The interior's CPU side (docs/performance.md "Interior", docs/interior.md "Accuracy and cost"):
// the floor sensor grid per instant and its set-up, and, with --accuracy, the error of the real-time
// sky term (one source per window) against the exact per-pane form factors.
//   build/release/tests/bench/bench_interior --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//   build/release/tests/bench/bench_interior --accuracy
//   build/release/tests/bench/bench_interior --bounce 64   (the split-flux against the bounce reference)
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>

#include <glm/geometric.hpp>

#include "core/bounce_reference.h"
#include "core/civil_time.h"
#include "core/data_path.h"
#include "core/frame.h"
#include "core/interior_light.h"
#include "core/parallel.h"
#include "tests/bench/bench_main.h"

namespace vitrail {
namespace {

struct Setup {
  Scene scene = load_scene(data_dir() / "scenes" / "st-vitus.toml");
  FramePipeline pipeline{scene};
  Frame frame = pipeline.at(parse_iso8601("2026-06-21T13:00:00", Zone::parse(scene.site.zone)));
  InteriorReference reference{scene};
};
Setup& setup() {
  static Setup s;
  return s;
}

// Per instant: every sensor's direct light (rays toward `samples` disk directions) and sky (cached
// per-pane factors). Arg: grid spacing in cm.
void BM_SensorGridInstant(benchmark::State& state) {
  Setup& s = setup();
  const SensorGrid grid(s.reference, floor_sensors(s.reference, state.range(0) / 100.0, 0.0));
  for (auto _ : state) benchmark::DoNotOptimize(grid.evaluate(*s.frame.lighting.interior, 4));
  state.counters["sensors"] = static_cast<double>(grid.sensors().size());
}
BENCHMARK(BM_SensorGridInstant)->Arg(50)->Arg(100)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

// The knob lobe_spread (docs/interior.md "Textured glass"): one instant of the 0.5 m grid with the
// balanced 4 sun-disk samples, Arg 1: textured glass spreads (every bundled antique glass; 64 lobe
// directions per distinct exponent), Arg 0: off, every pane imaged sharply. Compare with
//   --benchmark_filter=BM_LobeSpread --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true
struct LobeOff {
  Scene scene = [] {
    Scene s = setup().scene;
    s.fidelity.lobe_spread = false;
    return s;
  }();
  InteriorReference reference{scene};
};
LobeOff& lobe_off() {
  static LobeOff s;
  return s;
}
void BM_LobeSpread(benchmark::State& state) {
  Setup& s = setup();
  const InteriorReference& ref = state.range(0) ? s.reference : lobe_off().reference;
  const SensorGrid grid(ref, floor_sensors(ref, 0.5, 0.0));
  for (auto _ : state) benchmark::DoNotOptimize(grid.evaluate(*s.frame.lighting.interior, 4));
  state.counters["sensors"] = static_cast<double>(grid.sensors().size());
}
BENCHMARK(BM_LobeSpread)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

// Once per grid: the sensors and their per-pane sky factors.
void BM_SensorGridSetup(benchmark::State& state) {
  Setup& s = setup();
  for (auto _ : state) benchmark::DoNotOptimize(SensorGrid(s.reference, floor_sensors(s.reference, state.range(0) / 100.0, 0.0)));
}
BENCHMARK(BM_SensorGridSetup)->Arg(50)->Arg(100)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->Iterations(3);
// The same with the exact sky term (far_field 0: Lambert's polygon for every pane, the reference).
void BM_SensorGridSetupExact(benchmark::State& state) {
  Setup& s = setup();
  for (auto _ : state)
    benchmark::DoNotOptimize(SensorGrid(s.reference, floor_sensors(s.reference, state.range(0) / 100.0, 0.0), 0.0));
}
BENCHMARK(BM_SensorGridSetupExact)->Arg(100)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->Iterations(1);

// Once per scene: the renderer's tessellation and per-vertex sky factors (gpu::InteriorOptions
// max_edge_m). Arg: the edge bound in dm.
void BM_InteriorGeometry(benchmark::State& state) {
  Setup& s = setup();
  const std::vector<InteriorWindow> windows = interior_windows(s.scene);
  for (auto _ : state) benchmark::DoNotOptimize(build_interior_geometry(s.scene, windows, state.range(0) / 10.0));
}
BENCHMARK(BM_InteriorGeometry)->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->Iterations(3);

int accuracy_table() {
  Setup& s = setup();
  const InteriorLighting& light = *s.frame.lighting.interior;
  const SensorGrid grid(s.reference, floor_sensors(s.reference, 0.5, 0.0), 0.0);  // exact, per pane
  const std::vector<SensorLight> exact = grid.evaluate(light, 4);
  // The clustered sky term (SensorGrid's default, kSensorClusterFarField) and other criteria against
  // the exact per-pane form factors: per sensor sky (Y) relative error.
  for (const double ff : {4.0, 6.0, kSensorClusterFarField, 12.0}) {
    const SensorGrid clustered(s.reference, grid.sensors(), ff);
    const std::vector<SensorLight> c = clustered.evaluate(light, 1);
    std::vector<double> e;
    for (std::size_t i = 0; i < exact.size(); ++i)
      if (exact[i].sky.y > 0) e.push_back(std::abs(c[i].sky.y - exact[i].sky.y) / exact[i].sky.y);
    std::sort(e.begin(), e.end());
    if (e.empty()) return 1;
    std::printf("| St. Vitus floor, 21 June 13:00, %zu sensors at 0.5 m | sky, clustered far_field %.0f%s vs every pane exact | "
                "median %.3f %% | p95 %.3f %% | max %.3f %% | terms per sensor %.1f (exact %.1f) |\n",
                e.size(), ff, ff == kSensorClusterFarField ? " (default)" : "", 100 * e[e.size() / 2],
                100 * e[e.size() * 95 / 100], 100 * e.back(),
                static_cast<double>(clustered.term_count()) / static_cast<double>(clustered.sensors().size()),
                static_cast<double>(grid.term_count()) / static_cast<double>(grid.sensors().size()));
  }
  const auto& windows = s.reference.windows();
  std::vector<double> err;
  for (std::size_t i = 0; i < exact.size(); ++i) {
    const Sensor& p = grid.sensors()[i];
    double approx = 0;
    for (std::size_t w = 0; w < windows.size(); ++w) {
      if (!(glm::dot(p.position - windows[w].center, windows[w].n) < 0)) continue;
      std::vector<glm::dvec3> outline;
      for (glm::dvec2 q : windows[w].outline) outline.push_back(windows[w].to_world(q));
      approx += light.window_sky[w].y * projected_solid_angle(p.position, p.normal, outline);
    }
    if (exact[i].sky.y > 0) err.push_back(std::abs(approx - exact[i].sky.y) / exact[i].sky.y);
  }
  std::sort(err.begin(), err.end());
  if (err.empty()) return 1;
  std::printf("| St. Vitus floor, 21 June 13:00, %zu sensors at 0.5 m | sky, one source per window vs every pane | "
              "median %.2f %% | p95 %.2f %% | max %.2f %% |\n",
              err.size(), 100 * err[err.size() / 2], 100 * err[err.size() * 95 / 100], 100 * err.back());
  // lobe_spread off (every pane sharp) against on (the reference), the direct light of the same
  // sensors at 16 sun-disk samples: per sensor relative to the grid's brightest direct light, and the
  // direct flux over the grid.
  const SensorGrid off_grid(lobe_off().reference, grid.sensors());
  const std::vector<SensorLight> on = grid.evaluate(light, 16), off = off_grid.evaluate(light, 16);
  double peak = 0, flux_on = 0, flux_off = 0;
  for (const SensorLight& l : on) peak = std::max(peak, l.direct.y);
  std::vector<double> derr;
  for (std::size_t i = 0; i < on.size(); ++i) {
    flux_on += on[i].direct.y;
    flux_off += off[i].direct.y;
    if (on[i].direct.y > 0 || off[i].direct.y > 0) derr.push_back(std::abs(off[i].direct.y - on[i].direct.y) / peak);
  }
  std::sort(derr.begin(), derr.end());
  if (derr.empty() || !(peak > 0)) return 1;
  // Fewer lobe directions (balanced has 64 per distinct exponent, 4 sun-disk samples) against 256, the
  // direct light of the 1 m grid: per sensor relative to the brightest, and the grid's direct flux.
  {
    const std::vector<Sensor> coarse = floor_sensors(s.reference, 1.0, 0.0);
    const auto direct_of = [&](int lobe) {
      const InteriorReference::SunDirections dirs = s.reference.sun_directions(light, 4, lobe);
      std::vector<double> e(coarse.size());
      parallel_for(coarse.size(), [&](std::size_t i) { e[i] = s.reference.direct(coarse[i].position, coarse[i].normal, light, dirs).y; });
      return e;
    };
    const std::vector<double> ref = direct_of(256);
    const double top = *std::max_element(ref.begin(), ref.end());
    double fref = 0;
    for (double v : ref) fref += v;
    for (const int lobe : {8, 16, 32, 64}) {
      const std::vector<double> e = direct_of(lobe);
      std::vector<double> d;
      double f = 0;
      for (std::size_t i = 0; i < e.size(); ++i) {
        f += e[i];
        if (e[i] > 0 || ref[i] > 0) d.push_back(std::abs(e[i] - ref[i]) / top);
      }
      std::sort(d.begin(), d.end());
      if (d.empty() || !(top > 0)) return 1;
      std::printf("| St. Vitus floor, 21 June 13:00, %zu of %zu sensors at 1 m with direct light | %d lobe directions vs 256 "
                  "(4 disk samples), direct, of the brightest | median %.4f | p95 %.4f | max %.4f | grid flux %.4f |\n",
                  d.size(), coarse.size(), lobe, d[d.size() / 2], d[d.size() * 95 / 100], d.back(), f / fref);
    }
  }
  std::printf("| St. Vitus floor, 21 June 13:00, %zu sensors with direct light | lobe_spread off vs on, direct, of the "
              "brightest | median %.3f | p95 %.3f | max %.3f | peak on/off %.3f | grid flux off/on %.4f |\n",
              derr.size(), derr[derr.size() / 2], derr[derr.size() * 95 / 100], derr.back(),
              peak / std::max_element(off.begin(), off.end(), [](const SensorLight& a, const SensorLight& b) {
                       return a.direct.y < b.direct.y;
                     })->direct.y,
              flux_off / flux_on);
  return 0;
}

// --bounce [RAYS]: the real-time split-flux interreflection (one number per frame,
// InteriorLighting::interreflected) against the Embree bounce reference (core/bounce_reference.h)
// with 1 and 3 bounces, RAYS hemisphere directions per point (default 256), on St. Vitus at two
// instants: floor sensors of a 6 m grid, and vault and wall points found by rays from them.
int bounce_table(int rays) {
  Setup& s = setup();
  const InteriorReference& ref = s.reference;
  const Interior& in = *s.scene.interior;
  struct Point {
    glm::dvec3 p, n;
    const char* kind;
  };
  std::vector<Point> points;
  const std::vector<Sensor> floor = floor_sensors(ref, 6.0, 0.0);
  // A surface point along a ray from a sensor, its normal facing the sensor, unless the ray leaves
  // through the glass first.
  const auto surface = [&](glm::dvec3 o, glm::dvec3 d, const char* kind) {
    const auto hit = ref.intersect(o, d);
    if (!hit) return;
    double t_glass = 0;
    if (ref.exit_pane(o, d, &t_glass) != -1 && t_glass < hit->t) return;
    const std::uint32_t* t = &in.mesh.triangles[3 * static_cast<std::size_t>(hit->triangle)];
    const glm::dvec3 a(in.mesh.vertices[t[0]]), b(in.mesh.vertices[t[1]]), c(in.mesh.vertices[t[2]]);
    glm::dvec3 ng = glm::normalize(glm::cross(b - a, c - a));
    if (glm::dot(ng, d) > 0) ng = -ng;
    points.push_back({o + hit->t * d + 1e-3 * ng, ng, kind});
  };
  for (std::size_t i = 0; i < floor.size(); ++i) {
    points.push_back({floor[i].position, floor[i].normal, "floor"});
    if (i % 2 == 0) surface(floor[i].position, {0, 0, 1}, "vault");
    const glm::dvec3 side[4] = {{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}};
    if (i % 2 == 1) surface(floor[i].position + glm::dvec3(0, 0, 2.0), side[(i / 2) % 4], "wall");
  }
  const Zone zone = Zone::parse(s.scene.site.zone);
  for (const char* when : {"2026-06-21T13:00:00", "2026-12-16T12:00:00"}) {
    const Frame frame = s.pipeline.at(parse_iso8601(when, zone));
    const InteriorLighting& light = *frame.lighting.interior;
    const BounceReference bounce(ref, light, 4);
    std::vector<double> first(points.size()), one(points.size()), three(points.size()), se1(points.size());
    const std::clock_t cf = std::clock();
    parallel_for(points.size(), [&](std::size_t i) { first[i] = bounce.first_light(points[i].p, points[i].n).y; });
    BounceOptions o;
    o.rays = rays;
    const std::clock_t c0 = std::clock();
    parallel_for(points.size(), [&](std::size_t i) {
      const BounceResult r = bounce.irradiance(points[i].p, points[i].n, o);
      one[i] = r.irradiance.y;
      se1[i] = r.standard_error.y;
    });
    const std::clock_t c1 = std::clock();
    o.bounces = 3;
    parallel_for(points.size(), [&](std::size_t i) { three[i] = bounce.irradiance(points[i].p, points[i].n, o).irradiance.y; });
    const std::clock_t c2 = std::clock();
    const double split = light.interreflected.y;
    // The check of the first light at path vertices: its area mean over the interior (2000 points
    // drawn by area over the triangles, mesh normals toward the air) against Φ / A, all the flux
    // through the glass landing on the stone.
    {
      std::vector<double> cum(in.mesh.triangle_count());
      double area = 0;
      for (std::size_t t = 0; t < cum.size(); ++t) {
        const std::uint32_t* v = &in.mesh.triangles[3 * t];
        const glm::dvec3 a(in.mesh.vertices[v[0]]), b(in.mesh.vertices[v[1]]), c(in.mesh.vertices[v[2]]);
        cum[t] = area += glm::length(glm::cross(b - a, c - a)) / 2;
      }
      constexpr std::size_t kDraws = 2000;
      std::vector<double> f(kDraws);
      parallel_for(kDraws, [&](std::size_t k) {
        const double u = (static_cast<double>(k) + 0.5) / kDraws * area;
        const std::size_t t = static_cast<std::size_t>(std::lower_bound(cum.begin(), cum.end(), u) - cum.begin());
        const std::uint32_t* v = &in.mesh.triangles[3 * std::min(t, cum.size() - 1)];
        const glm::dvec3 a(in.mesh.vertices[v[0]]), b(in.mesh.vertices[v[1]]), c(in.mesh.vertices[v[2]]);
        const double r1 = std::sqrt(std::fmod(0.7548776662 * static_cast<double>(k) + 0.3, 1.0));
        const double r2 = std::fmod(0.5698402910 * static_cast<double>(k) + 0.7, 1.0);
        const glm::dvec3 n = glm::normalize(glm::cross(b - a, c - a));
        const glm::dvec3 x = (1 - r1) * a + r1 * (1 - r2) * b + r1 * r2 * c + 1e-3 * n;
        f[k] = bounce.first_light(x, n).y;
      });
      double mean = 0;
      for (double v : f) mean += v / kDraws;
      std::printf("| St. Vitus, %.10s | first light, area mean of %zu surface points %.1f lx | flux through the glass / "
                  "interior area %.1f lx | split-flux %.1f lx (rho %.3f, area %.0f m2) |\n",
                  when, kDraws, kMaxLuminousEfficacy * mean, kMaxLuminousEfficacy * light.transmitted_flux.y / in.area_m2,
                  kMaxLuminousEfficacy * split, in.mean_reflectance[1], in.area_m2);
    }
    for (const char* kind : {"floor", "vault", "wall", "all"}) {
      std::vector<double> e1, e3, share1, share3, se, gain;
      for (std::size_t i = 0; i < points.size(); ++i) {
        if (std::strcmp(kind, "all") != 0 && std::strcmp(kind, points[i].kind) != 0) continue;
        if (one[i] > 0) e1.push_back(std::abs(split - one[i]) / one[i]);
        if (three[i] > 0) e3.push_back(std::abs(split - three[i]) / three[i]);
        if (one[i] > 0) se.push_back(se1[i] / one[i]);
        if (one[i] > 0) gain.push_back(three[i] / one[i]);
        share1.push_back(first[i] + one[i] > 0 ? one[i] / (first[i] + one[i]) : 0);
        share3.push_back(first[i] + three[i] > 0 ? three[i] / (first[i] + three[i]) : 0);
      }
      for (auto* v : {&e1, &e3, &share1, &share3, &se, &gain}) std::sort(v->begin(), v->end());
      if (e1.empty() || e3.empty()) continue;
      const auto q = [](const std::vector<double>& v, double f) { return v[static_cast<std::size_t>(f * static_cast<double>(v.size() - 1))]; };
      std::printf("| St. Vitus %s, %.10s, %zu points | split-flux %.1f lx vs 1 bounce: median %.0f %%, p95 %.0f %%, max %.0f %% | "
                  "vs 3 bounces: median %.0f %%, p95 %.0f %%, max %.0f %% | 3/1 bounces median %.2f (p5 %.2f, p95 %.2f) | "
                  "bounce share of total, 1: median %.1f %% p95 %.1f %%; 3: median %.1f %% p95 %.1f %% | "
                  "1-bounce std error median %.1f %% |\n",
                  kind, when, share1.size(), kMaxLuminousEfficacy * split, 100 * q(e1, 0.5), 100 * q(e1, 0.95), 100 * e1.back(),
                  100 * q(e3, 0.5), 100 * q(e3, 0.95), 100 * e3.back(), q(gain, 0.5), q(gain, 0.05), q(gain, 0.95),
                  100 * q(share1, 0.5), 100 * q(share1, 0.95), 100 * q(share3, 0.5), 100 * q(share3, 0.95), 100 * q(se, 0.5));
    }
    const auto per_point = [&](std::clock_t a, std::clock_t b) {
      return static_cast<double>(b - a) / CLOCKS_PER_SEC / static_cast<double>(points.size());
    };
    std::vector<double> lobes;
    for (double n : ref.pane_lobes())
      if (n > 0 && std::find(lobes.begin(), lobes.end(), n) == lobes.end()) lobes.push_back(n);
    std::printf("| cost, %d rays per point, %zu panes, %zu distinct lobes | first light %.5f CPU s per vertex | 1 bounce %.3f CPU s "
                "per point | 3 bounces %.3f CPU s per point |\n",
                rays, s.scene.panes.size(), lobes.size(), per_point(cf, c0), per_point(c0, c1), per_point(c1, c2));
  }
  return 0;
}

}  // namespace
}  // namespace vitrail

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--bounce") == 0) return vitrail::bounce_table(i + 1 < argc ? std::atoi(argv[i + 1]) : 256);
  return vitrail::bench::main(argc, argv, vitrail::accuracy_table);
}
