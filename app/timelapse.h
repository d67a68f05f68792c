#pragma once
// `vitrail timelapse`: a day of a scene's windows — per-pane series (panes.csv), charts, frames
// (EXR/PNG/MP4) and a manifest — with resumable, shardable runs and their merge (docs/timelapse.md).
//
// The engine (library vitrail_timelapse) takes a typed TimelapseSettings: the CLI (app/cmd_timelapse.cpp)
// parses its strings into one at the door, the GUI's "Export this day" builds one from its own state.
#include <atomic>
#include <chrono>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/civil_time.h"
#include "core/chromatic_adaptation.h"
#include "core/glare.h"
#include "core/exposure.h"
#include "core/false_color.h"
#include "core/fidelity.h"
#include "core/optics.h"
#include "core/scene.h"
#include "core/sky_light.h"

namespace vitrail::app {

/// The frame outputs of a run, a bit set of exr, png and mp4 (empty: `--frames none`).
class FrameSet {
public:
  enum Kind : unsigned { exr = 1u, png = 2u, mp4 = 4u };
  FrameSet() = default;
  FrameSet(std::initializer_list<Kind> kinds) {
    for (Kind k : kinds) set(k);
  }
  bool has(Kind k) const { return (bits_ & k) != 0; }
  void set(Kind k, bool on = true) { bits_ = on ? bits_ | k : bits_ & ~static_cast<unsigned>(k); }
  bool empty() const { return bits_ == 0; }
  /// "exr,png,mp4" in that order, or "none" (the manifest's spelling; parse_frame_set reads it back).
  std::string to_string() const;
  friend bool operator==(FrameSet, FrameSet) = default;

private:
  unsigned bits_ = 0;
};
/// "exr,png" (any of exr, png, mp4, comma separated) or "none"; InputError "--frames 'TEXT': …".
FrameSet parse_frame_set(const std::string& text);

/// One shard of a batch array: every count-th instant, starting at index.
struct Shard {
  int index = 0, count = 1;
  bool holds(std::size_t instant) const { return static_cast<int>(instant % static_cast<std::size_t>(count)) == index; }
  std::string to_string() const { return std::to_string(index) + "/" + std::to_string(count); }
};
/// More shards than instants leaves shards empty; the cap keeps I and N well inside an int.
inline constexpr long long kMaxShards = 1000000;
/// "I/N" with 0 <= I < N <= kMaxShards; InputError "--shard 'TEXT': …".
Shard parse_shard(const std::string& text);

/// --from / --to: a local clock reading of the run's date, a dated local reading (any day), or the
/// day's sunrise or sunset (the sunset may fall after local midnight, the sunrise before it).
struct DayClock {
  enum class Kind { clock, sunrise, sunset, datetime };
  Kind kind = Kind::clock;
  Microseconds since_midnight{0};              ///< clock: the reading, from local midnight
  LocalTime local{};                           ///< datetime: the wall-clock reading as written
  CivilDate date;                              ///< datetime: the reading's own date
  std::optional<std::chrono::seconds> offset;  ///< clock, datetime: an offset the text gave ("12:00+02:00"); else the zone's
  std::string text;                            ///< the user's text, for messages
};
/// "HH:MM[:SS]", "YYYY-MM-DDTHH:MM[:SS][±hh:mm|Z]" (ISO 8601, core/civil_time.h), "sunrise" or "sunset";
/// InputError "--OPTION 'TEXT': expected HH:MM, YYYY-MM-DDTHH:MM, sunrise or sunset" (a dated reading
/// adds what the ISO 8601 parser expected where). A dated reading without an offset is placed in the
/// scene's zone when the run is planned: one a DST change skips or repeats is refused there.
DayClock parse_day_clock(const std::string& text, std::string_view option);

/// A value parsed at the door together with the user's spelling, which the manifest records (so that
/// --resume compares what the user wrote, as it always has) and messages quote.
template <class T>
struct Spelled {
  T value;
  std::string text;
};

/// --sensors: the interior's floor grid at every instant (app/timelapse_sensors.h).
struct TimelapseSensors {
  double grid_m = 0.5;    ///< --sensor-grid, 0.05..50 m
  double height_m = 0.0;  ///< --sensor-height above the floor, 0..100 m
};

struct TimelapseSettings {
  std::filesystem::path scene;             ///< a scene file (resolve_scene: ids are resolved at the door)
  /// The day of sunrise, sunset, HH:MM readings and the default window. Default: the local date of a
  /// dated --from, else of a dated --to, else today in the scene's zone. A dated --from on another
  /// local date than --date is refused.
  std::optional<CivilDate> date;
  std::optional<DayClock> from;            ///< default sunrise − 1 h (whole day in polar day/night)
  std::optional<DayClock> to;              ///< default sunset + 1 h (that sunset may be after midnight)
  Spelled<Microseconds> step{std::chrono::minutes{5}, "5min"};
  std::filesystem::path out = "timelapse";
  std::optional<Fidelity> fidelity;        ///< default the scene's
  FrameSet frames{FrameSet::exr, FrameSet::png, FrameSet::mp4};
  int width = 1280, height = 720;          ///< checked by check_image_size at the door
  ExposureSetting exposure;                ///< auto-fixed | adapt | a fixed EV100 (core/exposure.h)
  AdaptationMode adaptation = AdaptationMode::room;  ///< PNG/MP4 colour (core/chromatic_adaptation.h)
  std::optional<double> glare = kGlareDefaultAge;  ///< PNG/MP4 glare, the observer's age; nullopt: off (core/glare.h)
  bool false_color = false;                ///< PNG/MP4 frames in false colour (core/false_color.h)
  std::optional<Spelled<FalseColorScale>> false_color_range;  ///< MIN,MAX cd/m2; implies false_color
  std::optional<double> fps;               ///< MP4 instants a second, 1..120; default: the run lasts ~20 s
  OpticsModel optics = OpticsModel::full;
  SkyChoice sky;                           ///< --sky / --weather (core/sky_light.h)
  std::optional<Shard> shard;
  bool resume = false;
  /// Replace an existing --out: the run writes into a temporary sibling, and only a complete run
  /// takes the old folder's place (run_timelapse's notes).
  bool force = false;
  unsigned jobs = 0;                       ///< writer threads, 0..256; 0 = hardware threads
  std::vector<std::filesystem::path> merge;  ///< shard directories to merge into `out`
  /// sensors.csv, plan-NNNNN.png and plan.mp4; needs an [interior]; refused with shard (and so in a merge).
  std::optional<TimelapseSensors> sensors;

  // Set by the GUI's "Export this day" (not CLI options); each override is written into the
  // manifest's settings, so --resume refuses a run without it.
  std::optional<SceneSite> site;           ///< instead of the scene's site
  std::optional<Camera> camera;            ///< instead of the scene's camera
  /// Called on the running thread after each instant of a pass: ("series" | "frames", done, total).
  std::function<void(const char* pass, std::size_t done, std::size_t total)> progress;
  /// Checked between instants: when it turns true the run stops with an InputError("cancelled"),
  /// leaving a manifest that --resume continues.
  const std::atomic<bool>* cancel = nullptr;
};

/// Runs a time-lapse (or, with `merge`, merges shards). Throws InputError for bad settings, an occupied
/// --out (without resume or force), or a manifest mismatch on --resume/--merge.
///
/// With `force` and an --out that exists, the run (or merge) writes into a sibling "OUT.tmp-PID"; only
/// when it is complete is OUT renamed to "OUT.old-PID", the new folder renamed to OUT, and the old one
/// removed. A failed or killed run leaves OUT as it was (a failed one removes its sibling).
void run_timelapse(const TimelapseSettings& settings);

}  // namespace vitrail::app
