#include "core/svg_document.h"

#include <algorithm>
#include <cctype>
#include <cstdio>

#include "core/error.h"
#include "core/text.h"

namespace vitrail::svg {

std::string Source::where(std::size_t offset) const {
  offset = std::min(offset, text.size());
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') ++line, col = 1;
    else ++col;
  }
  return name + ":" + std::to_string(line) + ":" + std::to_string(col);
}

void Source::fail(std::size_t offset, const std::string& message) const { throw InputError(where(offset) + ": " + message); }

std::size_t Source::element_offset(const pugi::xml_node& n) const {
  const std::ptrdiff_t o = n.offset_debug();
  return o < 0 ? 0 : static_cast<std::size_t>(o);
}

std::size_t Source::attribute_offset(std::size_t element, std::string_view name) const {
  std::size_t i = element;
  char quote = 0;
  while (i < text.size()) {
    const char ch = text[i];
    if (quote) {
      if (ch == quote) quote = 0;
      ++i;
      continue;
    }
    if (ch == '"' || ch == '\'') {
      quote = ch;
      ++i;
      continue;
    }
    if (ch == '>') break;
    if (text.compare(i, name.size(), name) == 0 && i > 0 && std::isspace(static_cast<unsigned char>(text[i - 1]))) {
      std::size_t j = i + name.size();
      while (j < text.size() && std::isspace(static_cast<unsigned char>(text[j]))) ++j;
      if (j < text.size() && text[j] == '=') {
        ++j;
        while (j < text.size() && std::isspace(static_cast<unsigned char>(text[j]))) ++j;
        if (j < text.size() && (text[j] == '"' || text[j] == '\'')) return j + 1;
      }
    }
    ++i;
  }
  return element;
}

std::optional<Prop> property(const Source& src, const pugi::xml_node& n, std::string_view name) {
  const std::size_t el = src.element_offset(n);
  if (const pugi::xml_attribute style = n.attribute("style")) {
    const std::string_view s = style.value();
    std::size_t i = 0;
    while (i < s.size()) {
      const std::size_t semi = std::min(s.find(';', i), s.size());
      const std::string_view decl = s.substr(i, semi - i);
      const std::size_t colon = decl.find(':');
      if (colon != std::string_view::npos && trim(decl.substr(0, colon)) == name) {
        const std::string_view v = trim(decl.substr(colon + 1));
        const std::size_t lead = decl.substr(colon + 1).find_first_not_of(" \t\r\n");
        return Prop{std::string(v), src.attribute_offset(el, "style") + i + colon + 1 + (lead == std::string_view::npos ? 0 : lead)};
      }
      i = semi + 1;
    }
  }
  if (const pugi::xml_attribute a = n.attribute(std::string(name).c_str())) return Prop{a.value(), src.attribute_offset(el, name)};
  return std::nullopt;
}

std::string_view local_name(const pugi::xml_node& n) {
  std::string_view s = n.name();
  const std::size_t colon = s.rfind(':');
  return colon == std::string_view::npos ? s : s.substr(colon + 1);
}

pugi::xml_node load_document(pugi::xml_document& doc, const Source& src) {
  const pugi::xml_parse_result r = doc.load_buffer(src.text.data(), src.text.size(), pugi::parse_default, pugi::encoding_utf8);
  if (!r) src.fail(static_cast<std::size_t>(std::max<std::ptrdiff_t>(r.offset, 0)), std::string("XML: ") + r.description());
  const pugi::xml_node root = doc.document_element();
  if (local_name(root) != "svg") src.fail(src.element_offset(root), "the root element is <" + clip_for_message(root.name(), 40) + ">, not <svg>");
  return root;
}

double number_attr(const Source& src, const pugi::xml_node& n, const char* name, double fallback, bool non_negative) {
  const pugi::xml_attribute a = n.attribute(name);
  if (!a) return fallback;
  std::string_view v = trim(a.value());
  if (v.size() > 2 && v.substr(v.size() - 2) == "px") v.remove_suffix(2);
  const auto d = parse_double(v);
  const std::size_t at = src.attribute_offset(src.element_offset(n), name);
  if (!d) src.fail(at, std::string(name) + " '" + clip_for_message(a.value(), 40) + "' must be a number (user units)");
  if (non_negative && *d < 0) src.fail(at, std::string(name) + " must not be negative");
  return *d;
}

bool fill_rule_evenodd(const Source& src, const Prop& p, bool inherited) {
  if (p.value != "evenodd" && p.value != "nonzero" && p.value != "inherit")
    src.fail(p.offset, "fill-rule '" + clip_for_message(p.value, 40) + "': expected nonzero or evenodd");
  return p.value == "inherit" ? inherited : p.value == "evenodd";
}

double user_length(const Source& src, const Prop& p, std::string_view name) {
  std::string_view v = trim(p.value);
  if (v.size() > 2 && v.substr(v.size() - 2) == "px") v.remove_suffix(2);
  const auto w = parse_double(v);
  if (!w || *w < 0)
    src.fail(p.offset, std::string(name) + " '" + clip_for_message(p.value, 40) + "' must be a non-negative number (user units)");
  return *w;
}

