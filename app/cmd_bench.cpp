// `vitrail bench render`: frame times of the GPU shader for the presets at three resolutions, against
// the pass-through shader drawing the same geometry on the same context (the fill-rate limit).
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include "app/scene_option.h"
#include "app/commands.h"
#include "core/civil_time.h"
#include "core/error.h"
#include "core/frame.h"
#include "core/scene.h"
#include "gpu/context.h"
#include "gpu/renderer.h"

namespace vitrail::app {

namespace {

struct BenchOptions {
  SceneChoice scene;
  std::string time = "2026-06-21T15:00:00";
  double seconds = 0.5;
};

// Mean milliseconds per frame of `draw` (each waited for with glFinish) over at least `seconds`.
template <class F>
double frame_ms(F&& draw, double seconds) {
  draw();
  glFinish();  // warm-up: shader compilation and first uploads
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  int frames = 0;
  do {
    draw();
    glFinish();
    ++frames;
  } while (std::chrono::duration<double>(clock::now() - start).count() < seconds || frames < 3);
  return std::chrono::duration<double, std::milli>(clock::now() - start).count() / frames;
}

void run(const BenchOptions& o) {
  if (!(o.seconds > 0 && o.seconds <= 60)) throw InputError("--seconds must be in (0, 60]");
  Scene scene = load_chosen_scene(o.scene);
  const Instant t = parse_iso8601(o.time, Zone::parse(scene.site.zone));
  const gpu::GlContext context = gpu::GlContext::headless();
  std::ostringstream out;
  out << "scene " << scene.file.filename().string() << ", " << scene.panes.size() << " panes, at " << o.time << "\n";
  out << "renderer " << context.renderer_string() << "\n\n";
  out << "| preset | resolution | lighting ms (CPU) | frame ms (GPU) | fps | pass-through ms | ratio |\n|---|---|---|---|---|---|---|\n";
  const int sizes[][2] = {{640, 480}, {1280, 720}, {1920, 1080}};
  for (const char* preset : {"draft", "balanced", "reference"}) {
    scene.fidelity = Fidelity::preset_named(preset);
    const FramePipeline pipeline(scene);
    Frame frame;
    const double lighting_ms = frame_ms([&] { frame = pipeline.at(t); }, o.seconds / 2);
    for (const auto& size : sizes) {
      gpu::Renderer r(scene, pipeline.features(), size[0], size[1]);
      const double glass = frame_ms([&] { r.draw(frame.lighting); }, o.seconds);
      const double baseline = frame_ms([&] { r.draw_passthrough(); }, o.seconds);
      char line[256];
      std::snprintf(line, sizeof line, "| %s | %dx%d | %.2f | %.2f | %.0f | %.2f | %.2f |\n", preset, size[0], size[1],
                    lighting_ms, glass, 1000.0 / glass, baseline, glass / baseline);
      out << line;
    }
  }
  std::cout << out.str();
}

}  // namespace

void add_bench_command(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* bench = app.add_subcommand("bench", "Measure speed (see docs/performance.md)");
  bench->require_subcommand(1);
  CLI::App* render = bench->add_subcommand("render", "GPU frame times: presets × resolutions, against a pass-through shader");
  add_scene_options(*render, o->scene);
  render->add_option("--time", o->time, "Local instant of the measured frame")->capture_default_str();
  render->add_option("--seconds", o->seconds, "Measuring time per case")->capture_default_str();
  render->callback([o] { run(*o); });
}

}  // namespace vitrail::app
