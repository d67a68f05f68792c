// `vitrail render`: one frame of the windows seen from inside, by the GPU shader (or the CPU reference
// with --cpu), written as EXR (linear, physical units, AOVs, metadata) or PNG (tone-mapped, labelled).
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "app/scene_option.h"
#include "app/commands.h"
#include "app/image_io.h"
#include "app/sky_option.h"
#include "core/chromatic_adaptation.h"
#include "core/glare.h"
#include "core/civil_time.h"
#include "core/error.h"
#include "core/exposure.h"
#include "core/false_color.h"
#include "core/frame.h"
#include "core/haze.h"
#include "core/render_cpu.h"
#include "core/scene.h"
#include "core/text.h"
#include "gpu/context.h"
#include "gpu/renderer.h"
#include "vitrail/version.h"

namespace vitrail::app {

namespace {

struct RenderOptions {
  SceneChoice scene;
  std::optional<std::string> time;
  std::string out = "frame.exr";
  int width = 960, height = 540;  // 16:9, as the time-lapse and the GUI (the default views are framed for it)
  std::string optics = "full";
  std::optional<std::string> samples;
  std::string exposure = "auto";
  bool false_color = false;
  std::optional<std::string> false_color_range;
  bool label = false;
  bool cpu = false;
  bool half = false;
  std::string view, haze = "0", adaptation = "room", glare = "on";
  bool no_interior = false;
  SkyOptions sky;
};

void run(const RenderOptions& o) {
  if (!o.time) throw InputError("--time ISO8601 is required (a local time of the scene's zone unless it has an offset)");
  const std::string ext = std::filesystem::path(o.out).extension().string();
  if (ext != ".exr" && ext != ".png") throw InputError("--out '" + o.out + "': the file must end in .exr or .png");
  if ((o.false_color || o.false_color_range) && ext != ".png")
    throw InputError("--false-color: --out '" + o.out + "' must be a .png (an EXR stays linear; its luminance.Y is the data)");
  const ExposureSetting exposure = parse_exposure(o.exposure);
  const AdaptationMode adaptation = parse_adaptation(o.adaptation);
  const std::optional<double> glare_age = parse_glare(o.glare);
  // Parsed before any work, so a bad range is the only output (a plain value: GCC 12 sees a
  // std::optional<FalseColorScale> here as maybe-uninitialized).
  const FalseColorScale false_color_range =
      o.false_color_range ? parse_false_color_range(*o.false_color_range) : FalseColorScale{};
  Scene scene = load_chosen_scene(o.scene);
  scene.camera = view_camera(scene, o.view);
  gpu::InteriorOptions interior;
  interior.haze = parse_haze(o.haze);
  const Zone zone = Zone::parse(scene.site.zone);
  const Instant t = parse_iso8601(*o.time, zone);
  FrameOptions fo;
  fo.optics = parse_optics_model(o.optics);
  fo.sky = o.sky.choice();
  if (o.samples) {  // range-checked before the cast: 4294967300 must not wrap to 4
    const auto n = *o.samples == "rgb" ? std::optional<long long>(0) : parse_int(*o.samples);
    fo.spectral_samples = n && *n >= 0 && *n <= 81 ? static_cast<int>(*n) : -1;
  }
  if (fo.spectral_samples && *fo.spectral_samples != 0 && (*fo.spectral_samples < 4 || *fo.spectral_samples > 81))
    throw InputError("--samples '" + o.samples.value_or("") + "': expected rgb or 4..81");
  check_image_size(o.width, o.height);

  if (o.no_interior) scene.interior.reset();  // the windows alone, as before interiors existed
  const FramePipeline pipeline(scene, fo);
  const Frame frame = pipeline.at(t);
  RenderedFrame rendered;
  std::string renderer_name = "cpu (double precision reference)";
  if (o.cpu) {
    const WindowGeometry geometry = build_window_geometry(scene);
    rendered = render_cpu(scene, camera_for(scene, geometry, o.width, o.height), frame.lighting, pipeline.features(),
                          /*aovs=*/ext == ".exr");
  } else {
    const gpu::GlContext context = gpu::GlContext::headless();
    gpu::Renderer renderer(scene, pipeline.features(), o.width, o.height, interior, /*aovs=*/ext == ".exr");
    rendered = renderer.render(frame.lighting);
    renderer_name = context.renderer_string();
  }
  FrameImage image = frame_image(rendered);
  // The eye adapts to the stone it looks at: only a frame that shows the interior (the GPU's; the CPU
  // reference draws the windows alone) is adapted.
  if (!o.cpu && scene.interior)
    image.adaptation = frame_adaptation(frame.lighting.interior,
                                        in_view(image.rgb, image.surface, scene.interior->mean_reflectance), adaptation);
  const SolarPosition& sun = frame.sun;
  image.metadata = {{"vitrail:version", kVersion},
                    {"vitrail:scene", scene.file.string()},
                    {"vitrail:utc", format_iso8601(t, Zone::utc())},
                    {"vitrail:zone", scene.site.zone},
                    {"vitrail:local", format_iso8601(t, zone)},
                    {"vitrail:latitude", fixed(scene.site.observer.latitude_deg, 6)},
                    {"vitrail:longitude", fixed(scene.site.observer.longitude_deg, 6)},
                    {"vitrail:sun_azimuth", fixed(sun.azimuth_deg, 4)},
                    {"vitrail:sun_elevation", fixed(sun.elevation_deg, 4)},
                    {"vitrail:fidelity", scene.fidelity.to_string()},
                    {"vitrail:sky", fo.sky.to_string() + " (" + frame.sky_model + ")"},
                    {"vitrail:optics", std::string(to_string(fo.optics))},
                    {"vitrail:grid", pipeline.optics().grid().name()},
                    {"vitrail:renderer", renderer_name}};
  // One frame: every automatic mode meters this frame's glass in view (a black frame is black at any
  // EV100: 0). The EXR stays linear and only records the EV100 its PNG would have.
  const std::optional<double> key = exposure.automatic() ? image_key(image) : std::nullopt;
  const double ev100 = exposure.automatic() ? (key ? ev100_from_average_luminance(*key) : 0.0) : exposure.ev100;
  image.metadata["vitrail:ev100"] = fixed(ev100, 4);
  if (ext == ".exr") {
    write_exr(o.out, image, o.half);
  } else {
    std::string label;
    if (o.label)
      label = format_date(local_date(t, zone)) + " " + format_local_clock(t, zone, false) + " " + scene.site.zone +
              "\nsun azimuth " + fixed(sun.azimuth_deg, 1) + " deg, elevation " + fixed(sun.elevation_deg, 1) + " deg";
    const FalseColorScale scale = o.false_color_range ? false_color_range : false_color_scale_for_ev100(ev100);
    // The eye's glare on what a person would see: not on the false colour (a measurement) nor the plan
    // (a map from above, no one's eye).
    if (glare_age && !o.false_color && !o.false_color_range && o.view != "plan")
      apply_glare(image.rgb, image.width, image.height, view_glare_kernel(scene.camera.fov_deg, image.height, *glare_age));
    const bool black = write_png(o.out, image, ev100, label, o.false_color || o.false_color_range ? &scale : nullptr);
    if (black)
      std::fprintf(stderr, "vitrail: warning: %s is entirely black: %s\n", o.out.c_str(),
                   black_frame_reason(image, frame.direct_normal_lux > 0 || frame.diffuse_horizontal_lux > 0, ev100).c_str());
  }
  std::printf("%s: %dx%d, %s, sun azimuth %.2f elevation %.2f, EV100 %.2f\n", o.out.c_str(), o.width, o.height,
              renderer_name.c_str(), sun.azimuth_deg, sun.elevation_deg, ev100);
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand("render", "Render the windows from inside at one instant (EXR or PNG)");
  add_scene_options(*cmd, o->scene);
  cmd->add_option("--time", o->time, "Instant, ISO 8601 (local time of the scene's zone unless it has an offset)");
  cmd->add_option("--out", o->out, "Output file, .exr (linear, physical units) or .png")->capture_default_str();
  cmd->add_option("--width", o->width, "Width in pixels")->capture_default_str();
  cmd->add_option("--height", o->height, "Height in pixels")->capture_default_str();
  cmd->add_option("--optics", o->optics, "paper or full")->capture_default_str();
  cmd->add_option("--samples", o->samples, "Spectral grid: rgb or 4..81 (default: the scene's fidelity)");
  cmd->add_flag("--false-color", o->false_color,
                "PNG in false colour: bands of log luminance with a cd/m2 legend (Radiance falsecolor -log)");
  cmd->add_option("--false-color-range", o->false_color_range,
                  "MIN,MAX cd/m2 of the false-colour scale, whole decades apart (default: 5 decades below the "
                  "exposure's white); implies --false-color");
  cmd->add_option("--exposure", o->exposure,
                  "PNG exposure: EV100, or auto (metered from this frame's glass in view; auto-fixed and adapt mean the same "
                  "for one frame)")->capture_default_str();
  cmd->add_option("--adaptation", o->adaptation,
                  "PNG colour: room (the eye adapted to the light of the room, CIECAM02) or none (as measured)")
      ->capture_default_str();
  cmd->add_option("--glare", o->glare,
                  "PNG: the eye's disability glare around bright glass (CIE 146:2002 Stiles-Holladay): on (a 25-year-old's "
                  "eye), off, or the observer's age in years")
      ->capture_default_str();
  cmd->add_flag("--label", o->label, "Burn the date, local time, zone and sun position into the PNG");
  cmd->add_flag("--cpu", o->cpu, "Use the double-precision CPU reference renderer instead of the GPU");
  cmd->add_flag("--half", o->half, "EXR in half floats (default float)");
  cmd->add_flag("--no-interior", o->no_interior, "Draw the windows alone, without the scene's interior");
  add_sky_options(*cmd, o->sky);
  cmd->add_option("--view", o->view, "A named view of the scene: default, the scene's [[view]]s (windows, floor), plan");
  cmd->add_option("--haze", o->haze, "Light shafts: SCATTERING[,G[,ABSORPTION]] per metre, e.g. 0.02 (0 = off)")
      ->capture_default_str();
  cmd->callback([o] { run(*o); });
}

}  // namespace vitrail::app
