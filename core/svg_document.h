#pragma once
// The XML side that the SVG readers share (core/svg_design.h: window designs → panes; core/svg_paint.h:
// paint drawings → a paint layer): where a node or an attribute stands in the text, so that errors name
// FILE:LINE:COLUMN; presentation attributes and style properties; the root's viewBox; an element's
// transform; and the basic shapes (path, rect, circle, ellipse, polygon, polyline, line) as flattened
// subpaths. The grammars of the attribute values are core/svg_path.h.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <pugixml.hpp>

#include "core/svg_path.h"

namespace vitrail::svg {

/// The SVG text and the name errors give it.
struct Source {
  std::string name;
  std::string_view text;

  /// "NAME:LINE:COLUMN" of a byte offset (1-based line and column).
  std::string where(std::size_t offset) const;
  /// Throws InputError "NAME:LINE:COLUMN: message".
  [[noreturn]] void fail(std::size_t offset, const std::string& message) const;
  std::size_t element_offset(const pugi::xml_node& n) const;
  /// Where the value of attribute `name` of the element starting at `element` begins (the element's
  /// start when it cannot be found, e.g. after entity expansion).
  std::size_t attribute_offset(std::size_t element, std::string_view name) const;
};

/// A property value and where it is written.
struct Prop {
  std::string value;
  std::size_t offset = 0;
};

/// Presentation attribute or style property `name` of an element (style wins, as in CSS).
std::optional<Prop> property(const Source& src, const pugi::xml_node& n, std::string_view name);

/// The element's name without its namespace prefix ("svg:rect" → "rect").
std::string_view local_name(const pugi::xml_node& n);

/// Parses the document into `doc` and returns its root <svg> element. Throws InputError (the XML's
/// error, or a root that is not <svg>).
pugi::xml_node load_document(pugi::xml_document& doc, const Source& src);

/// A number attribute in user units ("12" or "12px"); `fallback` when absent. Throws InputError.
double number_attr(const Source& src, const pugi::xml_node& n, const char* name, double fallback, bool non_negative);

/// A fill-rule property: whether it is evenodd (`inherited` for "inherit"). Throws InputError for
/// anything but nonzero, evenodd and inherit.
bool fill_rule_evenodd(const Source& src, const Prop& p, bool inherited);

/// A non-negative length property in user units ("2", "2px"), such as stroke-width. Throws InputError.
double user_length(const Source& src, const Prop& p, std::string_view name);

struct ViewBox {
  double x = 0, y = 0, width = 0, height = 0;  ///< user units; width, height > 0
};
/// The root's viewBox; nullopt when it has none. Throws InputError when it is not 4 numbers with a
/// positive width and height.
std::optional<ViewBox> view_box(const Source& src, const pugi::xml_node& root);

/// `parent` after the element's transform attribute (the parent itself when there is none). Throws
/// InputError.
Affine element_transform(const Source& src, const pugi::xml_node& n, const Affine& parent);

/// Whether an element's children are drawn (g, svg, a, switch).
bool is_container(std::string_view name);

/// Calls f(child, its local name) for each element child of `parent` that is displayed (display: none is
/// skipped, with its subtree).
template <class F>
void each_displayed_child(const Source& src, const pugi::xml_node& parent, F&& f) {
  for (const pugi::xml_node& n : parent.children()) {
    if (n.type() != pugi::node_element) continue;
    if (auto d = property(src, n, "display"); d && d->value == "none") continue;
    f(n, local_name(n));
  }
}

/// Whether shape_subpaths() reads an element of this (local) name.
bool is_shape(std::string_view name);

/// The outline of a shape element under `ctm`, flattened with chord error `tolerance` (output frame):
/// path as written (each subpath closed or not), rect (rounded corners too), circle and ellipse closed,
/// polygon closed, polyline and line open. A rect, circle or ellipse of zero size has no subpaths.
/// Throws InputError naming the attribute (path data, points, a number).
std::vector<Subpath> shape_subpaths(const Source& src, const pugi::xml_node& n, std::string_view name, const Affine& ctm,
                                    double tolerance);

}  // namespace vitrail::svg
