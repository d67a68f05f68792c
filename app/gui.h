#pragma once
// `vitrail gui`: the time-of-day scrubbing GUI (GLFW + OpenGL 4.5 + Dear ImGui, docs/gui.md). The
// viewport shows the scene's windows through the same renderer and exposure as `vitrail render`.
#include <optional>
#include <string>

namespace vitrail::app {

struct GuiOptions {
  std::string scene;                    ///< empty: the bundled default scene
  std::optional<std::string> time;      ///< ISO 8601 (local time of the scene's zone unless it has an offset); default now
  std::optional<std::string> site;      ///< bundled id or LAT,LON[,ELEVATION],ZONE instead of the scene's
  std::optional<std::string> fidelity;  ///< draft | balanced | reference; default the scene's
  std::string optics = "full";
  std::string exposure = "auto";        ///< auto-fixed (or auto: the day's glass in view) | adapt[:SECONDS] | EV100
  bool false_color = false;             ///< start with the viewport in false colour (core/false_color.h)
  std::string adaptation = "room";      ///< room | none: the eye's chromatic adaptation (core/chromatic_adaptation.h)
  std::string view;                     ///< a named view to start from (core/scene.h view_camera); empty: the scene's camera
  std::string haze = "0";               ///< light shafts, as render's --haze (core/haze.h); 0 = off
  std::string glare = "on";             ///< on | off | the observer's age: the eye's disability glare (core/glare.h)
  int width = 1280, height = 720;       ///< window size, screen coordinates
  std::optional<std::string> screenshot;  ///< PNG of the whole window after the last frame
  int quit_after_frames = 0;            ///< 0: run until the window is closed
  std::optional<std::string> script;    ///< UI actions to replay, one a frame (docs/gui.md)
};

/// Opens the window and runs until it is closed (or the frames/script end). InputError for bad options,
/// a bad script or no window system; std::runtime_error when the GL reported errors during the run.
void run_gui(const GuiOptions& options);

}  // namespace vitrail::app
