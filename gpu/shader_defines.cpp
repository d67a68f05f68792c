#include "gpu/shader_defines.h"

#include <cstdio>

#include "core/glare.h"
#include "core/spectrum.h"

namespace vitrail::gpu {

namespace {

// A GLSL float literal that reads back as the float nearest `v`: %.9g, and ".0" when that is integral.
std::string float_literal(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  std::string s = buf;
  if (s.find_first_of(".en") == std::string::npos) s += ".0";  // "n": nan/inf stay as written (an error)
  return s;
}

std::string define(const char* name, const std::string& value) { return std::string("#define ") + name + " " + value + "\n"; }

}  // namespace

std::string shader_defines(const RenderFeatures& f) {
  std::string s;
  if (f.sky) s += "#define VITRAIL_SKY 1\n";
  if (f.cames) s += "#define VITRAIL_CAMES 1\n";
  if (f.lobe) s += "#define VITRAIL_LOBE 1\n";
  if (f.thickness_noise) s += "#define VITRAIL_THICKNESS_NOISE 1\n";
  if (f.ripple) s += "#define VITRAIL_RIPPLE 1\n";
  if (f.streaks) s += "#define VITRAIL_STREAKS 1\n";
  if (f.seeds) s += "#define VITRAIL_SEEDS 1\n";
  if (f.paint) s += "#define VITRAIL_PAINT 1\n";
  return s;
}

std::string shader_constants() {
  std::string s;
  s += define("VITRAIL_EFFICACY", float_literal(kMaxLuminousEfficacy));
  // GLSL's mat3(...) takes columns: the X, Y and Z columns of the row-major C++ matrix.
  std::string m = "mat3(";
  for (int column = 0; column < 3; ++column)
    for (int row = 0; row < 3; ++row)
      m += float_literal(kXyzToLinearSrgb[row][column]) + (column == 2 && row == 2 ? ")" : ", ");
  s += define("VITRAIL_XYZ_TO_LINEAR_SRGB", m);
  s += define("VITRAIL_LOBE_SERIES_LIMIT", float_literal(kLobeSeriesLimit));
  s += define("VITRAIL_RIPPLE_OCTAVE", float_literal(kRippleOctave));
  s += define("VITRAIL_LEAD_PROFILE_DEPTH", float_literal(kLeadProfileDepth));
  s += define("VITRAIL_STREAK_STREAM", std::to_string(kStreakStream) + "u");
  s += define("VITRAIL_SEED_STREAM", std::to_string(kSeedStream) + "u");
  const auto location = [&](const char* name, int value) { s += define(name, std::to_string(value)); };
  location("VITRAIL_LOC_GLASS_VIEW_PROJECTION", glass_uniform::kViewProjection);
  location("VITRAIL_LOC_GLASS_CAMERA", glass_uniform::kCamera);
  location("VITRAIL_LOC_GLASS_LPRIME", glass_uniform::kLprime);
  location("VITRAIL_LOC_GLASS_LEAD", glass_uniform::kLead);
  location("VITRAIL_LOC_GLASS_STEP_X", glass_uniform::kStepX);
  location("VITRAIL_LOC_GLASS_STEP_Y", glass_uniform::kStepY);
  location("VITRAIL_LOC_GLASS_FORWARD", glass_uniform::kForward);
  location("VITRAIL_LOC_DISPLAY_ORIGIN", display_uniform::kOrigin);
  location("VITRAIL_LOC_DISPLAY_SCALE", display_uniform::kScale);
  location("VITRAIL_LOC_DISPLAY_FC_BANDS", display_uniform::kFcBands);
  location("VITRAIL_LOC_DISPLAY_FC_LOG_MIN", display_uniform::kFcLogMin);
  location("VITRAIL_LOC_DISPLAY_FC_PER_DECADE", display_uniform::kFcPerDecade);
  location("VITRAIL_LOC_DISPLAY_FC_EFFICACY", display_uniform::kFcEfficacy);
  location("VITRAIL_LOC_DISPLAY_FC_TABLE", display_uniform::kFcTable);
  location("VITRAIL_LOC_DISPLAY_ADAPTED", display_uniform::kAdapted);
  location("VITRAIL_LOC_DISPLAY_ADAPT", display_uniform::kAdapt);
  location("VITRAIL_LOC_GLARE_SRC_SIZE", glare_uniform::kSrcSize);
  location("VITRAIL_LOC_GLARE_DST_HEIGHT", glare_uniform::kDstHeight);
  location("VITRAIL_LOC_GLARE_AXIS", glare_uniform::kAxis);
  location("VITRAIL_LOC_GLARE_RADIUS", glare_uniform::kRadius);
  location("VITRAIL_LOC_GLARE_KEEP", glare_uniform::kKeep);
  location("VITRAIL_LOC_GLARE_OCTAVES", glare_uniform::kOctaves);
  location("VITRAIL_LOC_GLARE_TAPS", glare_uniform::kTaps);
  location("VITRAIL_LOC_GLARE_WEIGHT", glare_uniform::kWeight);
  location("VITRAIL_LOC_GLARE_COARSER", glare_uniform::kCoarser);
  location("VITRAIL_LOC_GLARE_FINAL", glare_uniform::kFinal);
  location("VITRAIL_GLARE_MAX_RADIUS", glare_uniform::kGlareMaxRadius);
  location("VITRAIL_GLARE_OCTAVES", kGlareOctaves);
  location("VITRAIL_LOC_INTERIOR_VIEW_PROJECTION", interior_uniform::kViewProjection);
  location("VITRAIL_LOC_INTERIOR_WINDOW_COUNT", interior_uniform::kWindowCount);
  location("VITRAIL_LOC_INTERIOR_SUN", interior_uniform::kSun);
  location("VITRAIL_LOC_INTERIOR_SUN_SAMPLE_COUNT", interior_uniform::kSunSampleCount);
  location("VITRAIL_LOC_INTERIOR_AMBIENT", interior_uniform::kAmbient);
  location("VITRAIL_LOC_INTERIOR_SUN_MATRIX", interior_uniform::kSunMatrix);
  location("VITRAIL_LOC_INTERIOR_TEXEL_M", interior_uniform::kTexelM);
  location("VITRAIL_LOC_INTERIOR_DEPTH_M", interior_uniform::kDepthM);
  location("VITRAIL_LOC_INTERIOR_ATLAS_CELL_M", interior_uniform::kAtlasCellM);
  location("VITRAIL_LOC_INTERIOR_PCF_TAPS", interior_uniform::kPcfTaps);
  location("VITRAIL_LOC_INTERIOR_SUN_DIRS", interior_uniform::kSunDirs);
  location("VITRAIL_LOC_INTERIOR_FACING_COUNT", interior_uniform::kFacingCount);
  location("VITRAIL_LOC_INTERIOR_FACING", interior_uniform::kFacing);
  location("VITRAIL_LOC_INTERIOR_LOBE_SIGMA", interior_uniform::kLobeSigma);
  location("VITRAIL_LOC_INTERIOR_BEAM_TEXEL_M", interior_uniform::kBeamTexelM);
  location("VITRAIL_LOC_HAZE_INVERSE_VIEW_PROJECTION", haze_uniform::kInverseViewProjection);
  location("VITRAIL_LOC_HAZE_CAMERA", haze_uniform::kCamera);
  location("VITRAIL_LOC_HAZE_SUN", haze_uniform::kSun);
  location("VITRAIL_LOC_HAZE_SUN_MATRIX", haze_uniform::kSunMatrix);
  location("VITRAIL_LOC_HAZE_TEXEL_M", haze_uniform::kTexelM);
  location("VITRAIL_LOC_HAZE_DEPTH_M", haze_uniform::kDepthM);
  location("VITRAIL_LOC_HAZE_HAZE", haze_uniform::kHaze);
  location("VITRAIL_LOC_HAZE_STEPS", haze_uniform::kSteps);
  location("VITRAIL_LOC_HAZE_SIZE", haze_uniform::kSize);
  location("VITRAIL_LOC_HAZE_FACTOR", haze_uniform::kFactor);
  location("VITRAIL_LOC_BEAMMAP_SUN_VIEW_PROJECTION", beammap_uniform::kSunViewProjection);
  location("VITRAIL_LOC_BEAMMAP_SUN", beammap_uniform::kSun);
  location("VITRAIL_LOC_BEAMMAP_SUN_MATRIX", beammap_uniform::kSunMatrix);
  location("VITRAIL_LOC_BEAMMAP_TEXEL_M", beammap_uniform::kTexelM);
  location("VITRAIL_LOC_BEAMMAP_DEPTH_M", beammap_uniform::kDepthM);
  location("VITRAIL_LOC_PASSTHROUGH_COLOR", passthrough_uniform::kColor);
  location("VITRAIL_LOC_PASSTHROUGH_PANE", passthrough_uniform::kPane);
  location("VITRAIL_LOC_PASSTHROUGH_SUNLIT", passthrough_uniform::kSunlit);
  location("VITRAIL_LOC_BASELINE_VIEW_PROJECTION", baseline_uniform::kViewProjection);
  location("VITRAIL_LOC_SUNMAP_SUN_VIEW_PROJECTION", sunmap_uniform::kSunViewProjection);
  return s;
}

}  // namespace vitrail::gpu
