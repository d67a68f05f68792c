#pragma once
// The #define lines the C++ side inserts after a shader's #version line (gl.h shader_with_prelude()):
// the glass variant's feature switches, and every constant the GLSL shares with core — numbers and
// uniform locations — written from the C++ constants, so that no shader holds a copy
// (docs/rendering.md, "Shader sources"). OpenGL's business, so here in gpu rather than in core.
#include <string>

#include "core/pane_lighting.h"

namespace vitrail::gpu {

/// "#define VITRAIL_SKY 1\n..." for the features that are on (core RenderFeatures), one line each.
std::string shader_defines(const RenderFeatures& features);

/// Uniform locations of the glass program; the GLSL reads them as VITRAIL_LOC_GLASS_<NAME>.
namespace glass_uniform {
inline constexpr int kViewProjection = 0;  ///< glass.vert u_view_projection (mat4)
inline constexpr int kCamera = 1;          ///< glass.frag u_camera (vec3, eye position)
inline constexpr int kLprime = 2;          ///< u_lprime (vec3, FrameLighting::lprime)
inline constexpr int kLead = 3;            ///< u_lead (vec3, FrameLighting::lead)
inline constexpr int kStepX = 4;           ///< u_step_x (vec3, PixelSteps::x)
inline constexpr int kStepY = 5;           ///< u_step_y (vec3, PixelSteps::y)
inline constexpr int kForward = 6;         ///< u_forward (vec3, CameraModel::forward)
}  // namespace glass_uniform

/// Uniform locations of the display program (display.frag): VITRAIL_LOC_DISPLAY_<NAME>.
namespace display_uniform {
inline constexpr int kOrigin = 0;        ///< u_origin (ivec2)
inline constexpr int kScale = 1;         ///< u_scale (float, K_cd / L_max)
inline constexpr int kFcBands = 2;       ///< u_fc_bands (int, 0: no false colour)
inline constexpr int kFcLogMin = 3;      ///< u_fc_log_min (float)
inline constexpr int kFcPerDecade = 4;   ///< u_fc_per_decade (float)
inline constexpr int kFcEfficacy = 5;    ///< u_fc_efficacy (float, K_cd)
inline constexpr int kFcTable = 6;       ///< u_fc_table[VITRAIL_FALSE_COLOR_MAX_BANDS] (vec3)
inline constexpr int kAdapted = 200;     ///< u_adapted (int, 0: no chromatic adaptation; after the table's locations)
inline constexpr int kAdapt = 201;       ///< u_adapt (mat3, core/chromatic_adaptation.h, linear sRGB)
}  // namespace display_uniform

/// Uniform locations of the glare program (glare.frag, gpu/glare_pass.h): VITRAIL_LOC_GLARE_<NAME>.
namespace glare_uniform {
inline constexpr int kSrcSize = 1;     ///< u_src_size (ivec2, the sampled level's size)
inline constexpr int kDstHeight = 2;   ///< u_dst_height (int, the drawn level's height)
inline constexpr int kAxis = 3;        ///< u_axis (int: 0 along x, 1 along y)
inline constexpr int kRadius = 4;      ///< u_radius (int, ≤ kGlareMaxRadius)
inline constexpr int kKeep = 5;        ///< u_keep (float, 1 − s)
inline constexpr int kOctaves = 6;     ///< u_octaves (int, the octaves blurred at the level drawn)
inline constexpr int kTaps = 10;       ///< u_taps[2 kGlareMaxRadius + 1] (float)
inline constexpr int kWeight = 40;     ///< u_weight[kGlareOctaves] (float)
inline constexpr int kCoarser = 50;    ///< u_coarser (int: 1 when a coarser sum is brought up)
inline constexpr int kFinal = 51;      ///< u_final (int: 1 at level 0, where the frame is added)
/// Taps each side of a blur pass: σ stays under 2 texels at its level (core/glare.cpp), so ⌈3σ⌉ ≤ 6;
/// room for σ under 4.
inline constexpr int kGlareMaxRadius = 12;
}  // namespace glare_uniform

/// Uniform locations of the interior program (interior.vert, interior.frag): VITRAIL_LOC_INTERIOR_<NAME>.
namespace interior_uniform {
inline constexpr int kViewProjection = 0;  ///< u_view_projection (mat4)
inline constexpr int kWindowCount = 1;  ///< u_window_count (int)
inline constexpr int kSun = 2;  ///< u_sun (vec3)
inline constexpr int kSunSampleCount = 3;  ///< u_sun_sample_count (int)
inline constexpr int kAmbient = 4;  ///< u_ambient (vec3)
inline constexpr int kSunMatrix = 5;  ///< u_sun_matrix (mat4)
inline constexpr int kTexelM = 6;  ///< u_texel_m (float)
inline constexpr int kDepthM = 7;  ///< u_depth_m (float)
inline constexpr int kAtlasCellM = 8;  ///< u_atlas_cell_m (float)
inline constexpr int kPcfTaps = 9;  ///< u_pcf_taps (int)
inline constexpr int kSunDirs = 10;  ///< u_sun_dirs (vec3)
inline constexpr int kFacingCount = 30;  ///< u_facing_count (int)
inline constexpr int kFacing = 31;  ///< u_facing (int)
inline constexpr int kLobeSigma = 100;  ///< u_lobe_sigma (float)
inline constexpr int kBeamTexelM = 101;  ///< u_beam_texel_m (float)
}  // namespace interior_uniform

/// Uniform locations of the haze program (haze.frag): VITRAIL_LOC_HAZE_<NAME>.
namespace haze_uniform {
inline constexpr int kInverseViewProjection = 0;  ///< u_inverse_view_projection (mat4)
inline constexpr int kCamera = 1;  ///< u_camera (vec3)
inline constexpr int kSun = 2;  ///< u_sun (vec3)
inline constexpr int kSunMatrix = 3;  ///< u_sun_matrix (mat4)
inline constexpr int kTexelM = 4;  ///< u_texel_m (float)
inline constexpr int kDepthM = 5;  ///< u_depth_m (float)
inline constexpr int kHaze = 6;  ///< u_haze (vec3)
inline constexpr int kSteps = 7;  ///< u_steps (int)
inline constexpr int kSize = 8;  ///< u_size (vec2)
inline constexpr int kFactor = 9;  ///< u_factor (int: frame pixels per low-resolution pixel; haze.frag, hazeup.frag)
}  // namespace haze_uniform

/// Uniform locations of the beammap program (beammap.vert, beammap.frag): VITRAIL_LOC_BEAMMAP_<NAME>.
namespace beammap_uniform {
inline constexpr int kSunViewProjection = 0;  ///< u_sun_view_projection (mat4)
inline constexpr int kSun = 1;  ///< u_sun (vec3)
inline constexpr int kSunMatrix = 2;  ///< u_sun_matrix (mat4)
inline constexpr int kTexelM = 3;  ///< u_texel_m (float)
inline constexpr int kDepthM = 4;  ///< u_depth_m (float)
}  // namespace beammap_uniform

/// Uniform locations of the passthrough program (passthrough.frag): VITRAIL_LOC_PASSTHROUGH_<NAME>.
namespace passthrough_uniform {
inline constexpr int kColor = 0;  ///< u_color (vec4)
inline constexpr int kPane = 1;  ///< u_pane (int)
inline constexpr int kSunlit = 2;  ///< u_sunlit (float)
}  // namespace passthrough_uniform

/// Uniform locations of the baseline program (baseline.vert): VITRAIL_LOC_BASELINE_<NAME>.
namespace baseline_uniform {
inline constexpr int kViewProjection = 3;  ///< u_view_projection (mat4)
}  // namespace baseline_uniform

/// Uniform locations of the sunmap program (sunmap.vert): VITRAIL_LOC_SUNMAP_<NAME>.
namespace sunmap_uniform {
inline constexpr int kSunViewProjection = 0;  ///< u_sun_view_projection (mat4)
}  // namespace sunmap_uniform

/// The constants every vitrail shader may use, one #define a line:
///   VITRAIL_EFFICACY            kMaxLuminousEfficacy (683 lm/W, core/spectrum.h)
///   VITRAIL_XYZ_TO_LINEAR_SRGB  kXyzToLinearSrgb as a GLSL mat3 (column-major)
///   VITRAIL_LOBE_SERIES_LIMIT   kLobeSeriesLimit (core/pane_lighting.h lobe_power)
///   VITRAIL_RIPPLE_OCTAVE       kRippleOctave
///   VITRAIL_LEAD_PROFILE_DEPTH, VITRAIL_STREAK_STREAM, VITRAIL_SEED_STREAM (core/pane_lighting.h)
///   VITRAIL_LOC_<PROGRAM>_*     the uniform locations above (glass, display, interior, haze,
///                               beammap, passthrough, baseline, sunmap)
/// Floats are written with 9 significant digits (exact for a float) and always as float literals.
std::string shader_constants();

}  // namespace vitrail::gpu
