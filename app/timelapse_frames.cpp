// The time-lapse's frames pass (app/timelapse_common.h): the GPU renders each instant of the run's
// share while writer threads encode the earlier ones (EXR, PNG); complete frames are kept (--resume).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <memory>
#include <mutex>
#include <thread>

#include "app/image_io.h"
#include "core/glare.h"
#include "app/timelapse_common.h"
#include "core/exposure.h"
#include "core/text.h"
#include "gpu/context.h"
#include "gpu/renderer.h"
#include "vitrail/version.h"

namespace vitrail::app::timelapse {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Writer threads with a bounded queue: the GPU renders the next frame while earlier ones are encoded.
class Writers {
public:
  Writers(unsigned threads, std::size_t capacity) : capacity_(capacity) {
    for (unsigned t = 0; t < threads; ++t) pool_.emplace_back([this] { work(); });
  }
  ~Writers() {
    try {
      finish();
    } catch (...) {  // unwinding already (a cancel, a failed render): the first error is the one to report
    }
  }
  void push(std::function<void()> job) {
    std::unique_lock lock(mutex_);
    space_.wait(lock, [&] { return queue_.size() < capacity_; });
    queue_.push_back(std::move(job));
    ready_.notify_one();
  }
  // Waits for every job; rethrows the first error.
  void finish() {
    {
      std::unique_lock lock(mutex_);
      done_ = true;
      ready_.notify_all();
    }
    for (std::thread& t : pool_)
      if (t.joinable()) t.join();
    pool_.clear();
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
  }

private:
  void work() {
    for (;;) {
      std::function<void()> job;
      {
        std::unique_lock lock(mutex_);
        ready_.wait(lock, [&] { return done_ || !queue_.empty(); });
        if (queue_.empty()) return;
        job = std::move(queue_.front());
        queue_.pop_front();
        space_.notify_one();
      }
      try {
        job();
      } catch (...) {
        std::lock_guard lock(mutex_);
        if (!error_) error_ = std::current_exception();
      }
    }
  }
  std::size_t capacity_;
  std::mutex mutex_;
  std::condition_variable ready_, space_;
  std::deque<std::function<void()>> queue_;
  std::vector<std::thread> pool_;
  bool done_ = false;
  std::exception_ptr error_;
};

class Progress {
public:
  Progress(std::size_t total, const char* what) : total_(total), what_(what), tty_(::isatty(2) == 1), t0_(Clock::now()) {}
  void step() {
    ++done_;
    const double s = seconds_since(t0_), rate = done_ / std::max(s, 1e-9);
    const double eta = (total_ - done_) / std::max(rate, 1e-9);
    if (!tty_) {
      // A log (a pipe, a file, a Slurm job's output): a plain line at every 5 % and at the end.
      const std::size_t twentieths = 20 * done_ / std::max<std::size_t>(total_, 1);
      if (twentieths == last_twentieth_ && done_ != total_) return;
      last_twentieth_ = twentieths;
      std::fprintf(stderr, "vitrail: %s %zu/%zu (%zu %%), %.1f/s, ETA %d:%02d\n", what_, done_, total_,
                   100 * done_ / std::max<std::size_t>(total_, 1), rate, static_cast<int>(eta) / 60,
                   static_cast<int>(eta) % 60);
      return;
    }
    const int width = 30, filled = static_cast<int>(width * done_ / std::max<std::size_t>(total_, 1));
    std::fprintf(stderr, "\r[%s%s] %zu/%zu %s, %.1f/s, ETA %d:%02d ", std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(width - filled), ' ').c_str(), done_, total_, what_, rate,
                 static_cast<int>(eta) / 60, static_cast<int>(eta) % 60);
    if (done_ == total_) std::fprintf(stderr, "\n");
  }

private:
  std::size_t total_, done_ = 0, last_twentieth_ = 0;
  const char* what_;
  bool tty_;
  Clock::time_point t0_;
};

// One warning line per run of consecutive entirely black frames with the same reason (a night is one
// line, not a line a frame): "vitrail: warning: 12 frames 00:00-00:55 are entirely black: <why>".
void warn_black_frames(const std::vector<std::string>& black, const std::vector<Instant>& instants, const Zone& zone) {
  for (std::size_t i = 0; i < black.size();) {
    if (black[i].empty()) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j + 1 < black.size() && black[j + 1] == black[i]) ++j;
    const std::size_t n = j - i + 1;
    // HH:MM within one local date; a run over several dates names the instants in full.
    const bool dated = local_date(instants.front(), zone) != local_date(instants.back(), zone);
    const auto at = [&](Instant t) { return dated ? format_iso8601(t, zone) : format_local_clock(t, zone, false); };
    std::string when = at(instants[i]);
    if (n > 1) {
      when += '-';
      when += at(instants[j]);
    }
    std::fprintf(stderr, "vitrail: warning: %zu frame%s at %s %s entirely black: %s\n", n, n > 1 ? "s" : "", when.c_str(),
                 n > 1 ? "are" : "is", black[i].c_str());
    i = j + 1;
  }
}

}  // namespace

