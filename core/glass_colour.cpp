#include "core/glass_colour.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "core/glass.h"
#include "core/text.h"

namespace vitrail {

namespace {

struct NamedColour {
  const char* name;
  unsigned rgb;
};
// The CSS basic colours and the few extended ones a window designer is likely to type.
constexpr NamedColour kNamedColours[] = {
    {"black", 0x000000},  {"silver", 0xc0c0c0}, {"gray", 0x808080},      {"grey", 0x808080},  {"white", 0xffffff},
    {"maroon", 0x800000}, {"red", 0xff0000},    {"purple", 0x800080},    {"fuchsia", 0xff00ff}, {"magenta", 0xff00ff},
    {"green", 0x008000},  {"lime", 0x00ff00},   {"olive", 0x808000},     {"yellow", 0xffff00}, {"navy", 0x000080},
    {"blue", 0x0000ff},   {"teal", 0x008080},   {"aqua", 0x00ffff},      {"cyan", 0x00ffff},  {"orange", 0xffa500},
    {"gold", 0xffd700},   {"crimson", 0xdc143c}, {"darkred", 0x8b0000},  {"darkblue", 0x00008b}, {"royalblue", 0x4169e1},
    {"darkgreen", 0x006400}, {"forestgreen", 0x228b22}, {"indigo", 0x4b0082}, {"violet", 0xee82ee},
    {"brown", 0xa52a2a},  {"goldenrod", 0xdaa520}, {"amber", 0xffbf00},  {"lightgray", 0xd3d3d3}, {"lightgrey", 0xd3d3d3},
};

double srgb_decode(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

struct GlassColour {
  std::string id;
  Lab lab;
  Rgb srgb;
};

// The transmitted colour of every bundled glass under D65 at normal incidence, 1 nm over the observer.
const std::vector<GlassColour>& glass_colours() {
  static const std::vector<GlassColour> table = [] {
    const CieObserver& o = cie1931_observer();
    const SpectrumTable& d65 = cie_d65();
    std::vector<GlassColour> out;
    for (const Glass& g : bundled_glasses()) {
      Xyz t, w;
      for (std::size_t i = 0; i < o.wavelength_nm.size(); ++i) {
        const double nm = o.wavelength_nm[i], e = d65.at(nm);
        const double tau = slab_transmittance(std::exp(-g.optical_depth_at(nm)), normal_reflectance(g.ior_at(nm)));
        t.x += e * tau * o.xbar[i], t.y += e * tau * o.ybar[i], t.z += e * tau * o.zbar[i];
        w.x += e * o.xbar[i], w.y += e * o.ybar[i], w.z += e * o.zbar[i];
      }
      const Xyz tn{t.x / w.y, t.y / w.y, t.z / w.y}, wn{w.x / w.y, 1.0, w.z / w.y};
      const Rgb lin = xyz_to_linear_srgb(tn);
      const auto enc = [](double v) { return srgb_encode(std::clamp(v, 0.0, 1.0)); };
      out.push_back({g.id, xyz_to_lab(tn, wn), {enc(lin.r), enc(lin.g), enc(lin.b)}});
    }
    return out;
  }();
  return table;
}

const GlassColour& glass_colour(std::string_view id) {
  for (const GlassColour& g : glass_colours())
    if (g.id == id) return g;
  find_glass(id);  // throws the InputError listing the glasses
  VITRAIL_CHECK(false);
}

}  // namespace

Lab srgb_lab(const Rgb& srgb) {
  static const Xyz white = linear_srgb_to_xyz({1, 1, 1});
  return xyz_to_lab(linear_srgb_to_xyz({srgb_decode(srgb.r), srgb_decode(srgb.g), srgb_decode(srgb.b)}), white);
}

std::optional<Rgb> parse_css_colour(std::string_view text) {
  text = trim(text);
  const auto hex = [](char ch) -> int {
    if (ch >= '0' && ch <= '9') return ch - '0';
    if (ch >= 'a' && ch <= 'f') return ch - 'a' + 10;
    if (ch >= 'A' && ch <= 'F') return ch - 'A' + 10;
    return -1;
  };
  if (!text.empty() && text[0] == '#') {
    std::array<int, 6> h{};
    if (text.size() != 4 && text.size() != 7) return std::nullopt;
    for (std::size_t i = 1; i < text.size(); ++i)
      if ((h[i - 1] = hex(text[i])) < 0) return std::nullopt;
    if (text.size() == 4) return Rgb{h[0] * 17 / 255.0, h[1] * 17 / 255.0, h[2] * 17 / 255.0};
    return Rgb{(h[0] * 16 + h[1]) / 255.0, (h[2] * 16 + h[3]) / 255.0, (h[4] * 16 + h[5]) / 255.0};
  }
  if (text.size() > 5 && text.substr(0, 4) == "rgb(" && text.back() == ')') {
    std::string_view body = text.substr(4, text.size() - 5);
    std::array<double, 3> c{};
    for (int k = 0; k < 3; ++k) {
      const std::size_t comma = body.find(',');
      if ((k < 2) != (comma != std::string_view::npos)) return std::nullopt;
      std::string_view field = trim(body.substr(0, comma));
      const bool percent = !field.empty() && field.back() == '%';
      if (percent) field.remove_suffix(1);
      const auto v = parse_double(field);
      if (!v) return std::nullopt;
      c[k] = std::clamp(percent ? *v / 100 : *v / 255, 0.0, 1.0);
      body = comma == std::string_view::npos ? std::string_view{} : body.substr(comma + 1);
    }
    return Rgb{c[0], c[1], c[2]};
  }
  std::string lower(text);
  for (char& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  for (const NamedColour& n : kNamedColours)
    if (lower == n.name) return Rgb{((n.rgb >> 16) & 255) / 255.0, ((n.rgb >> 8) & 255) / 255.0, (n.rgb & 255) / 255.0};
  return std::nullopt;
}

std::string css_hex(const Rgb& c) {
  const auto byte = [](double v) { return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255)); };
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b));
  return buf;
}

Lab glass_lab_d65(std::string_view id) { return glass_colour(id).lab; }
Rgb glass_srgb_d65(std::string_view id) { return glass_colour(id).srgb; }

GlassMatch nearest_glass(const Rgb& srgb) {
  const Lab lab = srgb_lab(srgb);
  GlassMatch best{"", 1e300};
  for (const GlassColour& g : glass_colours()) {
    const double d = ciede2000(lab, g.lab);
    if (d < best.delta_e) best = {g.id, d};
  }
  return best;
}

}  // namespace vitrail
