#include "core/requirements.h"

#include "core/sky.h"

namespace vitrail {

SceneRequirements requirements(const Scene& s) {
  SceneRequirements r;
  const Fidelity& f = s.fidelity;
  r.occlusion = s.building && s.building->triangle_count() > 0;
  r.sky = f.sky == SkyModel::cie;
  for (const Window& w : s.windows) r.cames = r.cames || w.came_width_mm > 0;
  r.spectral_samples = f.spectral_samples;
  const std::uint64_t panes = s.panes.size();
  if (r.occlusion) {
    r.shadow_rays_per_frame = panes * static_cast<std::uint64_t>(f.shadow_samples) * static_cast<std::uint64_t>(f.sun_samples);
    if (r.sky) r.sky_rays_per_scene = panes * static_cast<std::uint64_t>(f.sky_samples);
  }
  r.list.push_back({"solar", true,
                    f.solar == SolarAlgorithm::spa ? "NREL SPA (±0.0003°)" : "fast Meeus algorithm (≤ 0.012°, docs/solar.md)"});
  r.list.push_back({"occlusion", r.occlusion,
                    r.occlusion ? "building mesh " + s.building->file.filename().string() + ", " +
                                      std::to_string(s.building->triangle_count()) + " triangles; " +
                                      std::to_string(f.shadow_samples) + " pane samples × " + std::to_string(f.sun_samples) +
                                      " sun-disk samples per sunlit pane"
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
