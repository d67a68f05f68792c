#include "app/timelapse.h"

#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "app/charts.h"
#include "app/image_io.h"
#include "core/civil_time.h"
#include "core/error.h"
#include "core/exposure.h"
#include "core/frame.h"
#include "core/series.h"
#include "core/text.h"
#include "gpu/context.h"
#include "gpu/renderer.h"
#include "vitrail/version.h"

namespace vitrail::app {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

struct FrameKinds {
  bool exr = false, png = false, mp4 = false;
};

FrameKinds parse_frames(const std::string& text) {
  FrameKinds k;
  if (text == "none") return k;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    const std::string item(trim(std::string_view(text).substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (item == "exr") k.exr = true;
    else if (item == "png") k.png = true;
    else if (item == "mp4") k.mp4 = true;
    else throw InputError("--frames '" + text + "': '" + item + "' is not one of exr, png, mp4, none");
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return k;
}

std::string frames_string(const FrameKinds& k) {
  std::string s;
  for (auto [on, name] : {std::pair{k.exr, "exr"}, std::pair{k.png, "png"}, std::pair{k.mp4, "mp4"}})
    if (on) s += (s.empty() ? "" : ",") + std::string(name);
  return s.empty() ? "none" : s;
}

std::optional<std::pair<int, int>> parse_shard(const std::optional<std::string>& text) {
  if (!text) return std::nullopt;
  const auto slash = text->find('/');
  const auto i = parse_int(text->substr(0, slash));
  const auto n = slash == std::string::npos ? std::nullopt : parse_int(text->substr(slash + 1));
  if (!i || !n || *n < 1 || *i < 0 || *i >= *n)
    throw InputError("--shard '" + *text + "': expected I/N with 0 <= I < N, e.g. 0/4");
  return std::pair<int, int>{static_cast<int>(*i), static_cast<int>(*n)};
}

// "HH:MM" (or HH:MM:SS) of `date` in `zone`, or the keywords; `fallback` is the default instant.
Instant local_clock(const std::string& what, const std::string& text, CivilDate date, const Zone& zone) {
  try {
    return parse_iso8601(format_date(date) + "T" + text, zone, Choose::earliest);
  } catch (const InputError& e) {
    throw InputError("--" + what + " '" + text + "': expected HH:MM, sunrise or sunset (" + e.what() + ")");
  }
}

std::string pane_row(const SeriesFrame& f, const Scene& scene, std::size_t i, const std::string& utc, const std::string& local) {
  const PaneSample& p = f.panes[i];
  char buf[512];
  std::snprintf(buf, sizeof buf, "%s,%s,%.4f,%.4f,%s,%s,%.4f,%.4f,%.6g,%.6g,%.6g,%.6g,%.6g\n", utc.c_str(), local.c_str(),
                f.sun.azimuth_deg, f.sun.elevation_deg, scene.panes[i].id.c_str(), scene.panes[i].glass.c_str(),
                p.sunlit_fraction, p.sky_view, p.luminance_cd_m2, p.illuminance_lux, p.rgb.r, p.rgb.g, p.rgb.b);
  return buf;
}

const char* kCsvHeader =
    "time_utc,time_local,sun_azimuth,sun_elevation,pane,glass,sunlit_fraction,sky_view,luminance_cd_m2,"
    "illuminance_lux,r,g,b\n";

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
    if (!tty_) return;
    const double s = seconds_since(t0_), rate = done_ / std::max(s, 1e-9);
    const double eta = (total_ - done_) / std::max(rate, 1e-9);
    const int width = 30, filled = static_cast<int>(width * done_ / std::max<std::size_t>(total_, 1));
    std::fprintf(stderr, "\r[%s%s] %zu/%zu %s, %.1f/s, ETA %d:%02d ", std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(width - filled), ' ').c_str(), done_, total_, what_, rate,
                 static_cast<int>(eta) / 60, static_cast<int>(eta) % 60);
    if (done_ == total_) std::fprintf(stderr, "\n");
  }

private:
  std::size_t total_, done_ = 0;
  const char* what_;
  bool tty_;
  Clock::time_point t0_;
};

bool on_path(const char* program) {
  const char* path = std::getenv("PATH");
  if (!path) return false;
  std::stringstream dirs(path);
  for (std::string dir; std::getline(dirs, dir, ':');)
    if (!dir.empty() && ::access((fs::path(dir) / program).c_str(), X_OK) == 0) return true;
  return false;
}

