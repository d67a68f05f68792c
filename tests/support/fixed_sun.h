#pragma once
// A sun direction without a date (what `--sun AZ,EL` gives): for tests that need the sun at a known
// azimuth and elevation, with the Earth-sun distance 1 au.
#include "core/solar.h"

namespace vitrail::test {

inline SolarPosition sun_at(double azimuth_deg, double elevation_deg) {
  SolarPosition p;
  p.azimuth_deg = azimuth_deg;
  p.elevation_deg = elevation_deg;
  p.elevation_unrefracted_deg = elevation_deg;
  p.zenith_deg = 90 - elevation_deg;
  p.sun = enu_from_az_el(azimuth_deg, elevation_deg);
  return p;
}

}  // namespace vitrail::test
