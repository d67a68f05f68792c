// The interior's CPU side (docs/performance.md "Interior", docs/interior.md "Accuracy and cost"):
// the floor sensor grid per instant and its set-up, and, with --accuracy, the error of the real-time
// sky term (one source per window) against the exact per-pane form factors.
//   build/release/tests/bench/bench_interior --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//   build/release/tests/bench/bench_interior --accuracy
#include <algorithm>
#include <cstdio>

#include <glm/geometric.hpp>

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

}  // namespace
}  // namespace vitrail

int main(int argc, char** argv) { return vitrail::bench::main(argc, argv, vitrail::accuracy_table); }
