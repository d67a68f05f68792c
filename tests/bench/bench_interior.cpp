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

// Once per grid: the sensors and their per-pane sky factors.
void BM_SensorGridSetup(benchmark::State& state) {
  Setup& s = setup();
  for (auto _ : state) benchmark::DoNotOptimize(SensorGrid(s.reference, floor_sensors(s.reference, state.range(0) / 100.0, 0.0)));
}
BENCHMARK(BM_SensorGridSetup)->Arg(50)->Arg(100)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->Iterations(3);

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
  const SensorGrid grid(s.reference, floor_sensors(s.reference, 0.5, 0.0));
  const std::vector<SensorLight> exact = grid.evaluate(light, 4);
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
  return 0;
}

}  // namespace
}  // namespace vitrail

int main(int argc, char** argv) { return vitrail::bench::main(argc, argv, vitrail::accuracy_table); }
