#pragma once
// A paint drawing in SVG → a window's paint layer (core/paint.h; docs/scenes.md "Paint layers"): the
// grisaille trace lines and matting and the silver stain drawn as vector shapes, rasterised to texels.
//
// Placement is a design SVG's (core/svg_design.h): the drawing is the window seen from inside, its x axis
// to the viewer's right (−u), its y axis down (−v), and its viewBox is stretched over the layer's extent
// lo..hi (the extent a PNG layer gets: an svg window's placed viewBox, else the bounding box of its
// panes), so the viewBox's top-left corner is (u, v) = (hi.x, hi.y), texel (0, 0). A drawing with the
// design's viewBox lines up with the design.
//
// What paints: filled path, rect, circle, ellipse, polygon and polyline (fill-rule honoured), and the
// stroke of every shape (line too): a trace line, outlined with Clipper's offset at the stroke width
// (scaled by the transform's geometric-mean stretch) with its stroke-linecap (butt, round, square),
// stroke-linejoin (miter with stroke-miterlimit, round; bevel as Clipper's square) and arcs flattened to 1/32
// of a texel. Colours follow the PNG convention (paint_of_colour: grey y is coverage 1 − y, yellow
// is stain); fill-opacity, stroke-opacity and opacity (an ancestor's multiplies, without group
// compositing) multiply both. Shapes paint in document order, fill before stroke, each over what is
// below (source-over of c and s with the texel's area coverage times the opacity).
//
// Rasterisation: exact-area coverage per texel (the signed-area accumulation of font rasterisers) of each
// shape's region, which Clipper has resolved by fill-rule and clipped to the layer (integers of 1/256
// texel). Texels are square-ish, about `texel_m` on a side (ceil of the extent over it per axis); where
// that would exceed kMaxPaintTexels the texels are coarsened uniformly until it fits.
//
// Errors are InputErrors "FILE:LINE:COLUMN: why" (XML, a missing viewBox, attributes, path data, colours,
// and what is not painted: <text>, <image>, <use>, clip-path, mask, gradients).
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>

#include "core/paint.h"
#include "core/svg_path.h"

namespace vitrail {

/// One painted region of the drawing: a shape's fill or its stroke.
struct SvgPaintItem {
  /// The flattened outline in the layer's frame: metres from the viewBox's top-left corner, x to the
  /// viewer's right (−u), y down (−v).
  std::vector<svg::Subpath> subpaths;
  bool stroke = false;
  bool evenodd = false;         ///< fill-rule of a fill
  double half_width_m = 0;      ///< of a stroke
  enum class Cap { butt, round, square } cap = Cap::butt;
  enum class Join { miter, round, bevel } join = Join::miter;
  double miter_limit = 4;       ///< stroke-miterlimit, stroke widths
  PaintSample paint;            ///< the colour's c and s (opaque)
  double opacity = 1;           ///< fill- or stroke-opacity times the opacities above it
};

struct SvgPaintDrawing {
  std::filesystem::path file;
  glm::dvec2 lo{0}, hi{0};  ///< the layer's (u, v) extent, metres
  int width = 0, height = 0;  ///< texels
  double texel_m = 0;         ///< the texel size asked for, coarsened where the cap required
  bool coarsened = false;     ///< texel_m is larger than asked (kMaxPaintTexels)
  std::vector<SvgPaintItem> items;  ///< in painting order
};

/// Reads a paint drawing from SVG text; `source` names it in errors. lo < hi; texel_m > 0. Throws
/// InputError.
SvgPaintDrawing parse_svg_paint(std::string_view text, const std::string& source, glm::dvec2 lo, glm::dvec2 hi, double texel_m);
/// Reads a paint drawing file. `where` prefixes the error for a missing or unreadable file (the scene's
/// file, line and field); errors inside the SVG name the SVG's file:line:column. Throws InputError.
SvgPaintDrawing load_svg_paint(const std::filesystem::path& file, glm::dvec2 lo, glm::dvec2 hi, double texel_m,
                               const std::string& where);

/// "SVG drawing, N fills and M strokes on W x H texels of T mm" (and "coarsened to fit" where it was).
std::string svg_paint_summary(const SvgPaintDrawing& drawing);

/// The drawing's texels (row 0 the top, column 0 at u = hi.x) as a paint layer with its pyramid.
PaintLayer rasterise_svg_paint(const SvgPaintDrawing& drawing);

}  // namespace vitrail
