#include "core/mesh.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <GeographicLib/Math.hpp>
#include <glm/geometric.hpp>
#include <tiny_obj_loader.h>

#include "core/csv.h"
#include "core/error.h"
#include "core/text.h"

namespace vitrail {

glm::dvec3 MeshTransform::apply(glm::dvec3 p) const {
  p *= scale;
  if (y_up) p = {p.x, -p.z, p.y};
  double s, c;
  GeographicLib::Math::sincosd(rotation_deg, s, c);
  // Clockwise (compass) rotation by r: +y → (sin r, cos r), +x → (cos r, −sin r).
  p = {p.x * c + p.y * s, -p.x * s + p.y * c, p.z};
  return p + offset;
}

namespace {

constexpr std::size_t kMaxObjLineBytes = std::size_t{1} << 20;  // 1 MiB: a mesh linked to /dev/zero stops here

// tinyobjloader reports neither line numbers nor out-of-range indices reliably, so a first pass
// checks the statements it will read and names the line of the first bad one.
void check_obj_lines(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw InputError(file.string() + ": the mesh is not a regular file (a directory or a device)");
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot open the mesh file");
  std::string line;
  std::size_t line_no = 0, vertices = 0;
  while (read_bounded_line(in, line, kMaxObjLineBytes, file.string(), line_no + 1)) {
    ++line_no;
    const auto where = [&] { return file.string() + ":" + std::to_string(line_no) + ": "; };
    std::istringstream tokens(line);
    std::string keyword;
    if (!(tokens >> keyword) || keyword[0] == '#') continue;
    if (keyword == "v") {
      int n = 0;
      std::string t;
      while (tokens >> t) {
        const auto v = parse_double(t);
        if (!v) throw InputError(where() + "vertex coordinate '" + clip_for_message(t) + "' is not a number");
        // tinyobjloader reads single precision: beyond ±1e9 the mesh is not a building (and past
        // 3.4e38 the value would become inf).
        if (std::abs(*v) > 1e9) throw InputError(where() + "vertex coordinate '" + clip_for_message(t) + "' is beyond the limit of ±1e9");
        ++n;
      }
      if (n != 3 && n != 4 && n != 6 && n != 7) throw InputError(where() + "a vertex needs x y z (got " + std::to_string(n) + " numbers)");
      ++vertices;
    } else if (keyword == "f") {
      int n = 0;
      std::string t;
      while (tokens >> t) {
        const auto index = parse_int(t.substr(0, t.find('/')));
        if (!index || *index == 0) throw InputError(where() + "face vertex '" + t + "' is not a vertex index");
        const long long resolved = *index > 0 ? *index : static_cast<long long>(vertices) + *index + 1;
        if (resolved < 1 || resolved > static_cast<long long>(vertices))
          throw InputError(where() + "face references vertex " + std::to_string(*index) + ", but " +
                           std::to_string(vertices) + " are defined so far");
        ++n;
      }
      if (n < 3) throw InputError(where() + "a face needs at least 3 vertices (got " + std::to_string(n) + ")");
    } else if (keyword != "vt" && keyword != "vn" && keyword != "vp" && keyword != "l" && keyword != "p" &&
               keyword != "o" && keyword != "g" && keyword != "s" && keyword != "usemtl" && keyword != "mtllib") {
      throw InputError(where() + "unknown OBJ statement '" + clip_for_message(keyword) + "'");
    }
  }
  if (vertices == 0) throw InputError(file.string() + ": the mesh has no vertices");
}

}  // namespace

Mesh load_obj(const std::filesystem::path& file, const MeshTransform& transform) {
  if (!std::filesystem::exists(file)) throw InputError("mesh file '" + file.string() + "' not found");
  check_obj_lines(file);
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.mtl_search_path = file.parent_path().string();
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(file.string(), config))
    throw InputError(file.string() + ": " + std::string(trim(reader.Error())));
  const tinyobj::attrib_t& attrib = reader.GetAttrib();
  Mesh mesh;
  mesh.file = file;
  mesh.vertices.reserve(attrib.vertices.size() / 3);
  for (std::size_t i = 0; i + 2 < attrib.vertices.size(); i += 3) {
    const glm::dvec3 p = transform.apply({attrib.vertices[i], attrib.vertices[i + 1], attrib.vertices[i + 2]});
    mesh.vertices.emplace_back(p);
  }
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    const auto named = std::find(mesh.object_names.begin(), mesh.object_names.end(), shape.name);
    const auto object = static_cast<std::uint32_t>(named - mesh.object_names.begin());
    if (named == mesh.object_names.end()) mesh.object_names.push_back(shape.name);
    const auto& idx = shape.mesh.indices;
    for (std::size_t i = 0; i + 2 < idx.size(); i += 3) {
      const auto a = static_cast<std::uint32_t>(idx[i].vertex_index), b = static_cast<std::uint32_t>(idx[i + 1].vertex_index),
                 c = static_cast<std::uint32_t>(idx[i + 2].vertex_index);
      VITRAIL_CHECK(a < mesh.vertices.size() && b < mesh.vertices.size() && c < mesh.vertices.size());
      const glm::dvec3 pa = mesh.vertices[a], pb = mesh.vertices[b], pc = mesh.vertices[c];
      // Zero-area triangles (repeated or collinear vertices) can only produce spurious hits.
      if (glm::length(glm::cross(pb - pa, pc - pa)) <= 1e-12 * std::max(1.0, glm::length(pb - pa) * glm::length(pc - pa))) {
        ++mesh.degenerate_dropped;
        continue;
      }
      mesh.triangles.insert(mesh.triangles.end(), {a, b, c});
      mesh.triangle_object.push_back(object);
    }
  }
  return mesh;
}

}  // namespace vitrail
