#pragma once
// `vitrail timelapse`: a day of a scene's windows — per-pane series (panes.csv), charts, frames
// (EXR/PNG/MP4) and a manifest — with resumable, shardable runs and their merge (docs/timelapse.md).
#include <atomic>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/scene.h"

namespace vitrail::app {

struct TimelapseOptions {
  std::string scene;                 ///< empty: the bundled default scene
  std::optional<std::string> date;   ///< YYYY-MM-DD; default today in the scene's zone
  std::optional<std::string> from;   ///< HH:MM | sunrise; default sunrise − 1 h (whole day in polar day/night)
  std::optional<std::string> to;     ///< HH:MM | sunset; default sunset + 1 h
  std::string step = "5min";
  std::string out = "timelapse";
  std::optional<std::string> fidelity;  ///< draft | balanced | reference; default the scene's
  std::string frames = "exr,png,mp4";   ///< any of exr, png, mp4, or none
  int width = 1280, height = 720;
  std::string exposure = "auto-fixed";  ///< auto-fixed | adapt[:SECONDS] | EV100 (core/exposure.h)
  bool false_color = false;             ///< PNG/MP4 frames in false colour (core/false_color.h)
  std::optional<std::string> false_color_range;  ///< MIN,MAX cd/m2; implies false_color
  std::optional<double> fps;            ///< MP4 frames per second of instants; default: the run lasts ~20 s
  std::string optics = "full";
  std::optional<std::string> shard;     ///< I/N
  bool resume = false;
  int jobs = 0;                         ///< writer threads; 0 = hardware threads
  std::vector<std::string> merge;       ///< shard directories to merge into `out`
  std::optional<std::string> sky;       ///< --sky clear|overcast|cie:N|epw (core/sky_light.h)
  std::optional<std::string> weather;   ///< --weather FILE.epw

  // Set by the GUI's "Export this day" (not CLI options); each override is written into the
  // manifest's settings, so --resume refuses a run without it.
  std::optional<SceneSite> site;        ///< instead of the scene's site
  std::optional<Camera> camera;         ///< instead of the scene's camera
  /// Called on the running thread after each instant of a pass: ("series" | "frames", done, total).
  std::function<void(const char* pass, std::size_t done, std::size_t total)> progress;
  /// Checked between instants: when it turns true the run stops with an InputError("cancelled"),
  /// leaving a manifest that --resume continues.
  const std::atomic<bool>* cancel = nullptr;
};

/// Runs a time-lapse (or, with `merge`, merges shards). Throws InputError for bad options or a
/// manifest mismatch on --resume/--merge.
void run_timelapse(const TimelapseOptions& options);

}  // namespace vitrail::app
