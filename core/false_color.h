#pragma once
// False colour: luminance in bands of log cd/m², as Radiance's falsecolor -log draws it, for reading
// the light in a frame rather than looking at it. One rule for the PNGs (CPU) and the GUI's viewport
// (gpu/shaders/display.frag, its band colours uploaded from false_color_band_rgb8()), so both show
// the same band for a pixel (but where float and double round log10 Y to different sides of a band edge); docs/rendering.md "False colour".
//
// The scale spans `decades` decades below `max_cd_m2`, with `bands_per_decade` bands in each: a pixel
// of luminance Y (cd/m², the Y of the photometric colour) falls in band
//   b = floor(bands_per_decade · (log10 Y − log10 max_cd_m2 + decades)),
// b < 0 (below the scale, and no light) is black and b ≥ bands() (above it) is white. Band b is drawn
// in the Turbo colour map (Mikhailov 2019, Google AI blog "Turbo, An Improved Rainbow Colormap for
// Visualization"; the polynomial fit of R. Du, Apache-2.0) at (b + 0.5) / bands(), 8-bit sRGB.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace vitrail {

struct FalseColorScale {
  double max_cd_m2 = 1e4;  ///< top of the scale (> 0)
  int decades = 5;         ///< 1..12
  int bands_per_decade = 2;  ///< 1..4
  int bands() const { return decades * bands_per_decade; }
  double min_cd_m2() const;
  /// The band of luminance y: −1 below the scale (and for y ≤ 0 or NaN), bands() above it.
  int band(double y_cd_m2) const;
  /// The lower edge of band b, cd/m² (b = bands() gives max_cd_m2).
  double band_floor(int b) const;
};

/// Largest number of bands a scale may have (the GLSL table's size).
inline constexpr int kMaxFalseColorBands = 48;

/// The default scale of a frame exposed at ev100: its top the power of ten at or above the exposure's
/// saturation luminance times the tone curve's white (core/tone_map.h: what the display still
/// distinguishes), 5 decades, 2 bands a decade.
FalseColorScale false_color_scale_for_ev100(double ev100);
/// `--false-color-range MIN,MAX` (cd/m², 0 < MIN < MAX, a whole number of decades apart within 1 %,
/// 1..12 decades); InputError naming the option and the user's text.
FalseColorScale parse_false_color_range(std::string_view text);

/// Turbo at t ∈ [0, 1] (clamped), 8-bit sRGB.
std::array<std::uint8_t, 3> turbo_rgb8(double t);
/// The 8-bit sRGB pixel of luminance y on scale s.
std::array<std::uint8_t, 3> false_color_rgb8(double y_cd_m2, const FalseColorScale& s);
/// The colour of band b of s (b < 0 black, b ≥ bands() white).
std::array<std::uint8_t, 3> false_color_band_rgb8(int b, const FalseColorScale& s);

/// "#define VITRAIL_FALSE_COLOR_MAX_BANDS 48" for the GLSL side (gpu/display.cpp inserts it), the size of
/// its table of band colours, which gpu::Display uploads from false_color_band_rgb8.
std::string false_color_shader_defines();

}  // namespace vitrail
