#pragma once
// The GUI's worker threads (docs/gui.md "What is computed when"): the day's per-pane series on a
// pipeline of its own over a copy of the scene, and "Export this day" (run_timelapse with its own
// headless context). The window thread starts them, polls them once a frame and never waits on them
// except to cancel.
#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <utility>

#include "app/gui_model.h"
#include "app/timelapse.h"

namespace vitrail::app::gui {

class SeriesWorker {
public:
  ~SeriesWorker() { stop(); }
  /// Cancels and joins the previous job (it stops within one instant, a few ms), then starts one. The
  /// day's keys are metered for `camera` in an image of width × height (core/exposure.h).
  void start(const Scene& scene, const FrameOptions& options, CivilDate date, Microseconds step, const Camera& camera,
             int width, int height);
  void stop();
  bool busy() const { return busy_; }
  /// The finished series, once (nullptr until then and after).
  std::shared_ptr<const DaySeries> take();
  /// The last job's error, if it failed.
  std::string error();

private:
  std::thread thread_;
  std::atomic<bool> cancel_{false}, busy_{false};
  std::mutex mutex_;
  std::shared_ptr<const DaySeries> result_;
  std::string error_;
};

class ExportJob {
public:
  ~ExportJob();
  bool running() const { return running_; }
  /// Starts run_timelapse(options) unless one is running; its progress and cancel hooks are set here.
  void start(TimelapseSettings options);
  void cancel() { cancel_ = true; }
  void wait();
  /// (pass, fraction in [0, 1]) of a running export.
  std::pair<std::string, float> progress();
  /// ("exported to DIR" | "export failed: why", failed) of the last export; empty before the first ends.
  std::pair<std::string, bool> result();

private:
  std::thread thread_;
  std::atomic<bool> cancel_{false}, running_{false};
  std::atomic<std::size_t> done_{0}, total_{1};
  std::mutex mutex_;
  std::string pass_, message_;
  bool failed_ = false;
};

}  // namespace vitrail::app::gui
