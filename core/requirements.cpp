#include "core/requirements.h"

#include <cmath>

#include "core/occlusion.h"
#include "core/polygon.h"
#include "core/sky.h"

namespace vitrail {

SceneRequirements requirements(const Scene& s) {
  SceneRequirements r;
  const Fidelity& f = s.fidelity;
  r.occlusion = s.building && s.building->triangle_count() > 0;
  r.sky = f.sky == SkyModel::cie;
  for (const Window& w : s.windows) r.cames = r.cames || w.came_width_mm > 0;
  r.spectral_samples = f.spectral_samples;
  if (r.occlusion) {
    // As Occlusion samples them: per pane, by its area (samples_for_area).
    std::uint64_t shadow = 0, sky = 0;
    for (const Pane& p : s.panes) {
      const double area = std::abs(signed_area(p.polygon));
      shadow += static_cast<std::uint64_t>(samples_for_area(f.shadow_samples, area, kMinShadowSamples));
      sky += static_cast<std::uint64_t>(samples_for_area(f.sky_samples, area, kMinSkySamples));
    }
    r.shadow_rays_per_frame = shadow * static_cast<std::uint64_t>(f.sun_samples);
    if (r.sky) r.sky_rays_per_scene = sky;
  }
  r.list.push_back({"solar", true,
                    f.solar == SolarAlgorithm::spa ? "NREL SPA (±0.0003°)" : "fast Meeus algorithm (≤ 0.012°, docs/solar.md)"});
  r.list.push_back({"occlusion", r.occlusion,
                    r.occlusion ? "building mesh " + s.building->file.filename().string() + ", " +
                                      std::to_string(s.building->triangle_count()) + " triangles; " +
                                      std::to_string(f.shadow_samples) + " pane samples (per 0.25 m2, at least 4) × " +
                                      std::to_string(f.sun_samples) + " sun-disk samples per sunlit pane"
                                : std::string("no building mesh: every pane facing the sun is fully sunlit, no rays")});
  r.list.push_back({"sky", r.sky,
                    r.sky ? "CIE general sky type " + std::to_string(f.sky_type) + " (" + cie_sky_type(f.sky_type).description +
                                "), " + std::to_string(f.sky_samples) + " sky directions per pane"
                          : std::string("sky = \"off\" in [fidelity]: direct sun only")});
  r.list.push_back({"spectral", true,
                    f.spectral_samples == 0 ? std::string("rgb: three observer-weighted bands (the paper's model)")
                                            : std::to_string(f.spectral_samples) + " samples over 380-780 nm"});
  r.list.push_back({"cames", r.cames, r.cames ? std::string("lead cames drawn along pane borders")
                                              : std::string("every window has came_width = 0")});
  r.interior = s.interior.has_value();
  if (r.interior) {
    const Interior& in = *s.interior;
    std::string materials;
    for (const InteriorMaterial& m : in.materials) materials += (materials.empty() ? "" : ", ") + m.name + " " + m.source;
    r.list.push_back({"interior", true,
                      in.mesh.file.filename().string() + ", " + std::to_string(in.mesh.triangle_count()) + " triangles, " +
                          std::to_string(in.mesh.object_names.size()) + " objects; materials: " +
                          (materials.empty() ? std::string("none (all default)") : materials) +
                          "; direct sun through the panes, window sky, interreflection"});
  } else {
    r.list.push_back({"interior", false, "no interior mesh"});
  }
  return r;
}

}  // namespace vitrail
