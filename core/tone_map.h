#pragma once
// The display transform: scene-referred linear sRGB in cd/m² → display sRGB, the one rule behind every
// PNG, MP4 frame and the GUI's viewport (gpu/shaders/display.frag is the same in GLSL, its constants
// from tone_map_shader_defines()). Exposure (EV100, metering) is core/exposure.h; docs/rendering.md
// "Display" has the reasoning and the measurements.
//
// Per pixel, with c the colour on the photometric scale of app/image_io (RGB (1, 1, 1) is 1 cd/m² of
// D65 white, Y = 0.2126 R + 0.7152 G + 0.0722 B in cd/m²) and L_max the exposure's saturation luminance:
//   1. c ← c / L_max. Non-finite channels: NaN and −inf → 0, +inf → 1e30.
//   2. Y ≤ 0 (no light) → black. A negative channel (a saturated glass outside the sRGB gamut) is
//      desaturated toward the grey of the same luminance, c ← Y + t (c − Y) with the largest t ∈ (0, 1]
//      that leaves every channel ≥ 0: luminance and the dominant wavelength stay, nothing is clipped.
//   3. m = max(R, G, B); the colour is scaled by f(m)/m, f the curve below ("maxRGB" tone mapping: the
//      ratios R:G:B, so the chromaticity, stay exactly; the largest channel becomes f(m) ≤ 1, so nothing
//      leaves the display's gamut at the top and no channel is clipped on its own).
//   4. IEC 61966-2-1 sRGB encoding per channel, 8 bits: round(255 · srgb_encode(v)).
//
// The curve (Reinhard, Stark, Shirley & Ferwerda 2002, "Photographic Tone Reproduction for Digital
// Images", ACM TOG 21(3), eq. 4, "extended" Reinhard with a white point), on x = m / L_max:
//   f(x) = x (1 + x / W²) / (1 + x)  for 0 ≤ x ≤ W,   f(x) = 1 above,   W = kToneWhite = 16.
// f(0) = 0, f'(0) = 1 (no toe: shadows stay linear), f(1) = 0.502 (the saturation luminance of a
// linear display shows at sRGB 188), f(W) = 1, f' > 0 on [0, W] (strictly increasing). In 8 bits a
// neutral reaches code 1 at x = 1.52e-4 and code 255 at x = 15.4: every luminance from 1.5e-4 · L_max to
// 15 · L_max has its own code range, 5.0 decades (f(10) shows at 249). 4 stops of highlights above
// L_max keep their gradation where a linear display clips.
#include <array>
#include <cstdint>
#include <string>

#include "core/spectrum.h"

namespace vitrail {

/// W of the curve: x = m / L_max at which the display reaches 1 (4 stops above L_max).
inline constexpr double kToneWhite = 16.0;
/// Luminance of linear sRGB, the Y row of IEC 61966-2-1's RGB → XYZ matrix (linear_srgb_to_xyz).
inline constexpr std::array<double, 3> kLuma = {0.2126, 0.7152, 0.0722};

/// f(x) above; x < 0 or NaN gives 0.
double tone_curve(double x);
/// The x with f(x) = y for y ∈ [0, 1] (0 below, W at 1): x = (W²/2)(√((1 − y)² + 4y/W²) − (1 − y)).
double tone_curve_inverse(double y);

/// Steps 1-3: display-linear RGB in [0, 1] of a photometric colour (cd/m² scale) at saturation
/// luminance l_max (cd/m², > 0).
Rgb tone_map(const Rgb& photometric, double l_max);
/// Steps 1-4: the 8-bit sRGB pixel.
std::array<std::uint8_t, 3> display_rgb8(const Rgb& photometric, double l_max);

/// "#define VITRAIL_TONE_WHITE …" and "#define VITRAIL_LUMA vec3(…)", one line each, for the GLSL
/// side (gpu/display.cpp inserts them after #version), printed to round-trip in float.
std::string tone_map_shader_defines();

}  // namespace vitrail
