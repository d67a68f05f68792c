// Sky visibility (fidelity sky_visibility, docs/interior.md "Sky visibility"): the set-up cost of the
// St. Vitus floor grid with the knob off and on, and, with --accuracy, what ignoring the blocking errs
// by (docs/accuracy.md "Interior", docs/performance.md "Interior").
//   build/release/tests/bench/bench_sky_visibility --benchmark_repetitions=5
//     --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true  (one line)
//   build/release/tests/bench/bench_sky_visibility --accuracy
#include <algorithm>
#include <cstdio>
#include <vector>

#include <glm/geometric.hpp>

#include "core/civil_time.h"
#include "core/data_path.h"
#include "core/frame.h"
#include "core/interior_geometry.h"
#include "core/interior_light.h"
#include "core/parallel.h"
#include "core/window_visibility.h"
#include "tests/bench/bench_main.h"

namespace vitrail {
namespace {

struct Setup {
  Scene on = load_scene(data_dir() / "scenes" / "st-vitus.toml");  // balanced: sky_visibility on
  Scene off = [this] {
    Scene s = on;
    s.fidelity.sky_visibility = false;
    return s;
  }();
  FramePipeline pipeline{on};
  Frame frame = pipeline.at(parse_iso8601("2026-06-21T13:00:00", Zone::parse(on.site.zone)));
  InteriorReference ref_on{on}, ref_off{off};
};
Setup& setup() {
  static Setup s;
  return s;
}

// Once per grid: the sensors and their sky terms, Arg 0: knob off (Lambert unblocked), 1: on.
void BM_SkyVisibilitySetup(benchmark::State& state) {
  Setup& s = setup();
  const InteriorReference& ref = state.range(0) ? s.ref_on : s.ref_off;
  for (auto _ : state) benchmark::DoNotOptimize(SensorGrid(ref, floor_sensors(ref, 0.5, 0.0)));
}
BENCHMARK(BM_SkyVisibilitySetup)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->Iterations(1);

// Once per scene, the renderer's interior (InteriorPass): the tessellation with its per-vertex sky
// factors (edges <= 2 m, the balanced max_edge_m), Arg 0: alone (knob off), 1: then times the
// windows' visibility from every vertex (apply_window_visibility, knob on).
void BM_RendererSkyFactors(benchmark::State& state) {
  Setup& s = setup();
  for (auto _ : state) {
    InteriorGeometry g = build_interior_geometry(s.on, s.ref_on.windows(), 2.0);
    if (state.range(0)) apply_window_visibility(s.ref_on, g);
    benchmark::DoNotOptimize(g);
  }
}
BENCHMARK(BM_RendererSkyFactors)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->Iterations(1);

struct Stats {
  std::size_t n = 0;
  double median = 0, p95 = 0, max = 0;
};
Stats stats(std::vector<double> e) {
  Stats s;
  std::sort(e.begin(), e.end());
  s.n = e.size();
  if (e.empty()) return s;
  s.median = e[e.size() / 2];
  s.p95 = e[e.size() * 95 / 100];
  s.max = e.back();
  return s;
}

int accuracy_table() {
  Setup& s = setup();
  const InteriorLighting& light = *s.frame.lighting.interior;
  const std::vector<Sensor> sensors = floor_sensors(s.ref_on, 0.5, 0.0);
  // The default (clustered) grid with and without the knob: what `vitrail illuminance` gives.
  const SensorGrid on(s.ref_on, sensors), off(s.ref_off, sensors);
  const std::vector<SensorLight> a = on.evaluate(light, 1), b = off.evaluate(light, 1);
  std::vector<double> ignore;
  std::size_t darker = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!(a[i].sky.y > 0)) continue;
    ignore.push_back(b[i].sky.y / a[i].sky.y - 1);
    darker += a[i].sky.y < 0.95 * b[i].sky.y;
  }
  const Stats si = stats(ignore);
  double sum_on = 0, sum_off = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sum_on += a[i].sky.y;
    sum_off += b[i].sky.y;
  }
  std::printf("| St. Vitus floor, 21 June 13:00, %zu sensors at 0.5 m (clustered) | sky without blocking vs with "
              "(sky_visibility off / on) | median %.1f %% | p95 %.1f %% | max %.1f %% | %zu sensors > 5 %% darker | "
              "floor sky total off/on %.3f | terms %.1f / %.1f per sensor |\n",
              si.n, 100 * si.median, 100 * si.p95, 100 * si.max, darker, sum_off / sum_on,
              static_cast<double>(off.term_count()) / static_cast<double>(sensors.size()),
              static_cast<double>(on.term_count()) / static_cast<double>(sensors.size()));
  // Against the reference (every pane Lambert's polygon with its own visibility, far_field 0) on every
  // 16th sensor: the clustered grid with visibility, and the GPU's one source per window (no blocking).
  std::vector<Sensor> few;
  for (std::size_t i = 0; i < sensors.size(); i += 16) few.push_back(sensors[i]);
  const SensorGrid exact(s.ref_on, few, 0.0), clustered(s.ref_on, few);
  const std::vector<SensorLight> e = exact.evaluate(light, 1), c = clustered.evaluate(light, 1);
  const auto& windows = s.ref_on.windows();
  std::vector<double> ec, eg, ev;
  for (std::size_t i = 0; i < few.size(); ++i) {
    if (!(e[i].sky.y > 0)) continue;
    ec.push_back(std::abs(c[i].sky.y / e[i].sky.y - 1));
    // The GPU's term at the sensor itself (no interpolation across a triangle): without blocking, and
    // with the windows' visibility (apply_window_visibility's factor, 1 mm off the floor as there).
    double approx = 0, blocked = 0;
    for (std::size_t w = 0; w < windows.size(); ++w) {
      if (!(glm::dot(few[i].position - windows[w].center, windows[w].n) < 0)) continue;
      std::vector<glm::dvec3> outline;
      for (glm::dvec2 q : windows[w].outline) outline.push_back(windows[w].to_world(q));
      const double f = projected_solid_angle(few[i].position, few[i].normal, outline);
      approx += light.window_sky[w].y * f;
      if (f > 0)
        blocked += light.window_sky[w].y * f *
                   window_visibility(s.ref_on, few[i].position + 1e-3 * few[i].normal, few[i].normal, w, f);
    }
    eg.push_back(std::abs(approx / e[i].sky.y - 1));
    ev.push_back(std::abs(blocked / e[i].sky.y - 1));
  }
  const Stats sc = stats(ec), sg = stats(eg), sv = stats(ev);
  std::printf("| St. Vitus floor, 21 June 13:00, %zu sensors (every 16th at 0.5 m) | sky, clustered with visibility vs "
              "every pane exact with visibility | median %.2f %% | p95 %.2f %% | max %.2f %% |\n",
              sc.n, 100 * sc.median, 100 * sc.p95, 100 * sc.max);
  std::printf("| the same sensors | sky, one source per window without blocking (the GPU) vs every pane exact with "
              "visibility | median %.1f %% | p95 %.1f %% | max %.1f %% |\n",
              100 * sg.median, 100 * sg.p95, 100 * sg.max);
  std::printf("| the same sensors | sky, one source per window with its visibility (the GPU with sky_visibility, "
              "window_visibility) vs every pane exact with visibility | median %.1f %% | p95 %.1f %% | max %.1f %% |\n",
              100 * sv.median, 100 * sv.p95, 100 * sv.max);
  return si.n > 0 && sc.n > 0 ? 0 : 1;
}

}  // namespace
}  // namespace vitrail

int main(int argc, char** argv) { return vitrail::bench::main(argc, argv, vitrail::accuracy_table); }
