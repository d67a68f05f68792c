#include "core/frame.h"

#include <algorithm>

#include <glm/geometric.hpp>

#include "core/error.h"
#include "core/illuminance.h"
#include "core/sky.h"

namespace vitrail {

namespace {
WavelengthGrid grid_for(int samples) { return samples == 0 ? WavelengthGrid::rgb() : WavelengthGrid::sampled(samples); }

SampledSpectrum times(const SampledSpectrum& light, const SampledSpectrum& albedo) {
  SampledSpectrum s = light;
  for (std::size_t i = 0; i < s.value.size(); ++i) s.value[i] *= albedo.at(s.wavelength_nm[i]);
  return s;
}
}  // namespace

FramePipeline::FramePipeline(const Scene& scene, const FrameOptions& options)
    : scene_(scene), solar_(scene.site.observer, {}, scene.fidelity.solar), sky_(options.sky) {
  const int samples = options.spectral_samples.value_or(scene.fidelity.spectral_samples);
  optics_ = std::make_unique<SceneOptics>(scene, grid_for(samples), options.optics, options.detail);
  occlusion_ = std::make_unique<Occlusion>(scene);
  features_ = render_features(scene, options.detail);
}

Frame FramePipeline::at(Instant t) const { return at(solar_.position(t), t); }

Frame FramePipeline::at(const SolarPosition& sun) const { return at(sun, std::nullopt); }

Frame FramePipeline::at(const SolarPosition& sun, std::optional<Instant> t) const {
  Frame f;
  f.sun = sun;
  const SkyConditions c = sky_conditions(sky_, scene_.fidelity, sun, t);
  f.diffuse_horizontal_lux = c.diffuse_horizontal_lux;
  f.direct_normal_lux = c.direct_normal_lux;
  f.sky_model = c.model;
  Daylight daylight;
  const glm::dvec3 s{sun.sun.east, sun.sun.north, sun.sun.up};
  VITRAIL_CHECK(glm::length(s) > 0.5);
  daylight.sun = glm::normalize(s);
  daylight.direct_normal = c.direct_normal;
  daylight.sky_shape = c.sky_shape;
  daylight.diffuse_horizontal_lux = c.diffuse_horizontal_lux;
  f.visibility = occlusion_->evaluate(sun, c.sky ? &*c.sky : nullptr);
  // Ground light per pane: ρ (E_beam,h ground_sun + D_v ground_sky), photometric on the 1 nm grid.
  const SampledSpectrum& albedo = scene_.site.albedo;
  const double sin_h = std::max(0.0, daylight.sun.z);
  const double beam_lux = c.direct_normal.value.empty() ? 0.0 : sin_h * photometric(times(c.direct_normal, albedo));
  double sky_lux = 0;
  if (c.diffuse_horizontal_lux > 0) {
    if (c.sky_shape.value.empty()) {
      const SpectrumTable& d65 = cie_d65();
      SampledSpectrum d{d65.wavelength_nm, d65.value};
      const double y = photometric(d);
      sky_lux = y > 0 ? c.diffuse_horizontal_lux * photometric(times(d, albedo)) / y : 0.0;
    } else {
      sky_lux = photometric(times(c.sky_shape, albedo));
    }
  }
  for (PaneVisibility& v : f.visibility) v.ground_illuminance_lux = beam_lux * v.ground_sun + sky_lux * v.ground_sky;
  f.lighting = frame_lighting(*optics_, daylight, f.visibility);
  return f;
}

}  // namespace vitrail
