#include "core/window_visibility.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "core/error.h"
#include "core/parallel.h"
#include "core/polygon.h"

namespace vitrail {

double window_visibility(const InteriorReference& reference, glm::dvec3 p, glm::dvec3 n, std::size_t window,
                         double omega) {
  const InteriorWindow& win = reference.windows()[window];
  const double want = std::clamp(std::ceil(omega / kSkyVisibilitySolidAngle), static_cast<double>(kWindowVisibilityMin),
                                 static_cast<double>(kWindowVisibilityMax));
  const glm::dvec2 size = win.hi - win.lo;
  if (!(size.x > 0 && size.y > 0)) return 1.0;
  // nx · ny ≈ want with cells about square on the outline's bounds.
  const int nx = std::clamp(static_cast<int>(std::lround(std::sqrt(want * size.x / size.y))), 1, static_cast<int>(want));
  const int ny = std::max(1, static_cast<int>(std::ceil(want / nx)));
  return reference.visible_share(p, n, win, win.outline, win.lo, win.hi, nx, ny);
}

void apply_window_visibility(const InteriorReference& reference, InteriorGeometry& geometry) {
  if (!reference.scene().fidelity.sky_visibility) return;
  const std::size_t windows = geometry.window_count;
  VITRAIL_CHECK_OP(windows, ==, reference.windows().size());
  VITRAIL_CHECK_OP(geometry.sky_factors.size(), ==, geometry.vertices.size() * windows);
  parallel_for(geometry.vertices.size(), [&](std::size_t i) {
    const InteriorVertex& v = geometry.vertices[i];
    const glm::dvec3 n{v.normal[0], v.normal[1], v.normal[2]};
    // 1 mm off the surface: a vertex at the foot of a wall, or a ray along the face it lies on, must
    // not meet its own or the neighbouring triangle.
    const glm::dvec3 p = glm::dvec3{v.position[0], v.position[1], v.position[2]} + 1e-3 * n;
    for (std::size_t w = 0; w < windows; ++w) {
      float& f = geometry.sky_factors[i * windows + w];
      if (f > 0) f = static_cast<float>(f * window_visibility(reference, p, n, w, f));
    }
  });
}

}  // namespace vitrail
