#pragma once
// The time-lapse engine's own helpers, shared by its run (timelapse.cpp), frames pass
// (timelapse_frames.cpp) and merge (timelapse_merge.cpp). Not an interface: app/timelapse.h is.
#include <cstddef>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/charts.h"
#include "app/timelapse.h"
#include "core/frame.h"

namespace vitrail::app::timelapse {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

/// The most instants of one run (a day at 1 s is 86 400).
inline constexpr std::size_t kMaxInstants = 100000;

inline constexpr const char* kCsvHeader =
    "time_utc,time_local,sun_azimuth_deg,sun_elevation_deg,pane,glass,sunlit_fraction,sky_view,luminance_cd_m2,"
    "illuminance_lux,r,g,b\n";
/// A shard's per-pane luminance at full precision (round_trip), so that the merge draws the charts from
/// the same numbers a single run does (panes.csv holds 6 digits).
inline constexpr const char* kSeriesFile = "luminance.csv";
inline constexpr const char* kSeriesHeader = "index,pane,luminance_cd_m2\n";

/// Whether `program` is an executable on PATH.
bool on_path(const char* program);
/// A manifest; InputError naming the file when it cannot be read or is not JSON.
json read_json(const fs::path& p);
/// The first setting of `b` that `a` lacks or differs in, as "key = a; this run has b", or empty.
std::string settings_difference(const json& a, const json& b, const std::set<std::string>& ignore = {});

struct Chart {
  ChartContext context;
  std::vector<PaneCurve> curves;
  std::vector<SunSample> sun;
  std::vector<WindowFacing> windows;
};
/// The curves (no samples yet) and window facings of `scene`.
void chart_scene(Chart& chart, const Scene& scene);
/// panes.svg, heatmap.png and sunpath.svg.
void write_charts(const fs::path& dir, const Chart& c);
/// frames/NNNNN.png → timelapse.mp4 at `fps` instants a second through ffmpeg (temp name, then rename);
/// `input` (an ffmpeg image pattern under dir) and `name` make another video the same way (plan.mp4).
void make_mp4(const fs::path& dir, double fps, const std::string& input = "frames/%05d.png",
              const std::string& name = "timelapse.mp4");
/// The files a run or a merge made, for the manifest's "outputs".
json outputs_made(bool exr, bool png, bool mp4, bool shard);
/// "frames/NNNNN" of instant i.
std::string frame_stem(std::size_t i);
/// Hours from `midnight` to `t`.
double local_hours(Instant t, Instant midnight);
/// The charts' time axis beyond the hours: the date line ("2026-06-20", or "2026-06-20 to 2026-06-21"
/// when the instants reach a later local date) and the clock shifts (ChartContext::clock_shifts) of
/// the zone's offset changes over the instants and the day's events, each found to the second. The
/// engine and the merge call it with the same instants, so their charts are the same bytes.
void chart_time_axis(ChartContext& c, CivilDate date, Instant midnight, const std::vector<Instant>& instants,
                     const std::vector<Instant>& events, const Zone& zone);

/// A process that wrote "NAME.tmp-PID" and died (kill -9, power loss) leaves it behind: removes the
/// files of `dir` so named of PIDs no longer alive (a live one may be another run's file in flight).
std::size_t remove_stale_temporaries(const fs::path& dir);

/// The folder a run or a merge writes into. Without `force` it is --out itself, made if need be (a
/// file, a path under a file or a read-only directory is bad input naming --out). With `force` and an
/// --out that exists it is the sibling "OUT.tmp-PID", and commit() swaps it in (OUT → OUT.old-PID, the
/// sibling → OUT, remove OUT.old-PID); destroyed uncommitted, it removes the sibling, so a failed run
/// leaves OUT as it was.
class OutputFolder {
public:
  OutputFolder(const fs::path& out, bool force);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;
  /// Where to write.
  const fs::path& dir() const { return staging_ ? staged_ : out_; }
  /// The folder the user named (for messages).
  const fs::path& out() const { return out_; }
  /// True when writing into a staging sibling (the old --out is still there, untouched).
  bool replacing() const { return staging_; }
  void commit();

private:
  fs::path out_, staged_;
  bool staging_ = false, committed_ = false;
};

/// InputError "OUT already holds a time-lapse (manifest.json)…" when `dir` holds a manifest.
void refuse_occupied(const OutputFolder& folder, const std::string& advice);

}  // namespace vitrail::app::timelapse

namespace vitrail::app::timelapse {

/// Everything the frames pass (the GPU, timelapse_frames.cpp) needs from a run.
struct FramesJob {
  const Scene& scene;
  const FramePipeline& pipeline;
  const std::vector<Instant>& instants;   ///< of the whole run
  const std::vector<std::size_t>& mine;   ///< the indices this run (shard) renders
  const fs::path& dir;
  CivilDate date;
  const Zone& zone;
  bool exr, png;
  int width, height;
  unsigned jobs;                          ///< writer threads; 0 = hardware threads
  const std::vector<double>& ev100;       ///< per instant of the whole run
  const std::optional<FalseColorScale>& false_color;
  AdaptationMode adaptation;              ///< the PNGs' chromatic adaptation (core/chromatic_adaptation.h)
  std::optional<double> glare;            ///< the PNGs' glare, the observer's age (core/glare.h); nullopt: none
  const std::function<void(const char*, std::size_t, std::size_t)>& report;  ///< may throw (cancel)
};
struct FramesDone {
  std::string renderer;                   ///< the GL renderer string
  std::size_t rendered = 0, skipped = 0;  ///< skipped: complete already (--resume)
};
/// Renders frames/NNNNN.exr / .png of job.mine that are not there yet, while earlier ones are encoded.
FramesDone frames_pass(const FramesJob& job);

/// Merges the shards of `settings.merge` into settings.out (timelapse_merge.cpp).
void run_merge(const TimelapseSettings& settings);

}  // namespace vitrail::app::timelapse
