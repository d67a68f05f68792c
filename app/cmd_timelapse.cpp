// `vitrail timelapse`: the product's main job — a day of a cathedral window (app/timelapse.h).
#include <memory>

#include "app/commands.h"
#include "app/gui_model.h"
#include "app/scene_option.h"
#include "app/timelapse.h"

namespace vitrail::app {

void add_timelapse_command(CLI::App& app) {
  auto o = std::make_shared<TimelapseOptions>();
  CLI::App* cmd = app.add_subcommand("timelapse", "A day of the windows: per-pane series, charts, frames, manifest");
  auto site = std::make_shared<std::optional<std::string>>();
  add_scene_options(*cmd, o->scene, *site);
  cmd->add_option("--date", o->date, "Local date YYYY-MM-DD (default: today in the scene's zone)");
  cmd->add_option("--from", o->from, "First instant: local HH:MM or sunrise (default: sunrise - 1 h; the whole day in polar day/night)");
  cmd->add_option("--to", o->to, "Last instant, inclusive: local HH:MM or sunset (default: sunset + 1 h)");
  cmd->add_option("--step", o->step, "Time step: 1min, 5min, 1h, 00:10")->capture_default_str();
  cmd->add_option("--out", o->out, "Output directory")->capture_default_str();
  cmd->add_option("--fidelity", o->fidelity, "draft, balanced or reference (default: the scene's)");
  cmd->add_option("--frames", o->frames, "Any of exr,png,mp4 (comma separated), or none")->capture_default_str();
  cmd->add_option("--width", o->width, "Frame width")->capture_default_str();
  cmd->add_option("--height", o->height, "Frame height")->capture_default_str();
  cmd->add_option("--exposure", o->exposure,
                  "auto-fixed (one EV100 for the run, metered from the glass in view over its frames), adapt[:SECONDS] "
                  "(eye adaptation, default 600 s of simulated time) or an EV100")->capture_default_str();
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
  cmd->callback([o, site] {
    if (*site) o->site = gui::parse_site_spec(**site);
    run_timelapse(*o);
  });
}

}  // namespace vitrail::app
