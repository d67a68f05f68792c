#pragma once
// The speed/accuracy knobs (DESIGN.md "Fidelity knobs"), one plain struct with defaults, filled by
// scene files, the CLI and the GUI, and written into every output's metadata.
#include <string>
#include <string_view>

#include "core/solar.h"

namespace vitrail {

enum class SkyModel { off, cie };

struct Fidelity {
  std::string preset = "balanced";
  SolarAlgorithm solar = SolarAlgorithm::spa;
  int spectral_samples = 16;  ///< 0 = rgb, else 4..81 over 380-780 nm
  int shadow_samples = 64;    ///< sample points per pane of kSampleReferenceArea or more (occlusion.h)
  int sun_samples = 4;        ///< directions over the sun's disk per sample point
  SkyModel sky = SkyModel::cie;
  int sky_type = 12;          ///< CIE general sky 1..15
  int sky_samples = 64;       ///< cosine-weighted directions per pane of kSampleReferenceArea or more
  bool texture = true;        ///< the glasses' own texture (GlassTexture: seeds, streaks, hammered surface,
                              ///< thickness variation); off in draft
  bool paint = true;          ///< the windows' painted detail (grisaille, silver stain; core/paint.h); off in draft
  bool lobe_spread = true;    ///< the interior's sun pools spread by textured glass's forward lobe (scatter_exponent
                              ///< < 1000; docs/interior.md "Textured glass"); off in draft: every pane images sharply
  bool masonry = true;        ///< the interior's stone drawn as ashlar courses, joints and blocks (core/masonry.h,
                              ///< docs/interior.md "Masonry"; the area-mean reflectance unchanged); off in draft
  bool sky_visibility = true; ///< the interior's sky light blocked by piers, jambs and tracery (shadow rays per
                              ///< sky term, docs/interior.md "Sky visibility"); off in draft: Lambert's unblocked
                              ///< form factors

  /// "balanced" etc.; throws InputError for an unknown preset.
  static Fidelity preset_named(std::string_view name);
  /// Throws InputError naming the knob when one is out of range.
  void validate() const;
  /// One line, e.g. "preset=balanced solar=spa spectral=16 shadow=16 sun=4 sky=cie(12) sky_samples=64 texture=on paint=on lobe=on masonry=on sky_vis=on".
  std::string to_string() const;
};

}  // namespace vitrail
