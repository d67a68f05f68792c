#include "app/gui_workers.h"

#include <algorithm>

namespace vitrail::app::gui {

void SeriesWorker::start(const Scene& scene, const FrameOptions& options, CivilDate date, Microseconds step,
                         const Camera& camera, int width, int height) {
  stop();
  cancel_ = false;
  busy_ = true;
  auto copy = std::make_shared<const Scene>(scene);
  thread_ = std::thread([this, copy, options, date, step, camera, width, height] {
    try {
      const FramePipeline pipeline(*copy, options);
      const ExposureMeter meter(*copy, camera, pipeline.features(), width, height);
      auto s = compute_day_series(pipeline, date, Zone::parse(copy->site.zone), step, &cancel_, &meter);
      if (s) {
        std::lock_guard lock(mutex_);
        result_ = std::make_shared<const DaySeries>(std::move(*s));
      }
    } catch (const std::exception& e) {
      std::lock_guard lock(mutex_);
      error_ = e.what();
    }
    busy_ = false;
  });
}

void SeriesWorker::stop() {
  cancel_ = true;
  if (thread_.joinable()) thread_.join();
}

std::shared_ptr<const DaySeries> SeriesWorker::take() {
  std::lock_guard lock(mutex_);
  return std::exchange(result_, nullptr);
}

std::string SeriesWorker::error() {
  std::lock_guard lock(mutex_);
  return error_;
}

ExportJob::~ExportJob() {
  cancel_ = true;
  if (thread_.joinable()) thread_.join();
}

void ExportJob::start(TimelapseSettings options) {
  if (running_) return;
  if (thread_.joinable()) thread_.join();
  cancel_ = false;
  running_ = true;
  done_ = 0, total_ = 1;
  {
    std::lock_guard lock(mutex_);
    pass_ = "starting";
    message_.clear();
    failed_ = false;
  }
  options.cancel = &cancel_;
  options.progress = [this](const char* pass, std::size_t done, std::size_t total) {
    {
      std::lock_guard lock(mutex_);
      pass_ = pass;
    }
    done_ = done, total_ = std::max<std::size_t>(total, 1);
  };
  thread_ = std::thread([this, options] {
    std::string message = "exported to " + options.out.string();
    bool failed = false;
    try {
      run_timelapse(options);
    } catch (const std::exception& e) {
      message = std::string("export failed: ") + e.what();
      failed = true;
    }
    {
      std::lock_guard lock(mutex_);
      message_ = message;
      failed_ = failed;
    }
    running_ = false;
  });
}

void ExportJob::wait() {
  if (thread_.joinable()) thread_.join();
}

std::pair<std::string, float> ExportJob::progress() {
  std::lock_guard lock(mutex_);
  return {pass_, static_cast<float>(done_.load()) / static_cast<float>(total_.load())};
}

std::pair<std::string, bool> ExportJob::result() {
  std::lock_guard lock(mutex_);
  return {message_, failed_};
}

}  // namespace vitrail::app::gui
