#pragma once
// The colour of a glass that display tests and reports compare with: CIE D65 through the glass at normal
// incidence (full optics), as XYZ relative to the light, so Y is the luminous transmittance.
#include "core/glass.h"
#include "core/optics.h"
#include "core/spectrum.h"

namespace vitrail::testing {

inline Xyz d65_through(const Glass& glass, const WavelengthGrid& grid = WavelengthGrid::reference()) {
  const auto d65 = grid.project([](double nm) { return cie_d65().at(nm); });
  const PaneSpectra s = evaluate_pane(project_glass(glass, grid), Incidence::from_degrees(0), OpticsModel::full);
  std::vector<double> p(d65.size());
  for (std::size_t i = 0; i < p.size(); ++i) p[i] = d65[i] * s.transmittance[i];
  const Xyz c = grid.to_xyz(p), w = grid.to_xyz(d65);
  return {c.x / w.y, c.y / w.y, c.z / w.y};
}

}  // namespace vitrail::testing
