#pragma once
// The geometry both renderers share: the interior camera, the windows' panes as triangles, the lead cames
// as strips with round joints, and the dark enclosure. docs/rendering.md states the rules.
//
// Surfaces. Every pixel shows one surface: a pane (its index into Scene::panes, ≥ 0), a came
// (kCameSurface) or the enclosure (kEnclosureSurface). A point q of a window's plane, in window-local
// (u, v) metres, is came when its distance to the border of any of the window's panes is below half the
// came width (the union of capsules around the pane edges: a rectangle along each edge plus a disk at
// each vertex), else the pane whose polygon contains it, else not part of the window. Cames lie in the
// glass plane; on the GPU they are drawn after the panes with a polygon offset toward the eye, so they win
// where they overlap glass without any parallax (docs/rendering.md "Depth rules").
//
// Windows are seen from the interior only: a window is drawn where the view ray crosses its plane going
// outward (ray · n > 0). Every triangle here is wound counter-clockwise as seen from the interior side
// (OpenGL front faces with glFrontFace(GL_CCW) and back-face culling), the enclosure's as seen from
// inside it.
#include <cstdint>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "core/pane_lighting.h"
#include "core/scene.h"

namespace vitrail {

inline constexpr std::int32_t kEnclosureSurface = -1;  ///< the dark interior (and no surface at all)
inline constexpr std::int32_t kCameSurface = -2;       ///< lead came

/// One vertex of the shared geometry: 36 bytes, attributes 0-3 of glass.vert.
struct RenderVertex {
  float position[3];    ///< world ENU metres                                     (location 0, offset 0)
  float uv[2];          ///< window-local (u, v) metres (0 on the enclosure)       (location 1, offset 12)
  float cap[3];         ///< came joints: centre (u, v) and radius, metres; radius 0 on came strips
                        ///< (the fragment is discarded at distance ≥ radius). Pane triangles (each with
                        ///< its own three vertices): vertex k's altitude over the opposite edge in
                        ///< component k, 0 in the others, so that interpolated it is the distance to the
                        ///< triangle's edges                                       (location 2, offset 20)
  std::int32_t surface; ///< pane index, kCameSurface or kEnclosureSurface         (location 3, offset 32, integer)
};
static_assert(sizeof(RenderVertex) == 36);

struct WindowGeometry {
  std::vector<RenderVertex> vertices;
  std::vector<std::uint32_t> pane_indices;       ///< triangles of the glass (ear clipping: concave panes too)
  std::vector<std::uint32_t> came_indices;       ///< came rectangles and joint squares (two triangles each)
  std::vector<std::uint32_t> enclosure_indices;  ///< the box's 12 triangles
  glm::dvec3 box_min{0}, box_max{0};             ///< the enclosure
};

/// The enclosure is the axis-aligned box around the camera position and every pane and came vertex
/// (and the interior mesh, when the scene has one: the renderers then draw the interior instead),
/// grown by `margin_m` on every side: it is behind every window seen from the camera, so it only fills
/// the rest of the view with black (id kEnclosureSurface), exactly as the cleared framebuffer would.
WindowGeometry build_window_geometry(const Scene& scene, double margin_m = 1.0);

/// A pinhole camera from Scene::Camera: vertical field of view, aspect = width / height, world up = +z
/// (+y, north, when looking straight up or down). Pixel (i, j) is column i from the left and row j from
/// the TOP of the image; its centre is (i + 0.5, j + 0.5), at
///   x_ndc = 2 (i + 0.5)/W − 1,   y_ndc = 1 − 2 (j + 0.5)/H,
///   ray ∝ forward + tan(fov/2) (aspect · x_ndc · right + y_ndc · up).
/// view_projection() is the matching OpenGL clip transform (glm::lookAt × glm::perspective, NDC z in
/// [−1, 1]); GL's window row y_gl = H − 1 − j, so the GPU flips rows on readback.
struct CameraModel {
  glm::dvec3 position{0}, forward{0, 1, 0}, right{1, 0, 0}, up{0, 0, 1};  ///< orthonormal
  double fov_deg = 60;
  int width = 1, height = 1;
  double near_m = 0.05, far_m = 1000;  ///< clip planes (view depth along `forward`), metres

  /// InputError for a zero-length view direction, fov outside (0, 180) or a size < 1.
  static CameraModel from(const Camera& camera, int width, int height, double near_m = 0.05, double far_m = 1000);
  double aspect() const { return static_cast<double>(width) / height; }
  /// Unit direction through the image point (x, y) in pixel units (x right, y down from the top-left corner).
  glm::dvec3 ray_at(double x, double y) const;
  /// Unit direction through the centre of pixel (i, j).
  glm::dvec3 ray(int i, int j) const { return ray_at(i + 0.5, j + 0.5); }
  glm::dmat4 view_projection_d() const;
  glm::mat4 view_projection() const;  ///< the float matrix of the shader uniform
  /// The image point (x, y) in pixel units of a world point (same convention as ray_at), by the double matrix.
  glm::dvec2 project(glm::dvec3 world) const;
};

/// The per-pixel steps of the camera's unnormalised ray r(x, y) = forward + x·step_x + y·step_y (pixel
/// units, y down): step_x = 2 tan(fov/2) aspect/W · right, step_y = −2 tan(fov/2)/H · up. The GPU gets
/// them as uniforms.
struct PixelSteps {
  glm::dvec3 x{0}, y{0};
};
PixelSteps pixel_steps(const CameraModel& camera);
/// The window-local (u, v) extent of one pixel step at the point `point` of the plane of `frame`
/// (normal n = u × v), exact for the pinhole: with D = point − eye and λ = D · forward,
///   ∂P/∂x = λ (step_x − (step_x · n)/(D · n) D),   ∂uv/∂x = (∂P/∂x · u, ∂P/∂x · v),   the same for y.
/// glass.frag evaluates the same formula in float (no screen-space derivatives, so the CPU can match).
UvFootprint uv_footprint(const CameraModel& camera, const PixelSteps& steps, const WindowFrame& frame, glm::dvec3 point);

/// A camera whose far plane reaches past the enclosure's farthest corner (the one to hand the GPU).
CameraModel camera_for(const Scene& scene, const WindowGeometry& geometry, int width, int height);
/// The same for another camera (the GUI's orbit): far enough for every corner of the enclosure, also
/// from a position outside it (there the enclosure is culled and the clear colour shows, the same black).
CameraModel camera_for(const Camera& camera, const WindowGeometry& geometry, int width, int height);

}  // namespace vitrail
