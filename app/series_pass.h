#pragma once
// The series pass shared by `vitrail timelapse` (app/timelapse.cpp) and the GUI's day series
// (app/gui_model.cpp compute_day_series): one loop, both callers. At each instant the frame pipeline's
// lighting, its per-pane series (core/series.h) and, with a meter, the key of the glass in view
// (core/exposure.h). Core only: no OpenGL.
#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "core/civil_time.h"
#include "core/exposure.h"
#include "core/frame.h"
#include "core/series.h"

namespace vitrail::app {

/// What the pass hands to its caller for one instant.
struct SeriesInstant {
  std::size_t index;            ///< into the instants
  Instant t;
  const Frame& frame;
  const SeriesFrame* series;    ///< null when the instant is only metered (wants(index) was false)
  std::optional<double> key;    ///< the meter's key (nullopt without a meter, or with no lit glass in view)
};

/// For each instant i in order: `before(i)` first — false stops the pass, which then returns false (a
/// cancel; it may also throw). Then, when `wants(i)` or a meter is given, the frame at instants[i] and
/// its meter key; when `wants(i)`, its series frame too; and `each` with them. An instant neither
/// wanted nor metered is not lit at all. Returns true when every instant was visited.
bool series_pass(const FramePipeline& pipeline, const std::vector<Instant>& instants, const ExposureMeter* meter,
                 const std::function<bool(std::size_t)>& before, const std::function<bool(std::size_t)>& wants,
                 const std::function<void(const SeriesInstant&)>& each);

/// The instants from `begin` at `step` while before `end` (the GUI's day: [begin, end)).
std::vector<Instant> instants_before(Instant begin, Instant end, Microseconds step);

}  // namespace vitrail::app
