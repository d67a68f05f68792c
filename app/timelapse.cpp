#include "app/timelapse.h"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <deque>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "app/charts.h"
#include "app/image_io.h"
#include "core/civil_time.h"
#include "core/csv.h"
#include "core/error.h"
#include "core/exposure.h"
#include "core/false_color.h"
#include "core/frame.h"
#include "core/series.h"
#include "core/svg_design.h"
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

// More shards than instants leaves shards empty; the cap keeps I and N well inside an int.
constexpr long long kMaxShards = 1000000;
// The most instants of one run (a day at 1 s is 86 400).
constexpr std::size_t kMaxInstants = 100000;

std::optional<std::pair<int, int>> parse_shard(const std::optional<std::string>& text) {
  if (!text) return std::nullopt;
  const auto slash = text->find('/');
  const auto i = parse_int(text->substr(0, slash));
  const auto n = slash == std::string::npos ? std::nullopt : parse_int(text->substr(slash + 1));
  if (!i || !n || *n < 1 || *i < 0 || *i >= *n)
    throw InputError("--shard '" + clip_for_message(*text) + "': expected I/N with 0 <= I < N, e.g. 0/4");
  if (*n > kMaxShards)
    throw InputError("--shard '" + clip_for_message(*text) + "': N is over the limit of " + std::to_string(kMaxShards) + " shards");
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

std::string g6(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// One panes.csv row (core/csv.h: names of any length, quoted when they hold a comma or a quote).
std::string pane_row(const SeriesFrame& f, const Scene& scene, std::size_t i, const std::string& utc, const std::string& local) {
  const PaneSample& p = f.panes[i];
  return csv_row({utc, local, fixed(f.sun.azimuth_deg, 4), fixed(f.sun.elevation_deg, 4), scene.panes[i].id, scene.panes[i].glass,
                  fixed(p.sunlit_fraction, 4), fixed(p.sky_view, 4), g6(p.luminance_cd_m2), g6(p.illuminance_lux), g6(p.rgb.r),
                  g6(p.rgb.g), g6(p.rgb.b)});
}

const char* kCsvHeader =
    "time_utc,time_local,sun_azimuth_deg,sun_elevation_deg,pane,glass,sunlit_fraction,sky_view,luminance_cd_m2,"
    "illuminance_lux,r,g,b\n";
// A shard's per-pane luminance at full precision (round_trip), so that the merge draws the charts from
// the same numbers a single run does (panes.csv holds 6 digits).
const char* kSeriesFile = "luminance.csv";
const char* kSeriesHeader = "index,pane,luminance_cd_m2\n";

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

// frames/NNNNN.png → timelapse.mp4 at `fps` instants a second through ffmpeg (temp name, then rename). ffmpeg is
// started with posix_spawnp and an argument vector: no shell sees the paths. "file:" keeps ffmpeg from
// reading a protocol or an option into them, and "%%" keeps a '%' of the directory out of the frame
// pattern.
void make_mp4(const fs::path& dir, double fps) {
  const fs::path tmp = dir / ("timelapse.tmp-" + std::to_string(::getpid()) + ".mp4");
  std::string pattern_dir;
  for (char c : (dir / "frames").string()) pattern_dir += c == '%' ? std::string("%%") : std::string(1, c);
  // Below 24 instants a second, ffmpeg's framerate filter blends neighbouring frames up to 24 fps, so a
  // slow time-lapse dissolves from one instant to the next instead of stuttering.
  const std::string filter = std::string(fps < 24 ? "framerate=fps=24," : "") + "pad=ceil(iw/2)*2:ceil(ih/2)*2";
  std::vector<std::string> args = {"ffmpeg", "-nostdin", "-loglevel", "error", "-y", "-framerate", round_trip(fps), "-i",
                                   "file:" + pattern_dir + "/%05d.png", "-c:v", "libx264", "-pix_fmt", "yuv420p",
                                   "-vf", filter, "file:" + tmp.string()};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = ::posix_spawnp(&pid, "ffmpeg", nullptr, nullptr, argv.data(), environ);
  if (spawned != 0) throw std::runtime_error(std::string("cannot start ffmpeg: ") + std::strerror(spawned));
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw std::runtime_error(std::string("waiting for ffmpeg: ") + std::strerror(errno));
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw std::runtime_error("ffmpeg failed to encode timelapse.mp4 (" +
                             (WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status))
                                                : "signal " + std::to_string(WTERMSIG(status))) + ")");
  }
  fs::rename(tmp, dir / "timelapse.mp4");
}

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
    const std::string when = format_local_clock(instants[i], zone, false) +
                             (n > 1 ? "-" + format_local_clock(instants[j], zone, false) : std::string());
    std::fprintf(stderr, "vitrail: warning: %zu frame%s at %s %s entirely black: %s\n", n, n > 1 ? "s" : "", when.c_str(),
                 n > 1 ? "are" : "is", black[i].c_str());
    i = j + 1;
  }
}

