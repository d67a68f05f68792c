#pragma once
// Any window's panes written as an SVG design that parse_svg_design (core/svg_design.h) reads back to the
// same panes: `vitrail window export` (docs/scenes.md "Windows drawn in SVG").
#include <span>
#include <string>

#include "core/polygon.h"

namespace vitrail {

struct ExportPane {
  std::string id;  ///< the pane part of "window/pane"
  std::string glass;
  const Polygon* polygon = nullptr;
};
/// An SVG of the panes (millimetre user units, width/height in mm, data-glass, fills in the glasses'
/// transmitted colours, stroke = came) that parse_svg_design reads back to the same panes, ids and
/// glasses, polygons to 1e-9 m. `title` goes into <title>.
std::string design_svg(std::span<const ExportPane> panes, double came_width_mm, const std::string& title);

}  // namespace vitrail
