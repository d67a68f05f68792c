#include "core/fidelity.h"

#include <vector>

#include "core/error.h"
#include "core/text.h"

namespace vitrail {

Fidelity Fidelity::preset_named(std::string_view name) {
  Fidelity f;
  f.preset = std::string(name);
  if (name == "draft") {
    f.solar = SolarAlgorithm::fast;
    f.spectral_samples = 0;
    f.shadow_samples = 8;
    f.sun_samples = 1;
    f.sky_samples = 16;
    f.texture = false;
    f.paint = false;
    f.lobe_spread = false;
    f.masonry = false;
    f.sky_visibility = false;
  } else if (name == "balanced") {
    // the defaults
  } else if (name == "reference") {
    f.spectral_samples = 81;
    f.shadow_samples = 256;
    f.sun_samples = 16;
    f.sky_samples = 256;
  } else {
    const std::vector<std::string> presets = {"draft", "balanced", "reference"};
    throw InputError("unknown fidelity preset '" + std::string(name) + "'" + did_you_mean(name, presets) +
                     ": expected draft, balanced or reference");
  }
  return f;
}

void Fidelity::validate() const {
  if (spectral_samples != 0 && (spectral_samples < 4 || spectral_samples > 81))
    throw InputError("spectral: " + std::to_string(spectral_samples) + " samples is outside 4..81 (or \"rgb\")");
  if (shadow_samples < 1 || shadow_samples > 65536)
    throw InputError("shadow_samples: " + std::to_string(shadow_samples) + " is outside 1..65536");
  if (sun_samples < 1 || sun_samples > 1024)
    throw InputError("sun_samples: " + std::to_string(sun_samples) + " is outside 1..1024");
  if (sky_type < 1 || sky_type > 15) throw InputError("sky_type: " + std::to_string(sky_type) + " is outside 1..15");
  if (sky_samples < 1 || sky_samples > 65536)
    throw InputError("sky_samples: " + std::to_string(sky_samples) + " is outside 1..65536");
}

std::string Fidelity::to_string() const {
  return "preset=" + preset + " solar=" + std::string(vitrail::to_string(solar)) +
         " spectral=" + (spectral_samples == 0 ? std::string("rgb") : std::to_string(spectral_samples)) +
         " shadow=" + std::to_string(shadow_samples) + " sun=" + std::to_string(sun_samples) +
         " sky=" + (sky == SkyModel::off ? std::string("off") : "cie(" + std::to_string(sky_type) + ")") +
         " sky_samples=" + std::to_string(sky_samples) + " texture=" + (texture ? "on" : "off") + " paint=" + (paint ? "on" : "off") +
         " lobe=" + (lobe_spread ? "on" : "off") + " masonry=" + (masonry ? "on" : "off") +
         " sky_vis=" + (sky_visibility ? "on" : "off");
}

}  // namespace vitrail
