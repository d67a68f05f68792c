#pragma once
// Which models a scene requires, and why: the single place that decides what is computed (occlusion,
// sky, cames, spectral grid), used by `vitrail inspect` and by the renderers' feature variants.
#include <cstdint>
#include <string>
#include <vector>

#include "core/scene.h"

namespace vitrail {

struct Requirement {
  std::string model;  ///< "solar", "occlusion", "sky", "spectral", "cames", "interior"
  bool on = true;
  std::string why;    ///< "no building mesh", "CIE general sky type 12 (clear)", …
};

struct SceneRequirements {
  bool occlusion = false;  ///< a building mesh with triangles
  bool sky = false;        ///< fidelity sky = cie
  bool cames = false;      ///< some window has came_width > 0
  bool interior = false;   ///< an [interior] mesh: the lit interior is rendered and sensors can be sampled
  int spectral_samples = 0;
  /// Worst-case shadow rays per frame (every pane facing the sun): panes × samples × sun samples.
  std::uint64_t shadow_rays_per_frame = 0;
  /// Sky-view rays, once per scene.
  std::uint64_t sky_rays_per_scene = 0;
  std::vector<Requirement> list;  ///< in a fixed order: solar, occlusion, sky, spectral, cames, interior
};

SceneRequirements requirements(const Scene& scene);

}  // namespace vitrail
