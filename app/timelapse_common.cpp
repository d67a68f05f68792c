#include "app/timelapse_common.h"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/glass_colour.h"
#include "core/text.h"

namespace vitrail::app::timelapse {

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

std::string settings_difference(const json& a, const json& b, const std::set<std::string>& ignore) {
  for (auto it = b.begin(); it != b.end(); ++it) {
    if (ignore.count(it.key())) continue;
    if (!a.contains(it.key())) return it.key() + " is missing";
    if (a[it.key()] != it.value()) return it.key() + " = " + a[it.key()].dump() + "; this run has " + it.value().dump();
  }
  return {};
}

void chart_scene(Chart& chart, const Scene& scene) {
  for (const Pane& p : scene.panes)
    chart.curves.push_back({p.id, p.glass, scene.windows[static_cast<std::size_t>(p.window)].name, {}, glass_srgb_d65(p.glass)});
  for (const Window& w : scene.windows) chart.windows.push_back({w.name, w.facing_azimuth_deg});
}

void write_charts(const fs::path& dir, const Chart& c) {
  write_text_file(dir / "panes.svg", panes_svg(c.context, c.curves));
  write_heatmap_png(dir / "heatmap.png", c.context, c.curves);
  write_text_file(dir / "sunpath.svg", sunpath_svg(c.context, c.sun, c.windows));
}

// ffmpeg is started with posix_spawnp and an argument vector: no shell sees the paths. "file:" keeps
// ffmpeg from reading a protocol or an option into them, and "%%" keeps a '%' of the directory out of
// the frame pattern.
void make_mp4(const fs::path& dir, double fps, const std::string& input, const std::string& name) {
  const fs::path stem = fs::path(name).stem();
  const fs::path tmp = dir / (stem.string() + ".tmp-" + std::to_string(::getpid()) + ".mp4");
  std::string pattern_dir;
  for (char c : dir.string()) pattern_dir += c == '%' ? std::string("%%") : std::string(1, c);
  // Below 24 instants a second, ffmpeg's framerate filter blends neighbouring frames up to 24 fps, so a
  // slow time-lapse dissolves from one instant to the next instead of stuttering.
  const std::string filter = std::string(fps < 24 ? "framerate=fps=24," : "") + "pad=ceil(iw/2)*2:ceil(ih/2)*2";
  std::vector<std::string> args = {"ffmpeg", "-nostdin", "-loglevel", "error", "-y", "-framerate", round_trip(fps), "-i",
                                   "file:" + pattern_dir + "/" + input, "-c:v", "libx264", "-pix_fmt", "yuv420p",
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
    throw std::runtime_error("ffmpeg failed to encode " + name + " (" +
                             (WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status))
                                                : "signal " + std::to_string(WTERMSIG(status))) + ")");
  }
  fs::rename(tmp, dir / name);
}

json outputs_made(bool exr, bool png, bool mp4, bool shard) {
  json out = json::array({"panes.csv"});
  if (shard) out.push_back(kSeriesFile);
  else out.insert(out.end(), {"panes.svg", "heatmap.png", "sunpath.svg"});
  if (exr) out.push_back("frames/NNNNN.exr");
  if (png) out.push_back("frames/NNNNN.png");
  if (mp4) out.push_back("timelapse.mp4");
  return out;
}

std::string frame_stem(std::size_t i) {
  char name[32];
  std::snprintf(name, sizeof name, "frames/%05zu", i);
  return name;
}

double local_hours(Instant t, Instant midnight) { return std::chrono::duration<double, std::ratio<3600>>(t - midnight).count(); }

void chart_time_axis(ChartContext& c, CivilDate date, Instant midnight, const std::vector<Instant>& instants,
                     const std::vector<Instant>& events, const Zone& zone) {
  c.date = format_date(date);
  if (!instants.empty()) {
    const CivilDate last = local_date(*std::max_element(instants.begin(), instants.end()), zone);
    if (last != date) c.date += " to " + format_date(last);
  }
  std::vector<Instant> points(instants);
  points.insert(points.end(), events.begin(), events.end());
  points.push_back(midnight);
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  const std::chrono::seconds origin = zone.offset_at(midnight);
  const auto shift_of = [&](std::chrono::seconds offset) { return std::chrono::duration<double, std::ratio<3600>>(offset - origin).count(); };
  c.clock_shifts.clear();
  if (points.front() < midnight && zone.offset_at(points.front()) != origin)  // a change between an early sunrise and midnight
    c.clock_shifts.push_back({local_hours(points.front(), midnight), shift_of(zone.offset_at(points.front()))});
  for (std::size_t i = 1; i < points.size(); ++i) {
    const std::chrono::seconds before = zone.offset_at(points[i - 1]), after = zone.offset_at(points[i]);
    if (before == after) continue;
    // The change to the second: the first whole second with the new offset (one change between the two).
    Instant lo = date::floor<std::chrono::seconds>(points[i - 1]), hi = date::ceil<std::chrono::seconds>(points[i]);
    while (hi - lo > std::chrono::seconds{1}) {
      const Instant mid = lo + date::floor<std::chrono::seconds>((hi - lo) / 2);
      (zone.offset_at(mid) == before ? lo : hi) = mid;
    }
    c.clock_shifts.push_back({local_hours(hi, midnight), shift_of(after)});
  }
}

