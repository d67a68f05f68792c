#pragma once
// One frame of a scene, end to end on the CPU: sun position → the sky of the run (sky_light.h: clear,
// CIE, overcast or a weather file, with twilight) → occlusion → ground light → per-pane lighting. What `vitrail render`, the time-lapse and the tests all run per instant; the
// per-scene work (glass tables, sample points, sky-view rays, the Embree scene) is done once here.
#include <memory>
#include <optional>

#include "core/occlusion.h"
#include "core/pane_lighting.h"
#include "core/scene.h"
#include "core/sky_light.h"
#include "core/solar.h"

namespace vitrail {

struct FrameOptions {
  OpticsModel optics = OpticsModel::full;
  std::optional<int> spectral_samples;  ///< override of the scene's fidelity: 0 = rgb, else 4..81
  AntiqueDetail detail;                 ///< antique-glass detail (off by default)
  SkyChoice sky;                        ///< `--sky` / `--weather` (default: the clear sky)
};

struct Frame {
  SolarPosition sun;
  double diffuse_horizontal_lux = 0;  ///< the sky's D_v (0 with the sky off or below −18°; twilight below 0°)
  double direct_normal_lux = 0;       ///< the beam's illuminance normal to it (0 with the sun down)
  std::string sky_model;              ///< SkyConditions::model, e.g. "clear cie:12", "twilight", "perez bin 3"
  std::vector<PaneVisibility> visibility;
  FrameLighting lighting;
};

class FramePipeline {
public:
  /// The scene must outlive the pipeline.
  FramePipeline(const Scene& scene, const FrameOptions& options = {});
  const Scene& scene() const { return scene_; }
  const SceneOptics& optics() const { return *optics_; }
  const Occlusion& occlusion() const { return *occlusion_; }
  const SolarCalculator& solar() const { return solar_; }
  /// Only the features the scene uses (render_features()).
  const RenderFeatures& features() const { return features_; }
  Frame at(Instant t) const;
  /// For a given sun position (e.g. a what-if sun). An epw sky needs the instant: InputError.
  Frame at(const SolarPosition& sun) const;
  const SkyChoice& sky() const { return sky_; }

private:
  const Scene& scene_;
  SolarCalculator solar_;
  std::unique_ptr<SceneOptics> optics_;
  std::unique_ptr<Occlusion> occlusion_;
  RenderFeatures features_;
  SkyChoice sky_;
  Frame at(const SolarPosition& sun, std::optional<Instant> t) const;
};

}  // namespace vitrail
