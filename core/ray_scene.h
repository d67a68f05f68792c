#pragma once
// A triangle mesh in Embree for single rays (the interior reference and the sensors): RAII over the
// device and the committed scene, with the error callback registered as the device is created.
// Occlusion (occlusion.h) keeps its own packet path for the per-pane sun rays.
#include <cstdint>
#include <optional>

#include <glm/vec3.hpp>

#include "core/mesh.h"

namespace vitrail {

class RayScene {
public:
  /// Copies the mesh into Embree (robust, high-quality BVH). Throws std::runtime_error on an Embree error.
  explicit RayScene(const Mesh& mesh);
  ~RayScene();
  RayScene(const RayScene&) = delete;
  RayScene& operator=(const RayScene&) = delete;

  struct Hit {
    double t = 0;                 ///< along the (unit) direction, metres
    std::uint32_t triangle = 0;   ///< index into the mesh's triangles
  };
  /// The first triangle (either side) along origin + t·direction, t in (t_near, t_far). Thread-safe.
  std::optional<Hit> intersect(glm::dvec3 origin, glm::dvec3 direction, double t_near, double t_far) const;
  /// Whether any triangle lies on the ray in (t_near, t_far). Thread-safe.
  bool occluded(glm::dvec3 origin, glm::dvec3 direction, double t_near, double t_far) const;

private:
  struct Impl;
  Impl* impl_;
};

}  // namespace vitrail
