#pragma once
// The `--sky clear|overcast|cie:N|epw` and `--weather FILE.epw` pair of every command that lights a
// scene (occlusion, render, illuminance, timelapse; the GUI's sky field). core/sky_light.h.
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "core/sky_light.h"

namespace vitrail::app {

struct SkyOptions {
  std::optional<std::string> sky, weather;
  /// The choice; InputError naming --sky or --weather (a bad file: its line and field).
  SkyChoice choice() const { return parse_sky_choice(sky, weather); }
};

void add_sky_options(CLI::App& cmd, SkyOptions& options);

}  // namespace vitrail::app
