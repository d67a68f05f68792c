#pragma once
// Building meshes: Wavefront OBJ through tinyobjloader, converted to ENU metres.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace vitrail {

struct Mesh {
  std::vector<glm::vec3> vertices;       ///< ENU metres (float: Embree's vertex format)
  std::vector<std::uint32_t> triangles;  ///< index triples
  std::size_t degenerate_dropped = 0;    ///< zero-area triangles removed on load
  /// The OBJ's `o` / `g` names in order of first appearance ("" for faces before any), and per kept
  /// triangle the index of its name (the interior's materials are assigned by these names).
  std::vector<std::string> object_names;
  std::vector<std::uint32_t> triangle_object;
  std::filesystem::path file;
  std::size_t triangle_count() const { return triangles.size() / 3; }
};

/// How the OBJ's coordinates map to ENU (docs/scenes.md [building]).
struct MeshTransform {
  double scale = 1.0;        ///< units → metres
  bool y_up = false;         ///< OBJ (x, y, z) → ENU (x, −z, y)
  double rotation_deg = 0;   ///< the mesh's +y axis ends up at this azimuth (clockwise from north)
  glm::dvec3 offset{0};      ///< ENU metres, added last
  glm::dvec3 apply(glm::dvec3 p) const;
};

/// Loads an OBJ (polygons are fan-triangulated by tinyobjloader), drops degenerate triangles.
/// Throws InputError "FILE:LINE: why" (or "FILE: why" when the loader gives no line).
Mesh load_obj(const std::filesystem::path& file, const MeshTransform& transform);

}  // namespace vitrail