json read_json(const fs::path& p) {
  std::ifstream in(p);
  if (!in) throw InputError(p.string() + ": cannot read the manifest");
  try {
    return json::parse(in);
  } catch (const std::exception& e) {
    throw InputError(p.string() + ": not a vitrail manifest (" + e.what() + ")");
  }
}

// The first setting that differs, as "key = a; this run has b", or empty.
std::string settings_difference(const json& a, const json& b, const std::set<std::string>& ignore = {}) {
  for (auto it = b.begin(); it != b.end(); ++it) {
    if (ignore.count(it.key())) continue;
    if (!a.contains(it.key())) return it.key() + " is missing";
    if (a[it.key()] != it.value()) return it.key() + " = " + a[it.key()].dump() + "; this run has " + it.value().dump();
  }
  return {};
}

struct Chart {
  ChartContext context;
  std::vector<PaneCurve> curves;
  std::vector<SunSample> sun;
  std::vector<WindowFacing> windows;
};

void write_charts(const fs::path& dir, const Chart& c) {
  write_text_file(dir / "panes.svg", panes_svg(c.context, c.curves));
  write_heatmap_png(dir / "heatmap.png", c.context, c.curves);
  write_text_file(dir / "sunpath.svg", sunpath_svg(c.context, c.sun, c.windows));
}

// frames/NNNNN.png → timelapse.mp4 at 24 fps through ffmpeg (temp name, then rename).
void make_mp4(const fs::path& dir) {
  const fs::path tmp = dir / ("timelapse.tmp-" + std::to_string(::getpid()) + ".mp4");
  const std::string cmd = "ffmpeg -loglevel error -y -framerate 24 -i '" + (dir / "frames" / "%05d.png").string() +
                          "' -c:v libx264 -pix_fmt yuv420p -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' '" + tmp.string() + "'";
  if (std::system(cmd.c_str()) != 0) {
    fs::remove(tmp);
    throw std::runtime_error("ffmpeg failed to encode timelapse.mp4");
  }
  fs::rename(tmp, dir / "timelapse.mp4");
}

double local_hours(Instant t, Instant midnight) { return std::chrono::duration<double, std::ratio<3600>>(t - midnight).count(); }

}  // namespace

// -------------------------------------------------------------------------------------------- run

