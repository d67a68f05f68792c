// Frame time of the GPU stained-glass shader (Google Benchmark; docs/performance.md): the presets at
// three resolutions, the rgb and 16-sample grids, and the pass-through shader drawing the same
// geometry on the same context (the fill-rate limit). Each iteration draws one frame and waits for it
// (glFinish); the per-frame CPU lighting is measured on its own.
#include <benchmark/benchmark.h>

#include <map>
#include <memory>

#include "core/civil_time.h"
#include "core/data_path.h"
#include "core/frame.h"
#include "core/glare.h"
#include "core/haze.h"
#include "gpu/context.h"
#include "gpu/glare_pass.h"
#include "gpu/renderer.h"

namespace {

using namespace vitrail;

struct Setup {
  std::unique_ptr<gpu::GlContext> context;
  Scene scene;
  std::map<std::string, std::unique_ptr<FramePipeline>> pipelines;
  std::map<std::string, Frame> frames;
};

Setup& setup() {
  static Setup s = [] {
    Setup s;
    s.context = std::make_unique<gpu::GlContext>(gpu::GlContext::headless());
    s.scene = load_scene(default_scene_path());
    return s;
  }();
  s.context->make_current();
  return s;
}

// A preset's pipeline and one afternoon frame of the default scene.
const Frame& frame_for(const std::string& preset, std::optional<int> samples = std::nullopt) {
  Setup& s = setup();
  const std::string key = preset + "/" + (samples ? std::to_string(*samples) : "scene");
  if (!s.frames.count(key)) {
    Scene& scene = s.scene;
    scene.fidelity = Fidelity::preset_named(preset);
    FrameOptions o;
    o.spectral_samples = samples;
    auto p = std::make_unique<FramePipeline>(scene, o);
    s.frames[key] = p->at(parse_iso8601("2026-06-21T15:00:00", Zone::parse(scene.site.zone)));
    s.pipelines[key] = std::move(p);
  }
  return s.frames[key];
}

const int kSizes[][2] = {{640, 480}, {1280, 720}, {1920, 1080}};
const char* kPresets[] = {"draft", "balanced", "reference"};

void BM_GlassShader(benchmark::State& state) {
  const char* preset = kPresets[state.range(0)];
  const auto [w, h] = kSizes[state.range(1)];
  const Frame& f = frame_for(preset);
  Setup& s = setup();
  gpu::Renderer r(s.scene, s.pipelines[std::string(preset) + "/scene"]->features(), w, h);
  for (auto _ : state) {
    r.draw(f.lighting);
    glFinish();
  }
  state.SetLabel(std::string(preset) + " " + std::to_string(w) + "x" + std::to_string(h));
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_GlassShader)->ArgsProduct({{0, 1, 2}, {0, 1, 2}})->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Passthrough(benchmark::State& state) {
  const auto [w, h] = kSizes[state.range(0)];
  frame_for("balanced");
  Setup& s = setup();
  gpu::Renderer r(s.scene, s.pipelines["balanced/scene"]->features(), w, h);
  for (auto _ : state) {
    r.draw_passthrough();
    glFinish();
  }
  state.SetLabel(std::to_string(w) + "x" + std::to_string(h));
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Passthrough)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The per-pixel cost does not depend on the spectral grid: rgb against 16 samples at 1280×720.
void BM_GlassShaderGrid(benchmark::State& state) {
  const int samples = static_cast<int>(state.range(0));
  const Frame& f = frame_for("balanced", samples);
  Setup& s = setup();
  gpu::Renderer r(s.scene, s.pipelines["balanced/" + std::to_string(samples)]->features(), 1280, 720);
  for (auto _ : state) {
    r.draw(f.lighting);
    glFinish();
  }
  state.SetLabel(samples == 0 ? "rgb" : std::to_string(samples) + " samples");
}
BENCHMARK(BM_GlassShaderGrid)->Arg(0)->Arg(16)->Unit(benchmark::kMillisecond)->UseRealTime();

// The cost of each appearance knob of the windows (docs/performance.md "Appearance"): the balanced frame
// at 1280×720 with the glass-texture and came features switched on one at a time over a plain base
// (no cames, no texture), and all together, without the interior pass. Process CPU time (llvmpipe renders on this process's
// threads); run with --benchmark_enable_random_interleaving=true and compare medians.
const char* kAppearance[] = {"plain", "cames", "thickness", "streaks", "hammered", "seeds", "all", "paint"};
void BM_Appearance(benchmark::State& state) {
  const int variant = static_cast<int>(state.range(0));
  const Frame& f = frame_for("balanced");
  Setup& s = setup();
  RenderFeatures ft = s.pipelines["balanced/scene"]->features();
  const RenderFeatures all = ft;
  ft.cames = variant == 1 || (variant == 6 && all.cames);
  ft.thickness_noise = variant == 2 || variant == 3 || (variant == 6 && all.thickness_noise);
  ft.streaks = variant == 3 || (variant == 6 && all.streaks);
  ft.ripple = variant == 4 || (variant == 6 && all.ripple);
  ft.seeds = variant == 5 || (variant == 6 && all.seeds);
  ft.paint = variant == 7 || (variant == 6 && all.paint);  // grisaille and silver stain (core/paint.h)
  ft.interior = false;  // the windows alone: the knobs' share of the glass shader
  gpu::Renderer r(s.scene, ft, 1280, 720);
  for (auto _ : state) {
    r.draw(f.lighting);
    glFinish();
  }
  state.SetLabel(kAppearance[variant]);
}
BENCHMARK(BM_Appearance)->DenseRange(0, 7)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->Repetitions(5);

// What the EXR's AOVs cost (docs/performance.md "Interior", docs/rendering.md "AOVs"): the balanced
// frame of the default scene with its interior at 960×540 (`vitrail render`'s size), drawn (arg 1 = 0)
// or drawn and read back as render() does (arg 1 = 1), without (arg 0 = 0: PNG, MP4 and GUI frames)
// and with the AOVs (arg 0 = 1: EXR frames). Process CPU time; run with
// --benchmark_enable_random_interleaving=true and compare medians.
void BM_FrameAovs(benchmark::State& state) {
  const bool aovs = state.range(0) != 0, readback = state.range(1) != 0;
  const Frame& f = frame_for("balanced");
  Setup& s = setup();
  gpu::Renderer r(s.scene, s.pipelines["balanced/scene"]->features(), 960, 540, {}, aovs);
  for (auto _ : state) {
    if (readback) {
      benchmark::DoNotOptimize(r.render(f.lighting).rgb.data());
    } else {
      r.draw(f.lighting);
      glFinish();
    }
  }
  state.SetLabel(std::string(aovs ? "aovs" : "plain") + (readback ? " render" : " draw"));
}
BENCHMARK(BM_FrameAovs)->ArgsProduct({{0, 1}, {0, 1}})->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->Repetitions(5);

// The knob masonry (docs/interior.md "Masonry", docs/performance.md "Interior"): the balanced frame of
// the default scene with its interior at 1280×720 from the default view, drawn with the stone flat
// (arg 0) and as ashlar (arg 1, interior.frag's VITRAIL_MASONRY variant). Process CPU time; run with
// --benchmark_enable_random_interleaving=true and compare medians.
void BM_Masonry(benchmark::State& state) {
  const bool on = state.range(0) != 0;
  const Frame& f = frame_for("balanced");
  Setup& s = setup();
  static Scene scenes[2];
  scenes[on] = s.scene;
  scenes[on].fidelity.masonry = on;
  gpu::Renderer r(scenes[on], s.pipelines["balanced/scene"]->features(), 1280, 720);
  r.draw(f.lighting);  // llvmpipe compiles the shaders at their first draw: not part of a frame
  glFinish();
  for (auto _ : state) {
    r.draw(f.lighting);
    glFinish();
  }
  state.SetLabel(on ? "masonry" : "flat stone");
}
BENCHMARK(BM_Masonry)->DenseRange(0, 1)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->Repetitions(5);

// The interior frame (issue 11's targets: ≥ 30 fps without haze, ≥ 15 fps with it; docs/performance.md
// "Interior"): the balanced frame of the default scene with its interior at 1280×720. Arg 0 is the case:
// 0 the afternoon (15:00) from the scene's own view; 1 the same from --view floor; 2 the afternoon with
// haze 0.05 /m (the light shafts); 3 the sun moving, as in a time-lapse or a GUI scrub: frames of 15:00
// and 15:01 alternate, so every frame redraws the sun maps (and the beam map with haze); 4 the night
// (23:30); 5 the haze of 2 marched once per 2 × 2 pixels (haze_factor 2). Process CPU time (llvmpipe renders on this process's threads); run with
// --benchmark_enable_random_interleaving=true and compare medians.
void BM_Interior(benchmark::State& state) {
  const int c = static_cast<int>(state.range(0));
  frame_for("balanced");
  Setup& s = setup();
  const FramePipeline& p = *s.pipelines["balanced/scene"];
  const Zone zone = Zone::parse(s.scene.site.zone);
  static std::map<std::string, Frame> frames;
  for (const char* t : {"2026-06-21T15:00:00", "2026-06-21T15:01:00", "2026-06-21T23:30:00"})
    if (!frames.count(t)) frames[t] = p.at(parse_iso8601(t, zone));
  const Frame& a = frames[c == 4 ? "2026-06-21T23:30:00" : "2026-06-21T15:00:00"];
  const Frame& b = frames[c == 3 ? "2026-06-21T15:01:00" : c == 4 ? "2026-06-21T23:30:00" : "2026-06-21T15:00:00"];
  gpu::InteriorOptions io;
  if (c == 5) io.haze_factor = 2;  // the shafts marched once per 2 × 2 pixels
  gpu::Renderer r(s.scene, p.features(), 1280, 720, io);
  if (c == 1)
    for (const NamedView& v : s.scene.views)
      if (v.name == "floor") r.set_camera(v.camera);
  if (c == 2 || c == 5) r.set_haze(parse_haze("0.05"));
  r.draw(a.lighting);  // llvmpipe compiles the shaders at their first draw: not part of a frame
  glFinish();
  bool odd = false;
  for (auto _ : state) {
    r.draw((odd ? b : a).lighting);
    glFinish();
    odd = !odd;
  }
  const char* labels[] = {"day", "day, floor view", "day, haze 0.05", "day, sun moving", "night", "day, haze 0.05 marched per 2 x 2 pixels"};
  state.SetLabel(labels[c]);
}
BENCHMARK(BM_Interior)->DenseRange(0, 5)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->Repetitions(5);

// The eye's glare (core/glare.h, gpu/glare_pass.h; docs/performance.md "Display"): the default camera's
// kernel on a frame of the default scene's interior (15:00) at 1280×720 (arg 1 = 0) and 3840×2160
// (arg 1 = 1), on the CPU as the PNG writers apply it (arg 0 = 0, one thread) and as the GPU passes the GUI
// draws (arg 0 = 1, with glFinish); arg 2 the texels σ spans at least at its level (kGlareMinTexels 1, or 2). Process CPU time; compare with BM_Interior's day frame of the same run.
void BM_Glare(benchmark::State& state) {
  const bool gpu_pass = state.range(0) != 0;
  const int w = state.range(1) ? 3840 : 1280, h = state.range(1) ? 2160 : 720;
  frame_for("balanced");
  Setup& s = setup();
  const FramePipeline& p = *s.pipelines["balanced/scene"];
  static std::map<int, RenderedFrame> frames;
  static std::map<int, std::unique_ptr<gpu::Renderer>> renderers;
  if (!renderers.count(w)) {
    renderers[w] = std::make_unique<gpu::Renderer>(s.scene, p.features(), w, h);
    frames[w] = renderers[w]->render(p.at(parse_iso8601("2026-06-21T15:00:00", Zone::parse(s.scene.site.zone))).lighting);
  }
  const GlareKernel kernel = glare_kernel(pixel_pitch_deg(s.scene.camera.fov_deg, h), kGlareDefaultAge,
                                          static_cast<double>(state.range(2)));
  if (gpu_pass) {
    gpu::GlarePass pass;
    const GLuint color = renderers[w]->framebuffer().color_texture();
    pass.apply(color, w, h, kernel);  // the shader's first draw compiles it
    glFinish();
    for (auto _ : state) {
      pass.apply(color, w, h, kernel);
      glFinish();
    }
  } else {
    std::vector<float> rgb = frames[w].rgb;
    for (auto _ : state) {
      state.PauseTiming();
      rgb = frames[w].rgb;
      state.ResumeTiming();
      apply_glare(rgb, w, h, kernel);
      benchmark::DoNotOptimize(rgb.data());
    }
  }
  state.SetLabel(std::string(gpu_pass ? "gpu" : "cpu") + (state.range(1) ? " 3840x2160" : " 1280x720") +
                 (state.range(2) == 1 ? "" : ", sigma over 2 texels"));
}
BENCHMARK(BM_Glare)->ArgsProduct({{0, 1}, {0, 1}, {1, 2}})->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->Repetitions(5);

// The CPU side of a frame: sun, daylight, sky, occlusion and the per-pane spectral lighting.
void BM_FrameLighting(benchmark::State& state) {
  const char* preset = kPresets[state.range(0)];
  frame_for(preset);
  const FramePipeline& p = *setup().pipelines[std::string(preset) + "/scene"];
  const Instant t = parse_iso8601("2026-06-21T15:00:00", Zone::parse(setup().scene.site.zone));
  for (auto _ : state) benchmark::DoNotOptimize(p.at(t).lighting.panes.data());
  state.SetLabel(preset);
}
BENCHMARK(BM_FrameLighting)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