// The files a run or a merge made, for the manifest's "outputs".
json outputs_made(bool exr, bool png, bool mp4, bool shard) {
  json out = json::array({"panes.csv"});
  if (shard) out.push_back(kSeriesFile);
  else out.insert(out.end(), {"panes.svg", "heatmap.png", "sunpath.svg"});
  if (exr) out.push_back("frames/NNNNN.exr");
  if (png) out.push_back("frames/NNNNN.png");
  if (mp4) out.push_back("timelapse.mp4");
  return out;
}

// --out as a directory vitrail can write: a file, a path under a file, a device or a read-only
// directory is bad input (exit 2), named with the reason.
void prepare_out_dir(const fs::path& dir, const char* option) {
  const std::string name = std::string(option) + " '" + clip_for_message(dir.string()) + "'";
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (fs::exists(st) && !fs::is_directory(st)) throw InputError(name + ": exists and is not a directory");
  fs::create_directories(dir, ec);
  if (ec) throw InputError(name + ": cannot create the directory (" + ec.message() + ")");
  if (::access(dir.c_str(), W_OK | X_OK) != 0) throw InputError(name + ": the directory is not writable (" + std::strerror(errno) + ")");
}

// A process that wrote "NAME.tmp-PID" and died (kill -9, power loss) leaves it behind: remove those of
// PIDs no longer alive (a live one may be another run's file in flight).
std::size_t remove_stale_temporaries(const fs::path& dir) {
  std::size_t removed = 0;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const auto at = name.rfind(".tmp-");
    if (at == std::string::npos) continue;
    std::string digits = name.substr(at + 5);
    digits = digits.substr(0, digits.find('.'));  // timelapse.tmp-PID.mp4
    const auto pid = parse_int(digits);
    if (!pid || *pid <= 0 || *pid > 0x7fffffff) continue;
    if (*pid == ::getpid() || (::kill(static_cast<pid_t>(*pid), 0) == 0 || errno == EPERM)) continue;
    std::error_code ignored;
    if (fs::remove(it->path(), ignored)) ++removed;
  }
  return removed;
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
  check_image_size(o.width, o.height);
  if (o.jobs < 0 || o.jobs > 256) throw InputError("--jobs must be 0..256 (0: one per hardware thread)");
  const Microseconds step = parse_duration(o.step);

  Scene scene = load_scene(resolve_scene(o.scene));
  if (o.fidelity) scene.fidelity = Fidelity::preset_named(*o.fidelity);
  if (o.site) scene.site = *o.site;
  if (o.camera) scene.camera = *o.camera;
  const Zone zone = Zone::parse(scene.site.zone);
  const CivilDate date = o.date ? parse_date(*o.date) : local_date(date::floor<Microseconds>(std::chrono::system_clock::now()), zone);
  const Interval day = local_day(date, zone);
  FrameOptions fo;
  fo.optics = parse_optics_model(o.optics);
  fo.sky = parse_sky_choice(o.sky, o.weather);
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
    // The default span, sunrise − 1 h to sunset + 1 h, widened to whole steps of the local day (06:55:25
    // becomes 06:55 at 5 min), so that every instant falls on a round clock time.
    const auto floor_step = [&](Instant t) { return day.begin + ((t - day.begin) / step) * step; };
    const auto ceil_step = [&](Instant t) { return day.begin + ((t - day.begin + step - Microseconds{1}) / step) * step; };
    if (is_from) return rise && ev.state == DayState::normal ? std::max(day.begin, floor_step(*rise - std::chrono::hours{1})) : day.begin;
    return set && ev.state == DayState::normal ? std::min(day.end - step, ceil_step(*set + std::chrono::hours{1})) : day.end - step;
  };
  const Instant from = resolve(o.from, true), to = resolve(o.to, false);
  if (to < from) throw InputError("--to is before --from");
  const auto count = static_cast<std::size_t>((to - from) / step) + 1;
  if (count > kMaxInstants)
    throw InputError("--step " + clip_for_message(o.step) + " gives " + std::to_string(count) + " instants from " +
                     format_iso8601(from, zone) + " to " + format_iso8601(to, zone) + "; the limit is " + std::to_string(kMaxInstants));
  std::vector<Instant> instants;
  for (Instant t = from; t <= to; t += step) instants.push_back(t);
  // MP4: the instants a second; by default the run lasts about 20 s (6 a second for a 5-minute day).
  if (o.fps && !(*o.fps >= 1 && *o.fps <= 120)) throw InputError("--fps " + round_trip(*o.fps) + ": expected 1..120 instants a second");
  const double fps = o.fps ? *o.fps : std::clamp(std::round(static_cast<double>(instants.size()) / 20.0), 1.0, 30.0);
  const std::optional<FalseColorScale> false_color_range =
      o.false_color_range ? std::optional(parse_false_color_range(*o.false_color_range)) : std::nullopt;
  std::vector<std::size_t> mine;
  for (std::size_t i = 0; i < instants.size(); ++i)
    if (!shard || static_cast<int>(i % static_cast<std::size_t>(shard->second)) == shard->first) mine.push_back(i);

  const bool ffmpeg = on_path("ffmpeg");
  FrameKinds kinds_run = kinds;
  // One note, once: a shard never encodes, so ffmpeg matters only at the merge.
  if (kinds.mp4 && shard) std::fprintf(stderr, "vitrail: note: timelapse.mp4 is made when the shards are merged\n");
  else if (kinds.mp4 && !ffmpeg) std::fprintf(stderr, "vitrail: note: ffmpeg is not on PATH, so no timelapse.mp4 is made\n");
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
  if (fo.sky.kind != SkyKind::clear) settings["sky"] = fo.sky.to_string();
  settings["grid"] = pipeline.optics().grid().name();
  settings["frames"] = frames_string(kinds);
  settings["width"] = o.width;
  settings["height"] = o.height;
  settings["exposure"] = exposure.to_string();
  if (o.false_color || false_color_range) settings["false_color"] = o.false_color_range.value_or("auto");
  if (kinds.mp4) settings["fps"] = fps;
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
  prepare_out_dir(dir, "--out");
  const fs::path manifest_path = dir / "manifest.json";
  if (o.resume && fs::exists(manifest_path)) {
    const json previous = read_json(manifest_path);
    const std::string diff = settings_difference(previous.value("settings", json::object()), settings);
    if (!diff.empty()) throw InputError("--resume: " + manifest_path.string() + " does not match this run: " + diff);
  } else if (!o.resume && fs::exists(manifest_path)) {
    throw InputError(dir.string() + " already holds a time-lapse (manifest.json): use --resume to continue it, or another --out");
  }
  fs::create_directories(dir / "frames");
  if (o.resume) {  // the temporaries of a killed run (frames/NNNNN.png.tmp-PID …)
    remove_stale_temporaries(dir);
    remove_stale_temporaries(dir / "frames");
  }

  json manifest;
  manifest["vitrail"] = kVersion;
  manifest["complete"] = false;
  manifest["settings"] = settings;
  manifest["instants_total"] = instants.size();  // of the whole run, every shard: the merge checks coverage
  manifest["site"] = {{"name", scene.site.name}, {"latitude", scene.site.observer.latitude_deg},
                      {"longitude", scene.site.observer.longitude_deg}, {"elevation_m", scene.site.observer.elevation_m},
                      {"timezone", scene.site.zone}};
  const auto iso = [&](const std::optional<Instant>& t) { return t ? json(format_iso8601(*t, zone)) : json(nullptr); };
  manifest["day"] = {{"state", to_string(ev.state)}, {"sunrise", iso(rise)}, {"transit", iso(transit)}, {"sunset", iso(set)}};
  write_text_file(manifest_path, manifest.dump(2) + "\n");  // a killed run leaves the settings for --resume

  // Pass 1 (CPU): the series, panes.csv, the chart data and the exposure keys.
  const auto t_series = Clock::now();
  std::string csv = kCsvHeader, series = kSeriesHeader;
  Chart chart;
  chart.context.site = scene.site.name;
  chart.context.date = format_date(date);
  chart.context.zone = scene.site.zone;
  chart.context.day_state = std::string(to_string(ev.state));
  if (rise) chart.context.sunrise_h = local_hours(*rise, day.begin);
  if (transit) chart.context.transit_h = local_hours(*transit, day.begin);
  if (set) chart.context.sunset_h = local_hours(*set, day.begin);
  for (const Pane& p : scene.panes)
    chart.curves.push_back({p.id, p.glass, scene.windows[static_cast<std::size_t>(p.window)].name, {}, glass_srgb_d65(p.glass)});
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
      if (shard) series += std::to_string(i) + "," + std::to_string(p) + "," + round_trip(f.panes[p].luminance_cd_m2) + "\n";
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
  if (shard) write_text_file(dir / kSeriesFile, series);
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
  // False colour: one scale for the run, --false-color-range or the run's exposure (the median EV100
  // of the instants when it adapts), so a band means the same luminance in every frame.
  std::optional<FalseColorScale> false_color = false_color_range;
  if (o.false_color && !false_color) {
    std::vector<double> sorted = ev100;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
    false_color = false_color_scale_for_ev100(sorted.empty() ? 0.0 : sorted[sorted.size() / 2]);
  }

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
    std::vector<std::string> black(instants.size());  // per instant: why its PNG is entirely black, or ""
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
      const bool daylight = frame.direct_normal_lux > 0 || frame.diffuse_horizontal_lux > 0;
      writers.push([image, exr, png, label, ev_png, want_exr, want_png, daylight, i, &false_color, &black] {
        if (want_exr) write_exr(exr, *image, /*half_float=*/true);
        if (want_png && vitrail::app::write_png(png, *image, ev_png, label, false_color ? &*false_color : nullptr))
          black[i] = black_frame_reason(*image, daylight, ev_png);
      });
      ++rendered;
      progress.step();
    }
    writers.finish();
    report("frames", mine.size(), mine.size());
    warn_black_frames(black, instants, zone);
  }
  if (kinds_run.mp4) make_mp4(dir, fps);
  const double frames_s = seconds_since(t_frames);

  manifest["complete"] = true;
  // What this run made (an MP4 asked for is absent without ffmpeg, and in a shard).
  manifest["outputs"] = outputs_made(kinds.exr, write_png, kinds_run.mp4, shard.has_value());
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
  prepare_out_dir(out, "--out");
  if (fs::exists(out / "manifest.json")) throw InputError(out.string() + " already holds a time-lapse (manifest.json)");

  // The shards' manifests, checked: a wrong JSON type is bad input naming the file (exit 2).
  struct Shard {
    fs::path dir;
    std::string manifest_path;
    json manifest;
  };
  std::vector<Shard> shards;
  std::string reading;  // the manifest being read, for the messages of nlohmann's type errors
  std::set<long long> shard_ids;
  long long shard_count = 0;
  std::size_t total = 0;
  std::map<std::size_t, std::pair<std::size_t, json>> by_index;  // index → (shard, instant)
  try {
    for (const std::string& d : o.merge) {
      Shard sh{fs::path(d), (fs::path(d) / "manifest.json").string(), json()};
      reading = sh.manifest_path;
      sh.manifest = read_json(sh.manifest_path);
      const json& m = sh.manifest;
      const auto bad = [&](const std::string& why) { return InputError(sh.manifest_path + ": " + why); };
      if (!m.is_object() || !m.contains("settings") || !m["settings"].is_object() || !m.contains("instants") ||
          !m["instants"].is_array())
        throw bad("not a vitrail time-lapse manifest (settings and instants are missing)");
      if (!m.value("complete", false)) throw InputError(d + ": the shard is not complete (run it again with --resume)");
      if (!m.contains("instants_total") || !m["instants_total"].is_number_unsigned())
        throw bad("has no instants_total (written by an older vitrail: run the shard again)");
      const json& sj = m["settings"].value("shard", json(nullptr));
      long long si = 0, sn = 1;
      if (!sj.is_null()) {
        const auto parsed = parse_shard(sj.get<std::string>());
        si = parsed->first, sn = parsed->second;
      }
      if (!shards.empty()) {
        const std::string diff = settings_difference(m["settings"], shards.front().manifest["settings"], {"shard"});
        if (!diff.empty()) throw InputError("--merge: " + d + " does not match " + o.merge.front() + ": " + diff);
        if (sn != shard_count)
          throw InputError("--merge: " + d + " is shard " + std::to_string(si) + "/" + std::to_string(sn) + ", " + o.merge.front() +
                           " one of " + std::to_string(shard_count));
        if (m["instants_total"].get<std::size_t>() != total) throw bad("instants_total differs from " + o.merge.front() + "'s");
      }
      shard_count = sn;
      total = m["instants_total"].get<std::size_t>();
      if (!shard_ids.insert(si).second) throw InputError("--merge: shard " + std::to_string(si) + "/" + std::to_string(sn) + " is given twice");
      for (const json& inst : m["instants"]) {
        if (!inst.is_object() || !inst.contains("index") || !inst["index"].is_number_unsigned() || !inst.contains("utc") ||
            !inst["utc"].is_string() || !inst.value("sun_azimuth", json()).is_number() ||
            !inst.value("sun_elevation", json()).is_number() || !inst.value("frames", json()).is_array())
          throw bad("an instant lacks index, utc, sun_azimuth, sun_elevation or frames, or has the wrong type");
        const std::size_t index = inst["index"].get<std::size_t>();
        if (index >= total) throw bad("instant " + std::to_string(index) + " is beyond instants_total " + std::to_string(total));
        // A frame is only ever frames/NNNNN.exr or .png of its own index: any other path (../x.png, an
        // absolute one) is refused, so the merge writes nothing outside --out.
        char name[32];
        std::snprintf(name, sizeof name, "frames/%05zu", index);
        for (const json& f : inst["frames"]) {
          const std::string path = f.is_string() ? f.get<std::string>() : f.dump();
          if (path != std::string(name) + ".exr" && path != std::string(name) + ".png")
            throw bad("instant " + std::to_string(index) + " lists the frame '" + clip_for_message(path) + "', not " + name +
                      ".exr or .png (a path outside the shard is refused)");
        }
        if (by_index.count(index)) throw InputError("--merge: instant " + std::to_string(index) + " is in two shards");
        by_index[index] = {shards.size(), inst};
      }
      shards.push_back(std::move(sh));
    }
    reading.clear();
  } catch (const json::exception& e) {
    throw InputError(reading + ": not a vitrail time-lapse manifest (" + e.what() + ")");
  }
  // Every instant of the run in exactly one shard: a merge of some shards is refused, naming the gaps.
  if (by_index.size() != total) {
    std::string missing;
    std::size_t count = 0;
    for (std::size_t i = 0; i < total; ++i) {
      if (by_index.count(i)) continue;
      if (++count <= 10) missing += (missing.empty() ? "" : ", ") + std::to_string(i);
    }
    if (count > 10) missing += ", ...";
    std::string absent;
    for (long long i = 0; i < shard_count; ++i)
      if (!shard_ids.count(i)) absent += (absent.empty() ? "" : ", ") + std::to_string(i) + "/" + std::to_string(shard_count);
    throw InputError("--merge: the shards hold " + std::to_string(by_index.size()) + " of " + std::to_string(total) +
                     " instants; missing " + std::to_string(count) + " (indices " + missing + ")" +
                     (absent.empty() ? "" : "; shards not given: " + clip_for_message(absent)));
  }

  const json& settings0 = shards.front().manifest["settings"];
  const Scene scene = load_scene(settings0.value("scene", std::string()));
  const std::size_t panes = scene.panes.size();

  // Rows of each instant from every shard's panes.csv (columns by name; re-written by the same
  // writer, so the bytes are a single run's), and the full-precision luminance for the charts.
  std::map<std::string, std::string> rows_of;  // utc → its rows
  std::map<std::size_t, std::vector<double>> luminance;  // index → per pane
  const std::vector<std::string> expected_header = [] {
    std::vector<std::string> names;
    std::string h = kCsvHeader;
    h.pop_back();
    for (std::string_view f : split_csv_line(h)) names.emplace_back(f);
    return names;
  }();
  for (const Shard& sh : shards) {
    CsvReader csv = CsvReader::open(sh.dir / "panes.csv", "shard's panes.csv");
    std::vector<std::string> fields;
    if (!csv.next(fields)) throw InputError((sh.dir / "panes.csv").string() + ": the file is empty");
    const CsvHeader header(fields, csv.where());
    if (header.names() != expected_header)
      throw InputError(csv.where() + ": the header is not this vitrail's panes.csv header (written by another version?)");
    const std::size_t utc_col = header.require("time_utc");
    while (csv.next(fields)) {
      if (fields.size() != header.size())
        throw InputError(csv.where() + ": the row has " + std::to_string(fields.size()) + " fields, the header " + std::to_string(header.size()));
      rows_of[fields[utc_col]] += csv_row(fields);
    }
    CsvReader lum = CsvReader::open(sh.dir / kSeriesFile, "shard's series");
    if (!lum.next(fields)) throw InputError((sh.dir / kSeriesFile).string() + ": the file is empty");
    const CsvHeader lh(fields, lum.where());
    const std::size_t ic = lh.require("index"), pc = lh.require("pane"), lc = lh.require("luminance_cd_m2");
    while (lum.next(fields)) {
      if (fields.size() != lh.size()) throw InputError(lum.where() + ": the row has " + std::to_string(fields.size()) + " fields");
      const auto index = parse_int(fields[ic]);
      const auto pane = parse_int(fields[pc]);
      const auto value = parse_double(fields[lc]);
      if (!index || *index < 0 || static_cast<std::size_t>(*index) >= total || !by_index.count(static_cast<std::size_t>(*index)))
        throw InputError(lum.where() + ": column 'index': '" + clip_for_message(fields[ic]) + "' is not an instant of the run");
      if (!pane || *pane < 0 || static_cast<std::size_t>(*pane) >= panes)
        throw InputError(lum.where() + ": column 'pane': '" + clip_for_message(fields[pc]) + "' is not a pane of the scene");
      if (!value) throw InputError(lum.where() + ": column 'luminance_cd_m2': '" + clip_for_message(fields[lc]) + "' is not a finite number");
      auto& v = luminance[static_cast<std::size_t>(*index)];
      v.resize(panes, std::numeric_limits<double>::quiet_NaN());
      v[static_cast<std::size_t>(*pane)] = *value;
    }
  }

  // The frames, copied under temporary names and renamed; a failed merge removes what it copied.
  std::vector<fs::path> made;
  const bool had_frames_dir = fs::exists(out / "frames");
  const auto clean_up = [&] {
    std::error_code ignored;
    for (const fs::path& f : made) fs::remove(f, ignored);
    if (!had_frames_dir) fs::remove(out / "frames", ignored);  // only when empty
  };
  try {
    const fs::path out_frames = out / "frames";
    for (const auto& [index, entry] : by_index) {
      const Shard& sh = shards[entry.first];
      for (const json& f : entry.second["frames"]) {
        const fs::path rel = f.get<std::string>();
        const fs::path src = sh.dir / rel, dst = out / rel;
        if (!fs::is_regular_file(src)) throw InputError(src.string() + ": the shard's frame is missing");
        if (made.empty()) fs::create_directories(out_frames);
        const fs::path tmp = dst.string() + ".tmp-" + std::to_string(::getpid());
        made.push_back(tmp);
        fs::copy_file(src, tmp, fs::copy_options::overwrite_existing);
        fs::rename(tmp, dst);
        made.back() = dst;
      }
    }
  } catch (const fs::filesystem_error& e) {
    clean_up();
    throw InputError("--merge: cannot copy a frame into " + out.string() + " (" + e.code().message() + ": " + e.path1().string() + ")");
  } catch (...) {
    clean_up();
    throw;
  }
  try {
    // The charts of the whole day, from the shards' full-precision series: byte-identical to one run's.
    const Zone zone = Zone::parse(scene.site.zone);
    const CivilDate date = parse_date(settings0["date"].get<std::string>());
    const Interval day = local_day(date, zone);
    Chart chart;
    chart.context.site = scene.site.name;
    chart.context.date = format_date(date);
    chart.context.zone = scene.site.zone;
    const json& dj = shards.front().manifest["day"];
    chart.context.day_state = dj["state"].get<std::string>();
    const auto hours_of = [&](const json& v) -> std::optional<double> {
      if (v.is_null()) return std::nullopt;
      return local_hours(parse_iso8601(v.get<std::string>(), zone), day.begin);
    };
    chart.context.sunrise_h = hours_of(dj["sunrise"]);
    chart.context.transit_h = hours_of(dj["transit"]);
    chart.context.sunset_h = hours_of(dj["sunset"]);
    for (const Pane& p : scene.panes)
      chart.curves.push_back({p.id, p.glass, scene.windows[static_cast<std::size_t>(p.window)].name, {}, glass_srgb_d65(p.glass)});
    for (const Window& w : scene.windows) chart.windows.push_back({w.name, w.facing_azimuth_deg});
    std::string csv = kCsvHeader;
    json instants = json::array();
    for (const auto& [index, entry] : by_index) {
      const json& inst = entry.second;
      const std::string utc = inst["utc"].get<std::string>();
      if (!rows_of.count(utc))
        throw InputError((shards[entry.first].dir / "panes.csv").string() + ": no rows for instant " + std::to_string(index) + " (" + utc + ")");
      csv += rows_of[utc];
      instants.push_back(inst);
      const double h = local_hours(parse_iso8601(utc, Zone::utc()), day.begin);
      chart.context.hours.push_back(h);
      chart.sun.push_back({h, inst["sun_azimuth"].get<double>(), inst["sun_elevation"].get<double>()});
      const auto it = luminance.find(index);
      for (std::size_t p = 0; p < panes; ++p) {
        if (it == luminance.end() || !(it->second[p] == it->second[p]))
          throw InputError((shards[entry.first].dir / kSeriesFile).string() + ": instant " + std::to_string(index) + " lacks pane " +
                           std::to_string(p));
        chart.curves[p].luminance_cd_m2.push_back(it->second[p]);
      }
    }
    const FrameKinds kinds = parse_frames(settings0["frames"].get<std::string>());
    bool mp4 = false;
    if (kinds.mp4) {
      if (on_path("ffmpeg")) {
        make_mp4(out, settings0.contains("fps") ? settings0["fps"].get<double>() : 24.0);
        made.push_back(out / "timelapse.mp4");
        mp4 = true;
      } else {
        std::fprintf(stderr, "vitrail: note: ffmpeg is not on PATH, so no timelapse.mp4 is made\n");
      }
    }
    write_text_file(out / "panes.csv", csv);
    made.push_back(out / "panes.csv");
    write_charts(out, chart);
    for (const char* f : {"panes.svg", "heatmap.png", "sunpath.svg"}) made.push_back(out / f);
    json manifest = shards.front().manifest;
    manifest["settings"]["shard"] = nullptr;
    manifest["instants"] = instants;
    manifest["merged_from"] = o.merge;
    manifest["outputs"] = outputs_made(kinds.exr, kinds.png || kinds.mp4, mp4, false);
    json timings = json::object();
    for (const Shard& sh : shards) {
      const json& sj = sh.manifest["settings"]["shard"];
      timings[sj.is_null() ? "all" : sj.get<std::string>()] = sh.manifest.value("timings", json(nullptr));
    }
    manifest["timings"] = timings;
    write_text_file(out / "manifest.json", manifest.dump(2) + "\n");
  } catch (const json::exception& e) {
    clean_up();
    throw InputError(shards.front().manifest_path + ": not a vitrail time-lapse manifest (" + e.what() + ")");
  } catch (...) {
    clean_up();
    throw;
  }
  std::printf("%s: merged %zu shards, %zu instants\n", out.string().c_str(), shards.size(), by_index.size());
}

}  // namespace

void run_timelapse(const TimelapseOptions& o) {
  if (!o.merge.empty()) run_merge(o);
  else run_single(o);
}

}  // namespace vitrail::app
