// `vitrail illuminance`: the floor of a scene's interior in lux at one instant, on a grid of sensor
// points, by the CPU reference (core/interior_light.h): CSV, a false-colour plan (PNG) or an EXR.
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "app/scene_option.h"
#include "app/commands.h"
#include "app/illuminance_plan.h"
#include "app/image_io.h"
#include "app/sensor_output.h"
#include "app/sky_option.h"
#include "app/sun_option.h"
#include "core/bounce_reference.h"
#include "core/error.h"
#include "core/frame.h"
#include "core/illuminance.h"
#include "core/interior_light.h"
#include "core/parallel.h"
#include "core/scene.h"
#include "core/spectrum.h"
#include "vitrail/version.h"

namespace vitrail::app {

namespace {

struct IlluminanceOptions {
  SceneChoice scene;
  std::optional<std::string> time, sun, out;
  double grid = 0.5, height = 0.0;
  std::string format = "csv";
  int samples = 4;
  bool exact = false;  // the sky term per pane, Lambert's polygon (else SensorGrid's clustered form)
  int bounce_rays = 0;  // > 0: the interreflected column from the Embree bounce reference, this many rays
  int bounces = 1;
  SkyOptions sky;
};

std::string g6(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", std::isfinite(v) ? v : 0.0);
  return buf;
}

void run(const IlluminanceOptions& o) {
  if (o.format != "csv" && o.format != "png" && o.format != "exr")
    throw InputError("--format '" + o.format + "': expected csv, png or exr");
  if (o.format != "csv" && !o.out) throw InputError("--format " + o.format + " needs --out FILE");
  if (o.samples < 1 || o.samples > 256) throw InputError("--samples must be 1..256 sun-disk directions");
  if (o.bounce_rays < 0 || o.bounce_rays > 65536)
    throw InputError("--bounce-reference " + std::to_string(o.bounce_rays) + ": expected 1..65536 rays per sensor");
  if (o.bounces < 1 || o.bounces > 10) throw InputError("--bounces " + std::to_string(o.bounces) + ": expected 1..10");
  if (o.bounces != 1 && o.bounce_rays == 0) throw InputError("--bounces needs --bounce-reference N");
  const Scene scene = load_chosen_scene(o.scene);
  if (!scene.interior)
    throw InputError(scene.file.string() + ": the scene has no [interior] mesh, so it has no floor to sample");
  const SunChoice chosen = choose_sun(scene, o.time, o.sun);
  FrameOptions fo;
  fo.sky = o.sky.choice();
  const FramePipeline pipeline(scene, fo);
  const Frame frame = chosen.instant ? pipeline.at(*chosen.instant) : pipeline.at(chosen.position);
  const InteriorReference reference(scene);
  const SensorGrid grid(reference, floor_sensors(reference, o.grid, o.height), o.exact ? 0.0 : kSensorClusterFarField);
  if (grid.sensors().empty()) throw InputError(scene.file.string() + ": no floor found under the sensor grid");
  std::vector<SensorLight> light = grid.evaluate(*frame.lighting.interior, o.samples);
  if (o.bounce_rays > 0) {
    // The interreflected light from the bounce reference (core/bounce_reference.h) instead of the
    // uniform split-flux estimate.
    const BounceReference bounce(reference, *frame.lighting.interior, o.samples);
    BounceOptions bo;
    bo.rays = o.bounce_rays;
    bo.bounces = o.bounces;
    parallel_for(light.size(), [&](std::size_t i) {
      light[i].interreflected = bounce.irradiance(grid.sensors()[i].position, grid.sensors()[i].normal, bo).irradiance;
    });
  }
  const auto lux = [](const Xyz& e) { return sensor_lux(e); };

  if (o.format == "csv") {
    std::ostringstream csv;
    csv << kSensorColumns << '\n';
    for (std::size_t i = 0; i < light.size(); ++i) csv << sensor_csv_fields(grid.sensors()[i], light[i]) << '\n';
    if (o.out) write_file_atomically(*o.out, csv.str());
    else std::cout << csv.str();
    return;
  }
  if (o.format == "png") {
    PlanImage plan;
    plan.sensors = grid.sensors();
    for (const SensorLight& l : light) plan.lux.push_back(lux(l.total()));
    plan.spacing_m = o.grid;
    plan.windows = reference.windows();
    char title[200];
    std::snprintf(title, sizeof title, "%s, %s, sun azimuth %.1f deg elevation %.1f deg, sensors %.2f m above the floor",
                  scene.site.name.c_str(), chosen.when.c_str(), chosen.position.azimuth_deg, chosen.position.elevation_deg,
                  o.height);
    plan.title = title;
    write_plan_png(*o.out, plan);
    return;
  }
  // EXR: one pixel per grid point (row 0 north), through the frame writer: rgb is the linear sRGB of
  // the light scaled so that 0.2126 R + 0.7152 G + 0.0722 B is the illuminance in lux, the
  // "luminance" channel holds that illuminance, "sunlit" its direct share; points without floor are 0.
  double x0 = 1e300, y1 = -1e300, x1 = -1e300, y0 = 1e300;
  for (const Sensor& s : grid.sensors()) {
    x0 = std::min(x0, s.position.x), x1 = std::max(x1, s.position.x);
    y0 = std::min(y0, s.position.y), y1 = std::max(y1, s.position.y);
  }
  FrameImage img;
  img.width = static_cast<int>(std::lround((x1 - x0) / o.grid)) + 1;
  img.height = static_cast<int>(std::lround((y1 - y0) / o.grid)) + 1;
  const std::size_t n = static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height);
  img.rgb.assign(3 * n, 0.f);
  img.luminance.assign(n, 0.f);
  img.sunlit.assign(n, 0.f);
  img.pane.assign(n, -1);
  for (std::size_t i = 0; i < light.size(); ++i) {
    const glm::dvec3 p = grid.sensors()[i].position;
    const auto col = static_cast<std::size_t>(std::lround((p.x - x0) / o.grid));
    const auto row = static_cast<std::size_t>(std::lround((y1 - p.y) / o.grid));
    const std::size_t k = row * static_cast<std::size_t>(img.width) + col;
    const Xyz e = light[i].total();
    const Rgb c = xyz_to_linear_srgb(e);
    img.rgb[3 * k] = static_cast<float>(kMaxLuminousEfficacy * c.r);
    img.rgb[3 * k + 1] = static_cast<float>(kMaxLuminousEfficacy * c.g);
    img.rgb[3 * k + 2] = static_cast<float>(kMaxLuminousEfficacy * c.b);
    img.luminance[k] = static_cast<float>(lux(e));
    img.sunlit[k] = e.y > 0 ? static_cast<float>(light[i].direct.y / e.y) : 0.f;
  }
  img.metadata["vitrail"] = kVersion;
  img.metadata["scene"] = scene.file.string();
  img.metadata["time"] = chosen.when;
  img.metadata["channels"] = "R,G,B: linear sRGB of the light, scaled so that its luminance weights give lux; Y: illuminance lux; sunlit: direct share";
  img.metadata["grid"] = "west edge x = " + g6(x0) + " m, north edge y = " + g6(y1) + " m, spacing " + g6(o.grid) + " m";
  write_exr(*o.out, img, false);
}

}  // namespace

