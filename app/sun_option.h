#pragma once
// The `--time ISO8601 | --sun AZ,EL` pair of the commands that evaluate one instant (occlusion,
// illuminance): exactly one must be given; a what-if sun has no date, so its Earth-sun distance is 1 au.
#include <optional>
#include <string>

#include "core/civil_time.h"
#include "core/scene.h"
#include "core/solar.h"

namespace vitrail::app {

struct SunChoice {
  SolarPosition position;  ///< for --sun: azimuth, elevation, zenith and the ENU vector only
  std::string when;        ///< the instant in the scene's zone, or "what-if (--sun)"
  std::optional<Instant> instant;  ///< for --time (a weather file's sky needs it)
};

/// InputError for both or neither given, a bad instant, or --sun outside azimuth,elevation in -90..90.
SunChoice choose_sun(const Scene& scene, const std::optional<std::string>& time, const std::optional<std::string>& sun);

}  // namespace vitrail::app
