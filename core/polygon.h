#pragma once
// Simple polygons in a plane: area, validity, containment, distance to the border, triangulation,
// and the stratified sample points used for pane visibility.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

namespace vitrail {

using Polygon = std::vector<glm::dvec2>;

/// Signed area (positive when counter-clockwise).
double signed_area(const Polygon& p);
/// How far a pane outline may reach from its window centre, metres (a bound on the geometry: a
/// 1e300 m polygon would make its area infinite).
inline constexpr double kMaxPolygonExtentM = 1000.0;
/// Why the polygon is not a valid pane outline ("needs at least 3 vertices", "is degenerate (area
/// 1e-9 m²)", "is self-intersecting (edges 1 and 3 cross)", "has a vertex beyond the limit of 1000 m"),
/// or nullopt when it is simple with an area above `min_area`. About linear in the vertex count.
std::optional<std::string> polygon_problem(const Polygon& p, double min_area = 1e-6);
/// Even-odd containment.
bool contains(const Polygon& p, glm::dvec2 q);
/// Distance from q to the nearest edge.
double distance_to_border(const Polygon& p, glm::dvec2 q);
/// Ear-clipping triangulation of a simple polygon (concave allowed): index triples into p, wound
/// counter-clockwise.
std::vector<std::uint32_t> triangulate(const Polygon& p);
/// About `count` multi-jittered points (stratified in 2-D and along each axis) inside the polygon and at least `inset` from its
/// border (the lead came), deterministic for a given seed. Returns at least one point for any valid
/// polygon whose inset region is non-empty (the grid is refined until it has one).
std::vector<glm::dvec2> stratified_points(const Polygon& p, int count, double inset, std::uint64_t seed);
/// The polygon's vertices' centroid of area.
glm::dvec2 centroid(const Polygon& p);

}  // namespace vitrail