std::optional<ViewBox> view_box(const Source& src, const pugi::xml_node& root) {
  const pugi::xml_attribute vb = root.attribute("viewBox");
  if (!vb) return std::nullopt;
  const std::size_t at = src.attribute_offset(src.element_offset(root), "viewBox");
  std::vector<double> v;
  try {
    v = parse_number_list(vb.value());
  } catch (const SvgSyntaxError& e) {
    src.fail(at + e.offset, std::string("viewBox: ") + e.what());
  }
  if (v.size() != 4 || !(v[2] > 0) || !(v[3] > 0)) src.fail(at, "viewBox must be 4 numbers: min-x min-y width height (width, height > 0)");
  return ViewBox{v[0], v[1], v[2], v[3]};
}

Affine element_transform(const Source& src, const pugi::xml_node& n, const Affine& parent) {
  const pugi::xml_attribute t = n.attribute("transform");
  if (!t) return parent;
  const std::size_t at = src.attribute_offset(src.element_offset(n), "transform");
  try {
    return parent * parse_transform(t.value());
  } catch (const SvgSyntaxError& e) {
    src.fail(at + e.offset, std::string("transform: ") + e.what());
  }
}

bool is_container(std::string_view name) { return name == "g" || name == "svg" || name == "a" || name == "switch"; }

bool is_shape(std::string_view name) {
  return name == "path" || name == "rect" || name == "circle" || name == "ellipse" || name == "polygon" || name == "polyline" ||
         name == "line";
}

std::vector<Subpath> shape_subpaths(const Source& src, const pugi::xml_node& n, std::string_view name, const Affine& ctm,
                                    double tolerance) {
  const std::size_t el = src.element_offset(n);
  // The basic shapes go through the path grammar as the equivalent path data (SVG 2 §10 defines them so);
  // their errors are the element's.
  const auto flatten = [&](const char* d, std::size_t at, bool precise_offsets) {
    try {
      return flatten_path(d, ctm, tolerance);
    } catch (const SvgSyntaxError& e) {
      src.fail(precise_offsets ? at + e.offset : at, std::string(name == "path" ? "path data: " : "") + e.what());
    }
  };
  char buf[1024];
  if (name == "path") {
    const pugi::xml_attribute d = n.attribute("d");
    if (!d) src.fail(el, "<path> without d");
    return flatten(d.value(), src.attribute_offset(el, "d"), true);
  }
  if (name == "rect") {
    const double x = number_attr(src, n, "x", 0, false), y = number_attr(src, n, "y", 0, false);
    const double w = number_attr(src, n, "width", 0, true), h = number_attr(src, n, "height", 0, true);
    double rx = number_attr(src, n, "rx", -1, false), ry = number_attr(src, n, "ry", -1, false);
    if (rx < 0) rx = ry;
    if (ry < 0) ry = rx;
    rx = std::clamp(rx, 0.0, w / 2), ry = std::clamp(ry, 0.0, h / 2);
    if (w == 0 || h == 0) return {};
    if (rx > 0 && ry > 0)
      std::snprintf(buf, sizeof buf, "M%.17g %.17g H%.17g A%.17g %.17g 0 0 1 %.17g %.17g V%.17g A%.17g %.17g 0 0 1 %.17g %.17g "
                    "H%.17g A%.17g %.17g 0 0 1 %.17g %.17g V%.17g A%.17g %.17g 0 0 1 %.17g %.17g Z",
                    x + rx, y, x + w - rx, rx, ry, x + w, y + ry, y + h - ry, rx, ry, x + w - rx, y + h, x + rx, rx, ry, x,
                    y + h - ry, y + ry, rx, ry, x + rx, y);
    else
      std::snprintf(buf, sizeof buf, "M%.17g %.17g H%.17g V%.17g H%.17g Z", x, y, x + w, y + h, x);
    return flatten(buf, el, false);
  }
  if (name == "circle" || name == "ellipse") {
    const double cx = number_attr(src, n, "cx", 0, false), cy = number_attr(src, n, "cy", 0, false);
    const double rx = name == "circle" ? number_attr(src, n, "r", 0, true) : number_attr(src, n, "rx", 0, true);
    const double ry = name == "circle" ? rx : number_attr(src, n, "ry", 0, true);
    if (rx == 0 || ry == 0) return {};
    std::snprintf(buf, sizeof buf, "M%.17g %.17g A%.17g %.17g 0 0 1 %.17g %.17g A%.17g %.17g 0 0 1 %.17g %.17g Z", cx + rx, cy, rx,
                  ry, cx - rx, cy, rx, ry, cx + rx, cy);
    return flatten(buf, el, false);
  }
  Subpath sp;
  if (name == "line") {
    const double x1 = number_attr(src, n, "x1", 0, false), y1 = number_attr(src, n, "y1", 0, false);
    const double x2 = number_attr(src, n, "x2", 0, false), y2 = number_attr(src, n, "y2", 0, false);
    sp.points = {ctm.apply({x1, y1}), ctm.apply({x2, y2})};
    return {std::move(sp)};
  }
  // polygon, polyline
  const pugi::xml_attribute p = n.attribute("points");
  const std::size_t at = src.attribute_offset(el, "points");
  std::vector<double> v;
  try {
    v = parse_number_list(p.value());
  } catch (const SvgSyntaxError& e) {
    src.fail(at + e.offset, std::string("points: ") + e.what());
  }
  if (v.size() % 2 != 0) src.fail(at, "points must be x,y pairs (has an odd count, " + std::to_string(v.size()) + ")");
  sp.closed = name == "polygon";
  for (std::size_t i = 0; i + 1 < v.size(); i += 2) sp.points.push_back(ctm.apply({v[i], v[i + 1]}));
  return {std::move(sp)};
}

}  // namespace vitrail::svg