FramesDone frames_pass(const FramesJob& job) {
  FramesDone done_;
  const Scene& scene = job.scene;
  const Zone& zone = job.zone;
  const gpu::GlContext context = gpu::GlContext::headless();
  done_.renderer = context.renderer_string();
  // The AOVs only when EXR frames are written (PNG-only time-lapses draw no extra buffers).
  gpu::Renderer renderer(scene, job.pipeline.features(), job.width, job.height, {}, /*aovs=*/job.exr);
  const auto image_of = [&](const Frame& frame) { return frame_image(renderer.render(frame.lighting)); };
  const unsigned threads = job.jobs > 0 ? job.jobs : std::max(1u, std::thread::hardware_concurrency());
  Writers writers(threads, threads + 1);
  Progress progress(job.mine.size(), "frames");
  std::vector<std::string> black(job.instants.size());  // per instant: why its PNG is entirely black, or ""
  std::size_t done = 0;
  const std::optional<FalseColorScale>& false_color = job.false_color;
  // The eye's glare on the PNGs (core/glare.h), one kernel for the run's camera.
  std::optional<GlareKernel> glare;
  if (job.glare) glare = view_glare_kernel(scene.camera.fov_deg, job.height, *job.glare);
  for (std::size_t i : job.mine) {
    job.report("frames", done++, job.mine.size());
    const std::string stem = frame_stem(i);
    const fs::path exr = job.dir / (stem + ".exr"), png = job.dir / (stem + ".png");
    if ((!job.exr || fs::exists(exr)) && (!job.png || fs::exists(png))) {
      ++done_.skipped;  // complete: files only appear under their final name once written
      progress.step();
      continue;
    }
    const Instant t = job.instants[i];
    const Frame frame = job.pipeline.at(t);
    auto image = std::make_shared<FrameImage>(image_of(frame));
    if (scene.interior)
      image->adaptation = frame_adaptation(frame.lighting.interior,
                                           in_view(image->rgb, image->surface, scene.interior->mean_reflectance), job.adaptation);
    image->metadata = {{"vitrail:version", kVersion}, {"vitrail:utc", format_iso8601(t, Zone::utc())},
                       {"vitrail:zone", scene.site.zone}, {"vitrail:local", format_iso8601(t, zone)},
                       {"vitrail:latitude", fixed(scene.site.observer.latitude_deg, 6)},
                       {"vitrail:longitude", fixed(scene.site.observer.longitude_deg, 6)},
                       {"vitrail:sun_azimuth", fixed(frame.sun.azimuth_deg, 4)},
                       {"vitrail:sun_elevation", fixed(frame.sun.elevation_deg, 4)},
                       {"vitrail:fidelity", scene.fidelity.to_string()}, {"vitrail:renderer", done_.renderer},
                       {"vitrail:ev100", fixed(job.ev100[i], 4)}};
    // The instant's own local date: a run may cross midnight.
    const std::string label = format_date(local_date(t, zone)) + " " + format_local_clock(t, zone, false) + " " + scene.site.zone +
                              "\nsun azimuth " + fixed(frame.sun.azimuth_deg, 1) + " deg, elevation " +
                              fixed(frame.sun.elevation_deg, 1) + " deg";
    const double ev_png = job.ev100[i];
    const bool want_exr = job.exr && !fs::exists(exr), want_png = job.png && !fs::exists(png);
    const bool daylight = frame.direct_normal_lux > 0 || frame.diffuse_horizontal_lux > 0;
    writers.push([image, exr, png, label, ev_png, want_exr, want_png, daylight, i, &false_color, &black, &glare] {
      if (want_exr) write_exr(exr, *image, /*half_float=*/true);
      if (want_png && glare) apply_glare(image->rgb, image->width, image->height, *glare);  // after the EXR: it stays linear
      if (want_png && vitrail::app::write_png(png, *image, ev_png, label, false_color ? &*false_color : nullptr))
        black[i] = black_frame_reason(*image, daylight, ev_png);
    });
    ++done_.rendered;
    progress.step();
  }
  writers.finish();
  job.report("frames", job.mine.size(), job.mine.size());
  warn_black_frames(black, job.instants, zone);
  return done_;
}

}  // namespace vitrail::app::timelapse