void add_illuminance_command(CLI::App& app) {
  auto o = std::make_shared<IlluminanceOptions>();
  CLI::App* cmd = app.add_subcommand("illuminance", "The interior's floor in lux at one instant, on a grid of sensors");
  add_scene_options(*cmd, o->scene, "Scene file or bundled id, with an [interior] (default: st-vitus)");
  cmd->add_option("--time", o->time, "Instant, ISO 8601 (local time of the scene's zone unless it has an offset)");
  cmd->add_option("--sun", o->sun, "What-if sun position AZ,EL in degrees (east of north, elevation)");
  cmd->add_option("--grid", o->grid, "Sensor spacing, metres (0.05..50)")->capture_default_str();
  cmd->add_option("--height", o->height, "Sensor height above the floor, metres (0..100)")->capture_default_str();
  cmd->add_option("--format", o->format, "csv, png (false-colour plan) or exr")->capture_default_str();
  cmd->add_option("--samples", o->samples, "Directions over the sun's disk per sensor (1..256)")->capture_default_str();
  cmd->add_option("--out", o->out, "Output file (default for csv: standard output)");
  cmd->add_option("--bounce-reference", o->bounce_rays,
                  "interreflected_lux from the Embree bounce reference with N hemisphere rays per sensor (slow; "
                  "default: the uniform split-flux estimate)");
  cmd->add_option("--bounces", o->bounces, "Diffuse bounces of --bounce-reference (1..10)")->capture_default_str();
  cmd->add_flag("--exact", o->exact, "Sky term from every pane's exact form factor (the reference; default: far panes clustered, p95 error 0.16 %)");
  add_sky_options(*cmd, o->sky);
  cmd->callback([o] { run(*o); });
}

}  // namespace vitrail::app
