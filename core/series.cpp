#include "core/series.h"

#include <glm/geometric.hpp>

#include "core/illuminance.h"
#include "core/spectrum.h"

namespace vitrail {

SeriesFrame series_frame(const FramePipeline& pipeline, const Frame& frame) {
  const Scene& scene = pipeline.scene();
  SeriesFrame s;
  s.sun = frame.sun;
  s.panes.resize(scene.panes.size());
  const double direct_normal_lux = frame.sun.sun.up > 0 ? frame.direct_normal_lux : 0.0;
  RenderFeatures head_on = pipeline.features();
  head_on.thickness_noise = false;
  head_on.ripple = false;
  const glm::dvec3 sun{frame.sun.sun.east, frame.sun.sun.north, frame.sun.sun.up};
  for (std::size_t i = 0; i < scene.panes.size(); ++i) {
    const Window& w = scene.windows[static_cast<std::size_t>(scene.panes[i].window)];
    const PaneVisibility& v = frame.visibility[i];
    PaneSample& p = s.panes[i];
    p.sunlit_fraction = v.sunlit_fraction;
    p.sky_view = v.sky_view;
    const double cos_i = glm::dot(w.frame.n, sun);
    p.direct_illuminance_lux = cos_i > 0 ? direct_normal_lux * cos_i * v.sunlit_fraction : 0.0;
    p.ground_illuminance_lux = v.ground_illuminance_lux;
    p.illuminance_lux = p.direct_illuminance_lux + v.sky_illuminance_lux + v.ground_illuminance_lux;
    const Xyz xyz = shade_pixel(frame.lighting.panes[i], frame.lighting.lprime, -w.frame.n, PaneDetail{}, head_on);
    p.luminance_cd_m2 = kMaxLuminousEfficacy * xyz.y;
    const Rgb rgb = xyz_to_linear_srgb(xyz);
    p.rgb = {kMaxLuminousEfficacy * rgb.r, kMaxLuminousEfficacy * rgb.g, kMaxLuminousEfficacy * rgb.b};
  }
  return s;
}

}  // namespace vitrail
