#pragma once
// The interior, lit by the windows, on the GPU (docs/interior.md): the tessellated interior mesh
// through interior.vert/frag into the renderer's framebuffer, and the two sun maps it is shaded
// from — the interior's opaque geometry and the building outside, each seen from the sun through
// one orthographic projection over the interior's bounds. The maps are redrawn only when the sun
// moves; a camera move redraws nothing but the interior itself.
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <memory>

#include "core/haze.h"
#include "core/interior_geometry.h"
#include "core/pane_lighting.h"
#include "core/scene.h"
#include "gpu/gl.h"

namespace vitrail::gpu {

/// The interior's real-time knobs (measured in docs/accuracy.md and docs/performance.md).
struct InteriorOptions {
  int sun_map_size = 2048;      ///< texels per side of each sun map
  int sun_samples = 4;          ///< directions over the sun's disk for the pane colours (1..16)
  int pcf_taps = 4;             ///< interior shadow taps (1, 4 or 8), each a 2×2 bilinear comparison
  double atlas_cell_m = 0.02;   ///< pane atlas cell
  double max_edge_m = 2.0;       ///< tessellation of the mesh (the sky term is carried per vertex)
  Haze haze;                    ///< light shafts; off (σ_s = 0): no beam map, no shaft pass
  int haze_steps = 24;          ///< ray-march steps per pixel (1..256; docs/accuracy.md "shafts")
  int haze_factor = 1;          ///< the shafts are marched once per haze_factor² pixels (1..4; 1: every pixel),
                                ///< then filtered onto the frame depth-aware (hazeup.frag: 3 × 3 at 1); 2 is
                                ///< 0.67-0.81× the hazy frame's CPU with a coarser grain (docs/interior.md)
  int beam_map_size = 1024;     ///< texels per side of the shafts' beam map
};

class InteriorPass {
public:
  /// Needs a current GL 4.5 context; the scene (with an interior) must outlive the pass. With `aovs`,
  /// the interior programs are their VITRAIL_AOV variants (for a Framebuffer with AOV attachments).
  InteriorPass(const Scene& scene, const InteriorOptions& options = {}, bool aovs = false);
  const InteriorGeometry& geometry() const { return geometry_; }
  const std::vector<InteriorWindow>& windows() const { return windows_; }
  /// Size of a sun-map texel on the ground plane normal to the sun, metres.
  double texel_m() const { return texel_m_; }
  /// Updates the per-frame buffers and, when the sun moved, the sun maps. Leaves the caller's
  /// framebuffer unbound: call before binding it for the frame.
  void prepare(const InteriorLighting& light);
  /// Draws the interior into the bound framebuffer with the camera's clip transform.
  void draw(const glm::mat4& view_projection) const;
  /// With haze on: the light shafts over the whole frame (after everything else is drawn), from the
  /// frame's depth; `view_projection` and `camera` are the frame's.
  void draw_haze(const Framebuffer& frame, const glm::dmat4& view_projection, glm::dvec3 camera);
  /// Another haze for the next frames (the GUI's slider): off draws no shafts, as a pass made without
  /// haze; the shafts' programs and beam map are built the first time it is on. InputError as Haze::validate.
  void set_haze(const Haze& haze);
  const Haze& haze() const { return options_.haze; }

  /// Whether textured glass spreads its pools here (fidelity lobe_spread and a textured pane).
  bool lobe() const { return lobe_; }

private:
  void draw_sun_maps();
  void draw_beam_map(const ColorTarget& target, const Buffer& beams);
  void build_beam_geometry();
  void build_haze();

  const Scene& scene_;
  InteriorOptions options_;
  bool aovs_ = false;
  bool lobe_ = false;  // before the programs: their variant depends on it
  std::vector<InteriorWindow> windows_;
  InteriorGeometry geometry_;
  PaneAtlas atlas_;
  Program program_, sun_down_, sunmap_;
  Buffer vertices_, indices_, building_vertices_, building_indices_;
  Buffer windows_buffer_, sky_factors_, beams_, pane_ranges_, pane_vertices_, atlas_cells_, atlas_candidates_;
  VertexArray vao_, building_vao_;
  DepthMap interior_map_, building_map_;
  std::size_t building_index_count_ = 0;
  glm::dvec3 sun_{0, 0, 0};
  bool sun_up_ = false;
  glm::mat4 sun_clip_{1.0f}, sun_lookup_{1.0f};
  double texel_m_ = 0, depth_m_ = 1;
  glm::vec3 ambient_{0.0f};
  std::vector<glm::vec3> sun_dirs_;
  // The beams the beam maps hold now (and whether haze's is drawn): a frame with the same sun and beams
  // (the camera moved, or the same instant again) keeps them instead of redrawing and re-mipmapping.
  std::vector<glm::vec4> drawn_beams_;
  bool haze_map_drawn_ = false;
  std::vector<GLint> facing_;  // windows whose outward normal faces the sun
  // Textured glass (lobe_spread): its panes leave the sharp path (beams_sharp_) for the lobe beam map,
  // blurred per fragment by the lobe's width at the window's distance (docs/interior.md "Textured glass").
  std::vector<double> pane_sigma2_;  // per pane, the lobe's per-axis variance 1/(n + 3); 0: float glass
  std::vector<double> pane_open_;    // per pane, the share of its area not under the came
  double lobe_sigma_ = 0;            // per axis, the frame's beam-weighted lobe ⊕ the sun's disk (tangent units)
  Buffer beams_sharp_, beams_lobe_;
  std::unique_ptr<DepthMap> lobe_map_;  // the interior seen from the sun, faces turned to the sun only
  std::unique_ptr<ColorTarget> lobe_beam_map_;
  // Light shafts (only with haze on).
  std::unique_ptr<Program> beammap_, haze_, hazeup_;  // haze_ marches into haze_low_, hazeup_ filters it onto the frame
  Buffer pane_vertices_world_;
  VertexArray pane_vao_, empty_vao_;
  std::size_t pane_vertex_count_ = 0;
  std::unique_ptr<ColorTarget> beam_map_, haze_target_, haze_low_;
};

}  // namespace vitrail::gpu
