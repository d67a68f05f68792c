#include "app/sun_option.h"

#include <cmath>

#include "core/civil_time.h"
#include "core/error.h"
#include "core/text.h"

namespace vitrail::app {

SunChoice choose_sun(const Scene& scene, const std::optional<std::string>& time, const std::optional<std::string>& sun) {
  if (time.has_value() == sun.has_value()) throw InputError("give exactly one of --time ISO8601 and --sun AZ,EL");
  SunChoice c;
  if (time) {
    const Zone zone = Zone::parse(scene.site.zone);
    const Instant t = parse_iso8601(*time, zone);
    c.position = SolarCalculator(scene.site.observer, {}, scene.fidelity.solar).position(t);
    c.when = format_iso8601(t, zone);
    c.instant = t;
    return c;
  }
  const auto comma = sun->find(',');
  const auto az = parse_double(sun->substr(0, comma));
  const auto el = comma == std::string::npos ? std::nullopt : parse_double(sun->substr(comma + 1));
  if (!az || !el || !std::isfinite(*az) || !(*el >= -90 && *el <= 90))
    throw InputError("--sun '" + *sun + "': expected AZIMUTH,ELEVATION in degrees (east of north; -90..90)");
  c.position.azimuth_deg = *az;
  c.position.elevation_deg = *el;
  c.position.elevation_unrefracted_deg = *el;
  c.position.zenith_deg = 90.0 - *el;
  c.position.sun = enu_from_az_el(*az, *el);
  c.when = "what-if (--sun)";
  return c;
}

}  // namespace vitrail::app
