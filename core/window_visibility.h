#pragma once
// The renderer's sky term with blocking (docs/interior.md "Sky visibility"). The GPU takes each window
// as one area source over its convex outline with Ω⊥ per vertex of the tessellated interior
// (interior_geometry.h); with fidelity sky_visibility each of those factors is multiplied, once per
// scene, by the window's visible fraction from the vertex: piers, walls, the arcade and the stone
// between lancets stop the sky light as they do in the reference (InteriorReference::pane_visibility).
//
// V(p, w) = Σ_j w_j s_j / Σ_j w_j over the centres c_j of an nx × ny grid on the window outline's
// bounds that lie inside the outline, w_j = max(0, cos θ_p) max(0, cos θ_s) / r² (the form-factor
// kernel toward c_j) and s_j = 1 when the segment p → c_j meets nothing of the interior before the
// glass (InteriorReference::sees_glass), else 0; exactly 1 when every centre is seen. A centre on the
// stone between lancets is not seen, which also takes out the outline's share that is not glass.
// The grid has about ⌈Ω⊥ / kSkyVisibilitySolidAngle⌉ cells within [kWindowVisibilityMin,
// kWindowVisibilityMax], its aspect the outline's.
#include <cstddef>

#include <glm/vec3.hpp>

#include "core/interior_geometry.h"
#include "core/interior_light.h"

namespace vitrail {

inline constexpr int kWindowVisibilityMin = 8;
inline constexpr int kWindowVisibilityMax = 32;

/// V(p, w) above for window `window` of reference.windows(), whose Ω⊥ from p is `omega`.
double window_visibility(const InteriorReference& reference, glm::dvec3 p, glm::dvec3 n, std::size_t window,
                         double omega);

/// geometry.sky_factors (built with reference.windows()) times window_visibility() at every vertex
/// with a nonzero factor, in parallel; unchanged without fidelity sky_visibility. What the
/// renderer's InteriorPass uploads.
void apply_window_visibility(const InteriorReference& reference, InteriorGeometry& geometry);

}  // namespace vitrail
