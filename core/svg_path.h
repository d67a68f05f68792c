#pragma once
// The geometry grammars of SVG that a window design needs: transform lists (matrix, translate, scale,
// rotate, skewX, skewY), path data (M L H V C S Q T A Z, absolute and relative) and the flattening of
// curves and arcs into polylines with a bounded chord error. Used by core/svg_design.h; the XML and the
// polygon operations live there.
//
// Errors are SvgSyntaxError with the byte offset into the attribute value, so that the caller can name
// file:line:column.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <glm/common.hpp>
#include <glm/vec2.hpp>

namespace vitrail::svg {

class SvgSyntaxError : public std::runtime_error {
public:
  SvgSyntaxError(std::size_t offset, const std::string& message) : std::runtime_error(message), offset(offset) {}
  std::size_t offset;  ///< into the attribute value
};

/// The SVG affine map [a c e; b d f; 0 0 1]: (x, y) → (a x + c y + e, b x + d y + f).
struct Affine {
  double a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;
  glm::dvec2 apply(glm::dvec2 p) const { return {a * p.x + c * p.y + e, b * p.x + d * p.y + f}; }
  /// This map after `inner`: (this ∘ inner)(p) = this(inner(p)).
  Affine operator*(const Affine& inner) const;
  double det() const { return a * d - b * c; }
  /// The largest singular value: how much the map can stretch a length.
  double max_scale() const;
};

/// A transform attribute ("translate(10 20) rotate(45, 5, 5)"); an empty list is the identity.
Affine parse_transform(std::string_view text);

/// Numbers separated by blanks and/or commas (the `points` of polygon and polyline).
std::vector<double> parse_number_list(std::string_view text);

/// One flattened subpath: the points in the output frame (after the transform), and whether it ended
/// with Z (or returned to its start, within 1e-9 of the extent).
struct Subpath {
  std::vector<glm::dvec2> points;
  bool closed = false;
  std::size_t offset = 0;  ///< of its moveto in the path data
};

/// Flattens path data under `ctm`: every curve and arc becomes a polyline whose chord error is at most
/// `tolerance` in the output frame (cubic and quadratic Béziers by the second-derivative bound
/// |B − chord| ≤ max|B''| / (8 n²) with uniform steps; arcs by the sagitta r (1 − cos(Δθ/2))), at most
/// kMaxSegmentsPerCurve segments each. Throws SvgSyntaxError.
std::vector<Subpath> flatten_path(std::string_view d, const Affine& ctm, double tolerance);

inline constexpr int kMaxSegmentsPerCurve = 4096;

}  // namespace vitrail::svg
