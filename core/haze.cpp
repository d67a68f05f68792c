#include "core/haze.h"

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "core/error.h"
#include "core/text.h"

namespace vitrail {

void Haze::validate() const {
  if (!(scattering_per_m >= 0 && scattering_per_m <= 1)) throw InputError("--haze: scattering must be 0..1 per metre");
  if (!(absorption_per_m >= 0 && absorption_per_m <= 1)) throw InputError("--haze: absorption must be 0..1 per metre");
  if (!(g > -1 && g < 1)) throw InputError("--haze: the asymmetry g must lie in (-1, 1)");
}

Haze parse_haze(const std::string& text) {
  Haze h;
  const std::vector<std::string_view> parts = split_csv_line(text);
  const auto bad = [&] {
    return InputError("--haze '" + text + "': expected SCATTERING[,G[,ABSORPTION]] (per metre; e.g. 0.02,0.6)");
  };
  if (parts.empty() || parts.size() > 3) throw bad();
  const auto number = [&](std::size_t i) {
    const auto v = parse_double(parts[i]);
    if (!v) throw bad();
    return *v;
  };
  h.scattering_per_m = number(0);
  if (parts.size() > 1) h.g = number(1);
  if (parts.size() > 2) h.absorption_per_m = number(2);
  try {
    h.validate();
  } catch (const InputError& e) {
    throw InputError(std::string(e.what()) + " (got '" + text + "')");
  }
  return h;
}

double henyey_greenstein(double mu, double g) {
  const double d = 1 + g * g - 2 * g * mu;
  return (1 - g * g) / (4 * std::numbers::pi * d * std::sqrt(d));
}

double inscatter_slab(const Haze& haze, double mu, double irradiance, double s0, double s1) {
  const double k = haze.scattering_per_m * henyey_greenstein(mu, haze.g) * irradiance;
  const double t = haze.extinction_per_m();
  return t > 0 ? k * (std::exp(-t * s0) - std::exp(-t * s1)) / t : k * (s1 - s0);
}

Xyz inscatter_reference(const InteriorReference& reference, const InteriorLighting& light, const Haze& haze,
                        glm::dvec3 origin, glm::dvec3 direction, double distance, int steps) {
  VITRAIL_CHECK(steps > 0);
  if (!haze.on() || !light.sun_up) return {};
  const double ds = distance / steps, t = haze.extinction_per_m();
  const double k = haze.scattering_per_m * henyey_greenstein(glm::dot(direction, light.sun), haze.g);
  Xyz sum;
  for (int i = 0; i < steps; ++i) {
    const double s = (i + 0.5) * ds;
    const Xyz e = reference.direct_along(origin + s * direction, light.sun, light.sun, light);
    const double w = k * std::exp(-t * s) * ds;
    sum = {sum.x + w * e.x, sum.y + w * e.y, sum.z + w * e.z};
  }
  return sum;
}

}  // namespace vitrail
