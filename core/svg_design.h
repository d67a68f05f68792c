#pragma once
// A window design drawn in SVG → named panes of glass (docs/scenes.md, "Windows drawn in SVG").
//
// Every filled path, rect, circle, ellipse, polygon and filled polyline is a piece of glass. The SVG is
// the window seen from inside the building: its x axis runs to the viewer's right, which is −u of the
// window frame, its y axis down (−v); the centre of the viewBox is the window's centre. Group
// transforms apply; curves and arcs are flattened with a bounded chord error; a path's subpaths combine
// by its fill-rule (holes work); a later shape paints over the earlier ones, so each pane is what is
// left visible of its shape. Panes downstream are simple polygons without holes: a visible piece with
// holes is cut (vertical cuts through each hole) into hole-free pieces.
//
// Glass: the shape's (or an ancestor's) data-glass, else the window's colour table (fill colour →
// glass), else the bundled glass whose transmitted colour under D65 is nearest the fill by CIEDE2000.
// Came: the stroke width (scaled by the transform) is the piece's came width.
//
// Pieces: Clipper (libpolyclipping) on integers of 1e-8 m; a shape no later shape overlaps keeps its
// flattened outline exactly. Errors are InputErrors "FILE:LINE:COLUMN: why" (XML, attributes, path data).
#include <cstddef>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/polygon.h"
#include "core/spectrum.h"

namespace vitrail {

struct SvgOptions {
  /// The design's physical size in metres: either or both (both must keep the viewBox's aspect).
  std::optional<double> width_m, height_m;
  /// Metres per viewBox user unit (`units = "mm"`); used when no width/height is given.
  std::optional<double> unit_m;
  /// Largest distance between a curve and its polyline, metres.
  double chord_error_m = 0.001;
  /// Fill colour (as written in the scene: "#1f3fa0", "rgb(31,63,160)", "navy") → glass id.
  std::vector<std::pair<std::string, std::string>> colors;
};

/// Metres per unit of an SVG/CSS length unit ("mm", "cm", "m", "in", "pt", "pc", "px" = 1/96 in);
/// nullopt for anything else.
std::optional<double> svg_unit_metres(std::string_view unit);

struct DesignPane {
  std::string id;     ///< the shape's id attribute, or "p<N>" (N its order among shapes); pieces of one shape "id.1", "id.2", …
  std::string glass;
  Polygon polygon;    ///< (u, v) metres about the window centre
  std::optional<double> came_width_mm;  ///< from the stroke; none when the shape has no stroke
};

/// How one fill colour became a glass.
struct DesignColour {
  std::string fill;    ///< "#rrggbb", or the fill as written when it is not a colour (data-glass only)
  std::string glass;
  std::string source;  ///< "data-glass", "colors" or "nearest"
  double delta_e = 0;  ///< CIEDE2000 fill → glass (0 when the fill is not a colour)
  int panes = 0;
};

struct SvgDesign {
  double width_m = 0, height_m = 0;  ///< the viewBox in metres
  std::vector<DesignPane> panes;     ///< in document order
  std::vector<DesignColour> colours; ///< in order of first use
  /// The median came width over the stroked shapes; none when no shape has a stroke.
  std::optional<double> came_width_mm;
  int shapes = 0;          ///< filled shapes read
  int covered = 0;         ///< shapes wholly painted over by later ones (no pane)
  int slivers = 0;         ///< pieces dropped as thinner than 0.1 mm or smaller than 1 mm²
  int holes_split = 0;     ///< visible pieces with holes cut into hole-free panes
};

/// Reads a design from SVG text; `source` names it in errors. Throws InputError.
SvgDesign parse_svg_design(std::string_view text, const std::string& source, const SvgOptions& options);
/// Reads a design file. Throws InputError.
SvgDesign load_svg_design(const std::filesystem::path& file, const SvgOptions& options);

}  // namespace vitrail
