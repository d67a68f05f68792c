// `vitrail gui`: the scrubbing GUI's command line (app/gui.h, docs/gui.md).
#include <memory>

#include "app/commands.h"
#include "app/gui.h"
#include "app/scene_option.h"

namespace vitrail::app {

void add_gui_command(CLI::App& app) {
  auto o = std::make_shared<GuiOptions>();
  CLI::App* cmd = app.add_subcommand("gui", "Scrub the time of day and watch the windows change (GLFW + Dear ImGui)");
  add_scene_options(*cmd, o->scene, o->site);
  cmd->add_option("--time", o->time, "Start instant, ISO 8601 (local time of the scene's zone unless it has an offset); default now");
  cmd->add_option("--fidelity", o->fidelity, "draft, balanced or reference (default: the scene's)");
  cmd->add_option("--optics", o->optics, "paper or full")->capture_default_str();
  cmd->add_option("--exposure", o->exposure,
                  "auto-fixed (or auto: one EV100 for the day, metered from the glass in view), adapt[:SECONDS] (eye "
                  "adaptation, default 600 s of simulated time) or an EV100")->capture_default_str();
  cmd->add_option("--adaptation", o->adaptation,
                  "Colour: room (the eye adapted to the light of the room, CIECAM02) or none (as measured)")
      ->capture_default_str();
  cmd->add_option("--glare", o->glare,
                  "The eye's disability glare around bright glass (CIE 146:2002 Stiles-Holladay): on (a 25-year-old's "
                  "eye), off, or the observer's age in years")->capture_default_str();
  cmd->add_flag("--false-color", o->false_color, "Start with the viewport in false colour (log cd/m2 bands, a legend)");
  cmd->add_option("--view", o->view, "Start from a named view: default, plan or one of the scene's [[view]]s");
  cmd->add_option("--haze", o->haze, "Light shafts, S[,G[,A]] as render's --haze (0 = off)")->capture_default_str();
  cmd->add_option("--width", o->width, "Window width, screen coordinates")->capture_default_str();
  cmd->add_option("--height", o->height, "Window height, screen coordinates")->capture_default_str();
  cmd->add_option("--screenshot", o->screenshot, "Save the whole window as PNG after the last frame");
  cmd->add_option("--quit-after-frames", o->quit_after_frames, "Quit after N frames (and the script)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--script", o->script, "Replay UI actions from FILE, one a frame (docs/gui.md)");
  cmd->callback([o] { run_gui(*o); });
}

}  // namespace vitrail::app
