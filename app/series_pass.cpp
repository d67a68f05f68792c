#include "app/series_pass.h"

namespace vitrail::app {

bool series_pass(const FramePipeline& pipeline, const std::vector<Instant>& instants, const ExposureMeter* meter,
                 const std::function<bool(std::size_t)>& before, const std::function<bool(std::size_t)>& wants,
                 const std::function<void(const SeriesInstant&)>& each) {
  for (std::size_t i = 0; i < instants.size(); ++i) {
    if (before && !before(i)) return false;
    const bool wanted = !wants || wants(i);
    if (!wanted && !meter) continue;
    const Frame frame = pipeline.at(instants[i]);
    const std::optional<double> key = meter ? meter->key(frame.lighting) : std::nullopt;
    if (!wanted) {
      each({i, instants[i], frame, nullptr, key});
      continue;
    }
    const SeriesFrame f = series_frame(pipeline, frame);
    each({i, instants[i], frame, &f, key});
  }
  return true;
}

std::vector<Instant> instants_before(Instant begin, Instant end, Microseconds step) {
  std::vector<Instant> out;
  for (Instant t = begin; t < end; t += step) out.push_back(t);
  return out;
}

}  // namespace vitrail::app
