// `vitrail timelapse`: the product's main job — a day of a cathedral window (app/timelapse.h). The
// options' strings are parsed here, once, into the engine's typed TimelapseSettings.
#include <memory>

#include "app/commands.h"
#include "app/gui_model.h"
#include "app/image_io.h"
#include "app/scene_option.h"
#include "app/timelapse.h"
#include "core/error.h"
#include "core/text.h"

namespace vitrail::app {

namespace {

// The command line as typed.
struct TimelapseArgs {
  std::string scene;
  std::optional<std::string> site, date, from, to;
  std::string step = "5min";
  std::string out = "timelapse";
  std::optional<std::string> fidelity;
  std::string frames = "exr,png,mp4";
  int width = 1280, height = 720;
  std::string exposure = "auto-fixed";
  std::string adaptation = "room";
  std::string glare = "on";
  bool false_color = false;
  std::optional<std::string> false_color_range;
  std::optional<double> fps;
  std::string optics = "full";
  std::optional<std::string> shard;
  bool resume = false, force = false;
  int jobs = 0;
  std::vector<std::string> merge;
  std::optional<std::string> sky, weather;
  bool sensors = false;
  std::optional<double> sensor_grid, sensor_height;
};

// The door: every string into its typed value, each bad one an InputError naming its option and text.
TimelapseSettings settings_of(const TimelapseArgs& a) {
  TimelapseSettings s;
  s.out = a.out;
  s.force = a.force;
  for (const std::string& d : a.merge) s.merge.emplace_back(d);
  if (!a.sensors && (a.sensor_grid || a.sensor_height))
    throw InputError(std::string(a.sensor_grid ? "--sensor-grid" : "--sensor-height") + " needs --sensors");
  if (a.sensors && !s.merge.empty())
    throw InputError("--sensors and --merge exclude each other: shards have no floor sensors (run --sensors without --shard)");
  if (!s.merge.empty()) return s;  // a merge takes its settings from the shards' manifests
  if (a.sensors) {
    TimelapseSensors ts;
    if (a.sensor_grid) ts.grid_m = *a.sensor_grid;
    if (a.sensor_height) ts.height_m = *a.sensor_height;
    if (!(ts.grid_m >= 0.05 && ts.grid_m <= 50)) throw InputError("--sensor-grid " + round_trip(ts.grid_m) + ": expected 0.05..50 metres");
    if (!(ts.height_m >= 0 && ts.height_m <= 100))
      throw InputError("--sensor-height " + round_trip(ts.height_m) + ": expected 0..100 metres above the floor");
    if (a.shard)
      throw InputError("--sensors and --shard exclude each other: the plans share one lux scale over the whole run, so "
                       "run --sensors without --shard");
    s.sensors = ts;
  }
  s.frames = parse_frame_set(a.frames);
  if (a.shard) s.shard = parse_shard(*a.shard);
  s.exposure = parse_exposure(a.exposure);
  s.adaptation = parse_adaptation(a.adaptation);
  s.glare = parse_glare(a.glare);
  check_image_size(a.width, a.height);
  s.width = a.width, s.height = a.height;
  if (a.jobs < 0 || a.jobs > 256) throw InputError("--jobs must be 0..256 (0: one per hardware thread)");
  s.jobs = static_cast<unsigned>(a.jobs);
  s.step = {parse_duration(a.step), a.step};
  if (a.fps && !(*a.fps >= 1 && *a.fps <= 120)) throw InputError("--fps " + round_trip(*a.fps) + ": expected 1..120 instants a second");
  s.fps = a.fps;
  if (a.date) s.date = parse_date(*a.date);
  if (a.from) s.from = parse_day_clock(*a.from, "from");
  if (a.to) s.to = parse_day_clock(*a.to, "to");
  if (a.fidelity) s.fidelity = Fidelity::preset_named(*a.fidelity);
  s.optics = parse_optics_model(a.optics);
  s.false_color = a.false_color;
  if (a.false_color_range) s.false_color_range = Spelled<FalseColorScale>{parse_false_color_range(*a.false_color_range), *a.false_color_range};
  s.sky = parse_sky_choice(a.sky, a.weather);
  s.resume = a.resume;
  s.scene = resolve_scene(a.scene);
  if (a.site) s.site = gui::parse_site_spec(*a.site);
  return s;
}

}  // namespace

void add_timelapse_command(CLI::App& app) {
  auto o = std::make_shared<TimelapseArgs>();
  CLI::App* cmd = app.add_subcommand("timelapse", "A day of the windows: per-pane series, charts, frames, manifest");
  add_scene_options(*cmd, o->scene, o->site);
  cmd->add_option("--date", o->date,
                  "Local date YYYY-MM-DD of sunrise, sunset, HH:MM and the default window (default: the date of a dated "
                  "--from or --to, else today in the scene's zone)");
  cmd->add_option("--from", o->from,
                  "First instant: local HH:MM, a local date-time YYYY-MM-DDTHH:MM[+hh:mm], or sunrise (default: sunrise - 1 h; "
                  "the whole day in polar day/night)");
  cmd->add_option("--to", o->to,
                  "Last instant, inclusive: local HH:MM, YYYY-MM-DDTHH:MM[+hh:mm] (a run may cross midnight and span days), or "
                  "sunset, even after midnight (default: sunset + 1 h)");
  cmd->add_option("--step", o->step, "Time step: 1min, 5min, 1h, 00:10")->capture_default_str();
  cmd->add_option("--out", o->out, "Output directory")->capture_default_str();
  cmd->add_flag("--force", o->force,
                "Replace an existing --out: the run writes into a temporary sibling that replaces it only when complete");
  cmd->add_option("--fidelity", o->fidelity, "draft, balanced or reference (default: the scene's)");
  cmd->add_option("--frames", o->frames, "Any of exr,png,mp4 (comma separated), or none")->capture_default_str();
  cmd->add_option("--width", o->width, "Frame width")->capture_default_str();
  cmd->add_option("--height", o->height, "Frame height")->capture_default_str();
  cmd->add_option("--exposure", o->exposure,
                  "auto-fixed (one EV100 for the run, metered from the glass in view over its frames), adapt[:SECONDS] "
                  "(eye adaptation, default 600 s of simulated time) or an EV100")->capture_default_str();
  cmd->add_option("--adaptation", o->adaptation,
                  "PNG and MP4 colour: room (each frame as the eye adapted to the light of the room sees it, CIECAM02) "
                  "or none (as measured)")->capture_default_str();
  cmd->add_option("--glare", o->glare,
                  "PNG and MP4: the eye's disability glare around bright glass (CIE 146:2002 Stiles-Holladay): on (a "
                  "25-year-old's eye), off, or the observer's age in years (not in false colour)")->capture_default_str();
  cmd->add_flag("--false-color", o->false_color,
                "PNG and MP4 frames in false colour: bands of log luminance with a cd/m2 legend");
  cmd->add_option("--false-color-range", o->false_color_range,
                  "MIN,MAX cd/m2 of the false-colour scale, whole decades apart (default: 5 decades below the "
                  "run's exposure white); implies --false-color");
  cmd->add_option("--fps", o->fps, "MP4 instants per second (default: the day lasts about 20 s; below 24 "
                  "the video is blended up to 24 fps)");
  cmd->add_option("--optics", o->optics, "paper or full")->capture_default_str();
  cmd->add_option("--sky", o->sky, "clear, overcast, cie:N (1-16) or epw (default: clear, epw with --weather)");
  cmd->add_option("--weather", o->weather, "EnergyPlus weather file (.epw): beam and Perez sky from its hourly records");
  cmd->add_option("--shard", o->shard, "Render every N-th instant starting at I: I/N (for batch arrays)");
  cmd->add_flag("--resume", o->resume, "Continue a run in --out: skip complete frames (refuses if the settings differ)");
  cmd->add_option("--jobs", o->jobs, "Writer threads (0: one per hardware thread)")->capture_default_str();
  cmd->add_option("--merge", o->merge, "Merge these shard directories into --out")->expected(1, -1);
  cmd->add_flag("--sensors", o->sensors,
                "The interior's floor grid per instant: sensors.csv, plan-NNNNN.png and plan.mp4 (needs an [interior]; "
                "not with --shard)");
  cmd->add_option("--sensor-grid", o->sensor_grid, "--sensors spacing, metres (0.05..50; default 0.5)");
  cmd->add_option("--sensor-height", o->sensor_height, "--sensors height above the floor, metres (0..100; default 0)");
  cmd->callback([o] { run_timelapse(settings_of(*o)); });
}

}  // namespace vitrail::app