namespace {

// The PID of "NAME.tmp-PID[.ext]" when it is a process no longer alive, else 0.
long long dead_writer(const std::string& name, std::size_t at) {
  std::string digits = name.substr(at + 5);
  digits = digits.substr(0, digits.find('.'));  // timelapse.tmp-PID.mp4
  const auto pid = parse_int(digits);
  if (!pid || *pid <= 0 || *pid > 0x7fffffff) return 0;
  if (*pid == ::getpid() || (::kill(static_cast<pid_t>(*pid), 0) == 0 || errno == EPERM)) return 0;
  return *pid;
}

}  // namespace

std::size_t remove_stale_temporaries(const fs::path& dir) {
  std::size_t removed = 0;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const auto at = name.rfind(".tmp-");
    if (at == std::string::npos || !dead_writer(name, at)) continue;
    std::error_code ignored;
    if (fs::remove(it->path(), ignored)) ++removed;
  }
  return removed;
}

// --out as a directory vitrail can write: a file, a path under a file, a device or a read-only
// directory is bad input (exit 2), named with the reason.
OutputFolder::OutputFolder(const fs::path& out, bool force) : out_(out) {
  const std::string name = "--out '" + clip_for_message(out.string()) + "'";
  std::error_code ec;
  const fs::file_status st = fs::status(out, ec);
  if (fs::exists(st) && !fs::is_directory(st)) throw InputError(name + ": exists and is not a directory");
  if (force && fs::exists(st)) {
    // The sibling OUT.tmp-PID beside OUT (a trailing slash names the same folder).
    fs::path base = fs::absolute(out).lexically_normal();
    if (!base.has_filename()) base = base.parent_path();
    if (!base.has_filename() || base.filename() == "." || base.filename() == "..")
      throw InputError(name + ": --force needs a folder it can replace, not the root or '..'");
    const fs::path parent = base.parent_path();
    const std::string prefix = base.filename().string() + ".tmp-";
    // The staging folders of forced runs that were killed.
    for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string entry = it->path().filename().string();
      if (entry.rfind(prefix, 0) == 0 && entry.find('.', prefix.size()) == std::string::npos &&
          dead_writer(entry, prefix.size() - 5)) {
        std::error_code ignored;
        fs::remove_all(it->path(), ignored);
      }
    }
    staged_ = parent / (prefix + std::to_string(::getpid()));
    std::error_code ignored;
    fs::remove_all(staged_, ignored);
    if (!fs::create_directory(staged_, ec) || ec)
      throw InputError(name + ": cannot create " + staged_.string() + " to write the new run into (" +
                       (ec ? ec.message() : std::string("it exists")) + ")");
    staging_ = true;
    return;
  }
  fs::create_directories(out, ec);
  if (ec) throw InputError(name + ": cannot create the directory (" + ec.message() + ")");
  if (::access(out.c_str(), W_OK | X_OK) != 0) throw InputError(name + ": the directory is not writable (" + std::strerror(errno) + ")");
}

OutputFolder::~OutputFolder() {
  if (staging_ && !committed_) {
    std::error_code ignored;
    fs::remove_all(staged_, ignored);
  }
}

void OutputFolder::commit() {
  if (!staging_ || committed_) return;
  fs::path base = fs::absolute(out_).lexically_normal();
  if (!base.has_filename()) base = base.parent_path();
  const fs::path old = base.parent_path() / (base.filename().string() + ".old-" + std::to_string(::getpid()));
  std::error_code ec;
  fs::remove_all(old, ec);
  fs::rename(base, old, ec);
  if (ec) throw InputError("--out '" + clip_for_message(out_.string()) + "': cannot move the old folder aside (" + ec.message() + ")");
  fs::rename(staged_, base, ec);
  if (ec) {
    std::error_code ignored;
    fs::rename(old, base, ignored);  // put the old one back
    throw InputError("--out '" + clip_for_message(out_.string()) + "': cannot move the new run in (" + ec.message() + ")");
  }
  committed_ = true;
  fs::remove_all(old, ec);
  if (ec) std::fprintf(stderr, "vitrail: warning: could not remove the replaced folder %s (%s)\n", old.c_str(), ec.message().c_str());
}

void refuse_occupied(const OutputFolder& folder, const std::string& advice) {
  if (folder.replacing() || !fs::exists(folder.dir() / "manifest.json")) return;
  throw InputError(folder.out().string() + " already holds a time-lapse (manifest.json)" + advice);
}

}  // namespace vitrail::app::timelapse
