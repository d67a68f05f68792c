// The GUI's per-frame work while scrubbing (Google Benchmark; docs/performance.md "GUI"): each iteration
// moves the time, recomputes the lighting (core/frame.h), draws the scene into the float frame at the
// viewport size of a 1280×720 window and shows it through the display pass into an 8-bit 1280×720
// target, then waits for the GPU. A still frame (nothing changed) is only the display pass. Dear ImGui's
// own drawing and the swap are not in here: `vitrail gui --script` prints the whole frame time under
// Xvfb (docs/gui.md), and docs/performance.md records both.
#include <benchmark/benchmark.h>

#include <memory>

#include "core/civil_time.h"
#include "core/frame.h"
#include "gpu/context.h"
#include "gpu/display.h"
#include "gpu/renderer.h"

namespace {

using namespace vitrail;

// The viewport of a 1280×720 window: app/gui.cpp's 340-wide left panel and 210-high timeline.
constexpr int kWindowW = 1280, kWindowH = 720, kViewW = 940, kViewH = 510;

struct Setup {
  gpu::GlContext context = gpu::GlContext::headless();
  Scene scene = load_scene(default_scene_path());
  std::unique_ptr<FramePipeline> pipeline;
  std::unique_ptr<gpu::Renderer> renderer;
  std::unique_ptr<gpu::Display> display;
  GLuint fbo = 0, colour = 0;
  Instant t0;
  Setup() {
    pipeline = std::make_unique<FramePipeline>(scene);
    renderer = std::make_unique<gpu::Renderer>(scene, pipeline->features(), kViewW, kViewH);
    display = std::make_unique<gpu::Display>();
    glCreateRenderbuffers(1, &colour);
    glNamedRenderbufferStorage(colour, GL_RGBA8, kWindowW, kWindowH);
    glCreateFramebuffers(1, &fbo);
    glNamedFramebufferRenderbuffer(fbo, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
    t0 = parse_iso8601("2026-06-21T06:00:00", Zone::parse(scene.site.zone));
  }
  void show() const {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glViewport(0, 0, kWindowW, kWindowH);
    glClear(GL_COLOR_BUFFER_BIT);
    display->draw(renderer->framebuffer(), {340, 210, kViewW, kViewH}, -10.0);
  }
};

Setup& setup() {
  static Setup s;
  return s;
}

void BM_GuiScrubFrame(benchmark::State& state) {
  Setup& s = setup();
  int k = 0;
  for (auto _ : state) {
    const Instant t = s.t0 + std::chrono::minutes{7 * (k++ % 120)};  // 06:00 .. 19:53, like a drag
    const Frame f = s.pipeline->at(t);
    s.renderer->draw(f.lighting);
    s.show();
    glFinish();
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_GuiScrubFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_GuiLighting(benchmark::State& state) {
  Setup& s = setup();
  int k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(s.pipeline->at(s.t0 + std::chrono::minutes{7 * (k++ % 120)}));
}
BENCHMARK(BM_GuiLighting)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_GuiStillFrame(benchmark::State& state) {
  Setup& s = setup();
  s.renderer->draw(s.pipeline->at(s.t0 + std::chrono::hours{6}).lighting);
  for (auto _ : state) {
    s.show();
    glFinish();
  }
}
BENCHMARK(BM_GuiStillFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
