#pragma once
// Per-pane brightness over time, computed in core (no GPU): what panes.csv, the charts and the
// physical checks of a time-lapse are made of.
#include <vector>

#include "core/frame.h"
#include "core/spectrum.h"

namespace vitrail {

struct PaneSample {
  double sunlit_fraction = 0;
  double sky_view = 0;
  /// Luminance of the pane seen head-on from inside (view along the inward normal), cd/m²: the
  /// diffuse and lobe terms of shade_pixel() without antique detail.
  double luminance_cd_m2 = 0;
  /// Illuminance on the pane's outer face, lux: direct sun (× cos incidence × sunlit fraction) plus
  /// the sky's share through occlusion plus the light the ground reflects onto it.
  double illuminance_lux = 0;
  /// Its ground-reflected part alone, lux.
  double ground_illuminance_lux = 0;
  /// Its direct-sun part alone, lux.
  double direct_illuminance_lux = 0;
  /// Linear sRGB of the transmitted light seen head-on, scaled so that 0.2126 r + 0.7152 g + 0.0722 b is
  /// the luminance in cd/m² (the EXR convention).
  Rgb rgb;
};

struct SeriesFrame {
  SolarPosition sun;
  std::vector<PaneSample> panes;  ///< one per Scene::panes entry
};

/// The series sample of one frame of `pipeline`.
SeriesFrame series_frame(const FramePipeline& pipeline, const Frame& frame);

}  // namespace vitrail
