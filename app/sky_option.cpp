#include "app/sky_option.h"

namespace vitrail::app {

void add_sky_options(CLI::App& cmd, SkyOptions& o) {
  cmd.add_option("--sky", o.sky,
                 "clear (SPCTRAL2 + the scene's CIE sky), overcast (CIE 16, no sun), cie:N (type 1-16) or epw "
                 "(default: clear, epw with --weather)");
  cmd.add_option("--weather", o.weather, "EnergyPlus weather file (.epw): beam and Perez sky from its hourly records");
}

}  // namespace vitrail::app
