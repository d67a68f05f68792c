#include "core/svg_export.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/glass_colour.h"

namespace vitrail {

namespace {

// A number for SVG text: 6 decimals (1 nm in millimetre units), trailing zeros cut.
std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6f", v);
  std::string s = buf;
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  if (s == "-0") s = "0";
  return s;
}

std::string xml_escape(std::string_view s) {
  std::string out;
  for (char ch : s) {
    if (ch == '&') out += "&amp;";
    else if (ch == '<') out += "&lt;";
    else if (ch == '>') out += "&gt;";
    else if (ch == '"') out += "&quot;";
    else out += ch;
  }
  return out;
}

}  // namespace

std::string design_svg(std::span<const ExportPane> panes, double came_width_mm, const std::string& title) {
  double a = 0, b = 0;
  for (const ExportPane& p : panes)
    for (glm::dvec2 q : *p.polygon) a = std::max(a, std::abs(q.x) * 1000), b = std::max(b, std::abs(q.y) * 1000);
  a = std::ceil(a + 1), b = std::ceil(b + 1);  // whole millimetres, a margin of at least 1 mm
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<!-- A vitrail window design: the window seen from inside, 1 user unit = 1 mm, the viewBox centred on the\n"
    << "     window centre. Each path is a pane (id = pane id, data-glass = its glass, fill = the glass's colour\n"
    << "     in daylight, stroke width = came width). Edit it in Inkscape and load it with svg = \"...\". -->\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(2 * a) << "mm\" height=\"" << num(2 * b) << "mm\" viewBox=\""
    << num(-a) << " " << num(-b) << " " << num(2 * a) << " " << num(2 * b) << "\">\n"
    << "  <title>" << xml_escape(title) << "</title>\n"
    << "  <g stroke=\"#1b1b1b\" stroke-width=\"" << num(came_width_mm) << "\" stroke-linejoin=\"round\">\n";
  for (const ExportPane& p : panes) {
    o << "    <path id=\"" << xml_escape(p.id) << "\" data-glass=\"" << xml_escape(p.glass) << "\" fill=\"" << css_hex(glass_srgb_d65(p.glass))
      << "\" d=\"";
    bool first = true;
    for (glm::dvec2 q : *p.polygon) {
      o << (first ? "M" : " L") << num(-q.x * 1000) << " " << num(-q.y * 1000);
      first = false;
    }
    o << " Z\"/>\n";
  }
  o << "  </g>\n</svg>\n";
  return o.str();
}

}  // namespace vitrail