namespace {

void run_single(const TimelapseOptions& o) {
  const auto t_start = Clock::now();
  const FrameKinds kinds = parse_frames(o.frames);
  const auto shard = parse_shard(o.shard);
  const ExposureSetting exposure = parse_exposure(o.exposure);
  if (o.width < 1 || o.height < 1 || o.width > 16384 || o.height > 16384) throw InputError("--width/--height must be 1..16384 pixels");
  if (o.jobs < 0 || o.jobs > 256) throw InputError("--jobs must be 0..256 (0: one per hardware thread)");
  const Microseconds step = parse_duration(o.step);

  Scene scene = load_scene(o.scene.empty() ? default_scene_path() : fs::path(o.scene));
  if (o.fidelity) scene.fidelity = Fidelity::preset_named(*o.fidelity);
  if (o.site) scene.site = *o.site;
  if (o.camera) scene.camera = *o.camera;
  const Zone zone = Zone::parse(scene.site.zone);
  const CivilDate date = o.date ? parse_date(*o.date) : local_date(date::floor<Microseconds>(std::chrono::system_clock::now()), zone);
  const Interval day = local_day(date, zone);
  FrameOptions fo;
  fo.optics = parse_optics_model(o.optics);
  const FramePipeline pipeline(scene, fo);
  const SunEvents ev = sun_events(day, pipeline.solar());

  // The instants: --from/--to local times of the date, both inclusive.
  // Events and instants are whole seconds, as the manifest writes them: a merge rebuilds the same charts.
  const auto whole = [](Instant t) { return date::round<std::chrono::seconds>(t); };
  const std::optional<Instant> rise = ev.sunrises.empty() ? std::nullopt : std::optional<Instant>(whole(ev.sunrises.front()));
  const std::optional<Instant> set = ev.sunsets.empty() ? std::nullopt : std::optional<Instant>(whole(ev.sunsets.back()));
  const std::optional<Instant> transit = ev.transit ? std::optional<Instant>(whole(*ev.transit)) : std::nullopt;
  const auto resolve = [&](const std::optional<std::string>& text, bool is_from) -> Instant {
    const char* what = is_from ? "from" : "to";
    if (text && (*text == "sunrise" || *text == "sunset")) {
      const auto& e = *text == "sunrise" ? rise : set;
      if (!e) throw InputError("--" + std::string(what) + " " + *text + ": there is none on " + format_date(date) + " (" + std::string(to_string(ev.state)) + ")");
      return *e;
    }
    if (text) return local_clock(what, *text, date, zone);
    if (is_from) return rise && ev.state == DayState::normal ? std::max(day.begin, *rise - std::chrono::hours{1}) : day.begin;
    return set && ev.state == DayState::normal ? std::min(day.end - step, *set + std::chrono::hours{1}) : day.end - step;
  };
  const Instant from = resolve(o.from, true), to = resolve(o.to, false);
  if (to < from) throw InputError("--to is before --from");
  std::vector<Instant> instants;
  for (Instant t = from; t <= to; t += step) instants.push_back(t);
  std::vector<std::size_t> mine;
  for (std::size_t i = 0; i < instants.size(); ++i)
    if (!shard || static_cast<int>(i % static_cast<std::size_t>(shard->second)) == shard->first) mine.push_back(i);

  const bool ffmpeg = on_path("ffmpeg");
  FrameKinds kinds_run = kinds;
  if (kinds.mp4 && !ffmpeg) std::fprintf(stderr, "vitrail: note: ffmpeg is not on PATH, so no timelapse.mp4 is made\n");
  if (kinds.mp4 && shard) std::fprintf(stderr, "vitrail: note: timelapse.mp4 is made when the shards are merged\n");
  kinds_run.mp4 = kinds.mp4 && ffmpeg && !shard;
  const bool write_png = kinds.png || kinds_run.mp4;
  // The automatic exposures meter every instant of the run, not only this shard's, so that shards and
  // resumed runs pick the same EV100s (docs/rendering.md "Display").
  const bool meter = (kinds.exr || write_png) && exposure.automatic();

  json settings;
  settings["scene"] = scene.file.string();
  settings["date"] = format_date(date);
  settings["from"] = format_iso8601(from, zone);
  settings["to"] = format_iso8601(to, zone);
  settings["step"] = o.step;
  settings["fidelity"] = scene.fidelity.to_string();
  settings["optics"] = std::string(to_string(fo.optics));
  settings["grid"] = pipeline.optics().grid().name();
  settings["frames"] = frames_string(kinds);
  settings["width"] = o.width;
  settings["height"] = o.height;
  settings["exposure"] = exposure.to_string();
  settings["shard"] = shard ? json(std::to_string(shard->first) + "/" + std::to_string(shard->second)) : json(nullptr);
  if (o.site) {
    const Observer& ob = o.site->observer;
    settings["site"] = {{"name", o.site->name}, {"latitude", ob.latitude_deg}, {"longitude", ob.longitude_deg},
                        {"elevation_m", ob.elevation_m}, {"timezone", o.site->zone}};
  }
  if (o.camera) {
    const Camera& c = *o.camera;
    settings["camera"] = {{"position", {c.position.x, c.position.y, c.position.z}},
                          {"look_at", {c.look_at.x, c.look_at.y, c.look_at.z}}, {"fov", c.fov_deg}};
  }
  const auto report = [&](const char* pass, std::size_t done, std::size_t total) {
    if (o.cancel && o.cancel->load(std::memory_order_relaxed)) throw InputError("cancelled");
    if (o.progress) o.progress(pass, done, total);
  };

  const fs::path dir = o.out;
  const fs::path manifest_path = dir / "manifest.json";
  if (o.resume && fs::exists(manifest_path)) {
    const json previous = read_json(manifest_path);
    const std::string diff = settings_difference(previous.value("settings", json::object()), settings);
    if (!diff.empty()) throw InputError("--resume: " + manifest_path.string() + " does not match this run: " + diff);
  } else if (!o.resume && fs::exists(manifest_path)) {
    throw InputError(dir.string() + " already holds a time-lapse (manifest.json): use --resume to continue it, or another --out");
  }
  fs::create_directories(dir / "frames");

  json manifest;
  manifest["vitrail"] = kVersion;
  manifest["complete"] = false;
  manifest["settings"] = settings;
  manifest["site"] = {{"name", scene.site.name}, {"latitude", scene.site.observer.latitude_deg},
                      {"longitude", scene.site.observer.longitude_deg}, {"elevation_m", scene.site.observer.elevation_m},
                      {"timezone", scene.site.zone}};
  const auto iso = [&](const std::optional<Instant>& t) { return t ? json(format_iso8601(*t, zone)) : json(nullptr); };
  manifest["day"] = {{"state", to_string(ev.state)}, {"sunrise", iso(rise)}, {"transit", iso(transit)}, {"sunset", iso(set)}};
  write_text_file(manifest_path, manifest.dump(2) + "\n");  // a killed run leaves the settings for --resume

  // Pass 1 (CPU): the series, panes.csv, the chart data and the exposure keys.
  const auto t_series = Clock::now();
  std::string csv = kCsvHeader;
  Chart chart;
  chart.context.site = scene.site.name;
  chart.context.date = format_date(date);
  chart.context.zone = scene.site.zone;
  chart.context.day_state = std::string(to_string(ev.state));
  if (rise) chart.context.sunrise_h = local_hours(*rise, day.begin);
  if (transit) chart.context.transit_h = local_hours(*transit, day.begin);
  if (set) chart.context.sunset_h = local_hours(*set, day.begin);
  for (const Pane& p : scene.panes)
    chart.curves.push_back({p.id, p.glass, scene.windows[static_cast<std::size_t>(p.window)].name, {}});
  for (const Window& w : scene.windows) chart.windows.push_back({w.name, w.facing_azimuth_deg});
  json instants_json = json::array();
  std::optional<ExposureMeter> meter_of;
  if (meter) meter_of.emplace(scene, scene.camera, pipeline.features(), o.width, o.height);
  std::vector<std::optional<double>> keys(instants.size());
  std::vector<bool> is_mine(instants.size(), false);
  for (std::size_t i : mine) is_mine[i] = true;
  for (std::size_t i = 0; i < instants.size(); ++i) {
    report("series", i, instants.size());
    if (!is_mine[i] && !meter) continue;
    const Instant t = instants[i];
    const Frame frame = pipeline.at(t);
    if (meter) keys[i] = meter_of->key(frame.lighting);
    if (!is_mine[i]) continue;
    const SeriesFrame f = series_frame(pipeline, frame);
    const std::string utc = format_iso8601(t, Zone::utc()), local = format_iso8601(t, zone);
    for (std::size_t p = 0; p < scene.panes.size(); ++p) {
      csv += pane_row(f, scene, p, utc, local);
      chart.curves[p].luminance_cd_m2.push_back(f.panes[p].luminance_cd_m2);
    }
    chart.context.hours.push_back(local_hours(t, day.begin));
    chart.sun.push_back({local_hours(t, day.begin), f.sun.azimuth_deg, f.sun.elevation_deg});
    json files = json::array();
    char name[32];
    std::snprintf(name, sizeof name, "%05zu", i);
    if (kinds.exr) files.push_back("frames/" + std::string(name) + ".exr");
    if (write_png) files.push_back("frames/" + std::string(name) + ".png");
    instants_json.push_back({{"index", i}, {"utc", utc}, {"local", local}, {"sun_azimuth", f.sun.azimuth_deg},
                             {"sun_elevation", f.sun.elevation_deg}, {"frames", files}});
  }
  write_text_file(dir / "panes.csv", csv);
  if (!shard) write_charts(dir, chart);
  const double series_s = seconds_since(t_series);

  // The EV100 of each instant (a frame without light, or a day without any, is black at any EV100: 0).
  std::vector<double> ev100(instants.size(), exposure.ev100);
  if (exposure.mode == ExposureSetting::Mode::auto_fixed) {
    ev100.assign(instants.size(), fixed_ev100(keys).value_or(0.0));
  } else if (exposure.mode == ExposureSetting::Mode::adapt) {
    std::vector<double> seconds;
    for (Instant t : instants) seconds.push_back(std::chrono::duration<double>(t - instants.front()).count());
    const auto adapted = adapted_ev100(keys, seconds, exposure.adapt_seconds);
    for (std::size_t i = 0; i < instants.size(); ++i) ev100[i] = adapted[i].value_or(0.0);
  }
  if (kinds.exr || write_png)
    for (json& inst : instants_json) inst["ev100"] = ev100[inst["index"].get<std::size_t>()];

  // Pass 2 (GPU): the frames, rendered while earlier ones are encoded and written.
  const auto t_frames = Clock::now();
  std::string renderer_name;
  std::size_t rendered = 0, skipped = 0;
  if (kinds.exr || write_png) {
    const gpu::GlContext context = gpu::GlContext::headless();
    renderer_name = context.renderer_string();
    gpu::Renderer renderer(scene, pipeline.features(), o.width, o.height);
    const auto image_of = [&](const Frame& frame) { return frame_image(renderer.render(frame.lighting)); };
    const unsigned threads = o.jobs > 0 ? static_cast<unsigned>(o.jobs) : std::max(1u, std::thread::hardware_concurrency());
    Writers writers(threads, threads + 1);
    Progress progress(mine.size(), "frames");
    std::size_t done = 0;
    for (std::size_t i : mine) {
      report("frames", done++, mine.size());
      char name[32];
      std::snprintf(name, sizeof name, "%05zu", i);
      const fs::path exr = dir / "frames" / (std::string(name) + ".exr"), png = dir / "frames" / (std::string(name) + ".png");
      if ((!kinds.exr || fs::exists(exr)) && (!write_png || fs::exists(png))) {
        ++skipped;  // complete: files only appear under their final name once written
        progress.step();
        continue;
      }
      const Instant t = instants[i];
      const Frame frame = pipeline.at(t);
      auto image = std::make_shared<FrameImage>(image_of(frame));
      image->metadata = {{"vitrail:version", kVersion}, {"vitrail:utc", format_iso8601(t, Zone::utc())},
                         {"vitrail:zone", scene.site.zone}, {"vitrail:local", format_iso8601(t, zone)},
                         {"vitrail:latitude", fixed(scene.site.observer.latitude_deg, 6)},
                         {"vitrail:longitude", fixed(scene.site.observer.longitude_deg, 6)},
                         {"vitrail:sun_azimuth", fixed(frame.sun.azimuth_deg, 4)},
                         {"vitrail:sun_elevation", fixed(frame.sun.elevation_deg, 4)},
                         {"vitrail:fidelity", scene.fidelity.to_string()}, {"vitrail:renderer", renderer_name},
                         {"vitrail:ev100", fixed(ev100[i], 4)}};
      const std::string label = format_date(date) + " " + format_local_clock(t, zone, false) + " " + scene.site.zone +
                                "\nsun azimuth " + fixed(frame.sun.azimuth_deg, 1) + " deg, elevation " +
                                fixed(frame.sun.elevation_deg, 1) + " deg";
      const double ev_png = ev100[i];
      const bool want_exr = kinds.exr && !fs::exists(exr), want_png = write_png && !fs::exists(png);
      writers.push([image, exr, png, label, ev_png, want_exr, want_png] {
        if (want_exr) write_exr(exr, *image, /*half_float=*/true);
        if (want_png) vitrail::app::write_png(png, *image, ev_png, label);
      });
      ++rendered;
      progress.step();
    }
    writers.finish();
    report("frames", mine.size(), mine.size());
  }
  if (kinds_run.mp4) make_mp4(dir);
  const double frames_s = seconds_since(t_frames);

  manifest["complete"] = true;
  // One EV100 for the run unless it adapts (then each instant carries its own).
  manifest["ev100"] = (kinds.exr || write_png) && exposure.mode != ExposureSetting::Mode::adapt ? json(ev100.front()) : json(nullptr);
  manifest["renderer"] = renderer_name.empty() ? json(nullptr) : json(renderer_name);
  manifest["instants"] = instants_json;
  manifest["timings"] = {{"series_s", series_s}, {"frames_s", frames_s}, {"total_s", seconds_since(t_start)},
                         {"frames_rendered", rendered}, {"frames_skipped", skipped}};
  write_text_file(manifest_path, manifest.dump(2) + "\n");
  std::printf("%s: %zu instants%s, %zu frames rendered (%zu already there), series %.1f s, frames %.1f s\n", dir.string().c_str(),
              mine.size(), shard ? (" of " + std::to_string(instants.size()) + " (shard " + settings["shard"].get<std::string>() + ")").c_str() : "",
              rendered, skipped, series_s, frames_s);
}

// ------------------------------------------------------------------------------------------- merge

void run_merge(const TimelapseOptions& o) {
  const fs::path out = o.out;
  if (fs::exists(out / "manifest.json")) throw InputError(out.string() + " already holds a time-lapse (manifest.json)");
  std::vector<json> manifests;
  for (const std::string& d : o.merge) {
    json m = read_json(fs::path(d) / "manifest.json");
    if (!m.value("complete", false)) throw InputError(d + ": the shard is not complete (run it again with --resume)");
    if (!manifests.empty()) {
      const std::string diff = settings_difference(m["settings"], manifests.front()["settings"], {"shard"});
      if (!diff.empty()) throw InputError("--merge: " + d + " does not match " + o.merge.front() + ": " + diff);
    }
    manifests.push_back(std::move(m));
  }
  // Rows of each instant, from every shard's panes.csv, in instant order.
  std::map<std::size_t, std::pair<json, std::string>> by_index;  // index → (instant, its CSV rows)
  for (std::size_t s = 0; s < manifests.size(); ++s) {
    std::ifstream in(fs::path(o.merge[s]) / "panes.csv");
    std::string line;
    std::getline(in, line);  // header
    std::map<std::string, std::string> rows;  // utc → rows
    while (std::getline(in, line)) rows[line.substr(0, line.find(','))] += line + "\n";
    for (const json& inst : manifests[s]["instants"]) {
      const std::size_t index = inst["index"].get<std::size_t>();
      if (by_index.count(index)) throw InputError("--merge: instant " + std::to_string(index) + " is in two shards");
      by_index[index] = {inst, rows[inst["utc"].get<std::string>()]};
      for (const json& f : inst["frames"]) {
        fs::create_directories(out / "frames");
        const fs::path src = fs::path(o.merge[s]) / f.get<std::string>(), dst = out / f.get<std::string>();
        const fs::path tmp = dst.string() + ".tmp-" + std::to_string(::getpid());
        fs::copy_file(src, tmp, fs::copy_options::overwrite_existing);
        fs::rename(tmp, dst);
      }
    }
  }
  fs::create_directories(out);
  // Rebuild the series of the whole day from the rows for the charts.
  const Scene scene = load_scene(manifests.front()["settings"]["scene"].get<std::string>());
  const Zone zone = Zone::parse(scene.site.zone);
  const CivilDate date = parse_date(manifests.front()["settings"]["date"].get<std::string>());
  const Interval day = local_day(date, zone);
  Chart chart;
  chart.context.site = scene.site.name;
  chart.context.date = format_date(date);
  chart.context.zone = scene.site.zone;
  const json& dj = manifests.front()["day"];
  chart.context.day_state = dj["state"].get<std::string>();
  const auto hours_of = [&](const json& v) -> std::optional<double> {
    if (v.is_null()) return std::nullopt;
    return local_hours(parse_iso8601(v.get<std::string>(), zone), day.begin);
  };
  chart.context.sunrise_h = hours_of(dj["sunrise"]);
  chart.context.transit_h = hours_of(dj["transit"]);
  chart.context.sunset_h = hours_of(dj["sunset"]);
  for (const Pane& p : scene.panes) chart.curves.push_back({p.id, p.glass, scene.windows[static_cast<std::size_t>(p.window)].name, {}});
  for (const Window& w : scene.windows) chart.windows.push_back({w.name, w.facing_azimuth_deg});
  std::string csv = kCsvHeader;
  json instants = json::array();
  for (const auto& [index, entry] : by_index) {
    const json& inst = entry.first;
    csv += entry.second;
    instants.push_back(inst);
    const double h = local_hours(parse_iso8601(inst["utc"].get<std::string>(), Zone::utc()), day.begin);
    chart.context.hours.push_back(h);
    chart.sun.push_back({h, inst["sun_azimuth"].get<double>(), inst["sun_elevation"].get<double>()});
    std::stringstream rows(entry.second);
    std::size_t p = 0;
    for (std::string row; std::getline(rows, row) && p < chart.curves.size(); ++p) {
      const auto fields = split_csv_line(row);
      chart.curves[p].luminance_cd_m2.push_back(parse_double(fields.at(8)).value_or(0.0));
    }
  }
  write_text_file(out / "panes.csv", csv);
  write_charts(out, chart);
  if (parse_frames(manifests.front()["settings"]["frames"].get<std::string>()).mp4) {
    if (on_path("ffmpeg")) make_mp4(out);
    else std::fprintf(stderr, "vitrail: note: ffmpeg is not on PATH, so no timelapse.mp4 is made\n");
  }
  json manifest = manifests.front();
  manifest["settings"]["shard"] = nullptr;
  manifest["instants"] = instants;
  manifest["merged_from"] = o.merge;
  json timings = json::object();
  for (const json& m : manifests) timings[m["settings"]["shard"].is_null() ? "all" : m["settings"]["shard"].get<std::string>()] = m["timings"];
  manifest["timings"] = timings;
  write_text_file(out / "manifest.json", manifest.dump(2) + "\n");
  std::printf("%s: merged %zu shards, %zu instants\n", out.string().c_str(), manifests.size(), instants.size());
}

}  // namespace

void run_timelapse(const TimelapseOptions& o) {
  if (!o.merge.empty()) run_merge(o);
  else run_single(o);
}

}  // namespace vitrail::app
