#pragma once
// The colours of glass, for designs drawn in SVG and for drawing glass (docs/scenes.md "Windows drawn in
// SVG"): a CSS colour as a designer writes it, the colour each bundled glass transmits under D65, and the
// bundled glass nearest a colour by CIEDE2000.
#include <optional>
#include <string>
#include <string_view>

#include "core/spectrum.h"

namespace vitrail {

/// An sRGB colour (encoded, 0..1 per channel) from CSS text: #rgb, #rrggbb, rgb(r, g, b) in 0..255 or
/// percent, or one of the named colours; nullopt otherwise.
std::optional<Rgb> parse_css_colour(std::string_view text);
/// "#rrggbb", lower case.
std::string css_hex(const Rgb& srgb);

/// CIE Lab (D65 white) of an encoded sRGB colour.
Lab srgb_lab(const Rgb& srgb);

/// CIE Lab (D65 white) of the light a bundled glass transmits at normal incidence under D65.
Lab glass_lab_d65(std::string_view glass_id);
/// The glass's transmitted colour under D65 as encoded sRGB, for drawing it (export, charts).
Rgb glass_srgb_d65(std::string_view glass_id);
struct GlassMatch {
  std::string glass;
  double delta_e = 0;  ///< CIEDE2000 between the fill and the glass's transmitted colour
};
/// The bundled glass nearest `srgb` by CIEDE2000 (ties: the first by id).
GlassMatch nearest_glass(const Rgb& srgb);

}  // namespace vitrail
