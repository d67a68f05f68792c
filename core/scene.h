#pragma once
// A scene: site, building mesh, windows made of panes, interior camera and fidelity knobs.
// The file format is docs/scenes.md; errors are InputErrors "FILE:LINE:COLUMN: why".
#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "core/daylight.h"
#include "core/fidelity.h"
#include "core/mesh.h"
#include "core/paint.h"
#include "core/polygon.h"
#include "core/solar.h"
#include "core/svg_design.h"

namespace vitrail {

struct Pane {
  std::string id;     ///< "window/pane", stable across runs and outputs
  std::string glass;  ///< a glass library name
  Polygon polygon;    ///< (u, v) metres about the window centre
  int window = 0;     ///< index into Scene::windows
};

/// The window frame of DESIGN.md: n outward, v = up projected onto the plane, u = v × n.
struct WindowFrame {
  glm::dvec3 n{0, -1, 0}, u{1, 0, 0}, v{0, 0, 1};
  /// Builds the frame of a window facing `azimuth_deg` (east of north) with the plane's slope
  /// `tilt_deg` from horizontal (90 = vertical). For a skylight (tilt 0) v is north projected.
  static WindowFrame from(double azimuth_deg, double tilt_deg);
  glm::dvec3 to_world(glm::dvec3 center, glm::dvec2 uv) const { return center + uv.x * u + uv.y * v; }
};

/// What an SVG window's design (core/svg_design.h) held and how its colours became glasses.
struct WindowDesign {
  std::filesystem::path file;
  std::vector<DesignColour> colours;
  int shapes = 0, covered = 0, slivers = 0, holes_split = 0;
  /// Range of the per-shape came widths from the strokes (the renderer draws the window's one width).
  double came_min_mm = 0, came_max_mm = 0;
  /// The placed viewBox, metres (a paint layer covers it).
  double width_m = 0, height_m = 0;
};

struct Window {
  std::string name;
  std::string layout;  ///< "lancet", "rose", "grid", "svg", or "panes" for explicit ones
  glm::dvec3 center{0};
  double facing_azimuth_deg = 180;
  double tilt_deg = 90;
  double came_width_mm = 8;
  WindowFrame frame;
  std::vector<int> panes;  ///< indices into Scene::panes
  std::optional<WindowDesign> design;  ///< svg windows only
  /// The painted detail (`paint = "file.png"` or `"file.svg"`, core/paint.h, core/svg_paint.h), shared by
  /// copies of the scene; none: unpainted.
  std::shared_ptr<const PaintSource> paint;
};

struct Camera {
  glm::dvec3 position{0, 0, 1.7};
  glm::dvec3 look_at{0, 10, 5};
  double fov_deg = 60;  ///< vertical
  double near_m = 0.05;  ///< near clip plane (the plan view's distant camera sets it close to the roof)
  bool operator==(const Camera&) const = default;
};

/// A named viewpoint of the scene (`[[view]]`, chosen with --view NAME). "plan" is built in
/// (orthographic from above, interior_geometry.h) and cannot be redefined.
struct NamedView {
  std::string name;
  Camera camera;
};

/// A diffuse (Lambertian) material of the interior, `[[interior.material]]`.
struct InteriorMaterial {
  std::string name;
  std::vector<std::string> objects;  ///< OBJ `o` / `g` names it covers
  /// Hemispherical reflectance per CIE XYZ channel, each in [0, 0.95]: a number gives a grey (all
  /// three equal); a spectrum CSV gives ρ_c = ∫ D65 ρ c̄ dλ / ∫ D65 c̄ dλ for c̄ = x̄, ȳ, z̄ (the
  /// colour of daylight reflected by it; the per-channel product with the light is an approximation
  /// for light that is not D65-like, docs/interior.md).
  std::array<double, 3> reflectance{0.35, 0.35, 0.35};
  std::string source;  ///< "0.45" or the spectrum file's path
};

/// Objects no material names get this grey reflectance (weathered limestone, docs/interior.md).
inline constexpr double kDefaultInteriorReflectance = 0.35;

/// The inside of the building (`[interior]`): floor, walls with window openings, jambs, tracery,
/// piers, vault, in ENU metres like the building. A scene without one renders windows only.
struct Interior {
  Mesh mesh;
  std::vector<InteriorMaterial> materials;
  /// Per mesh triangle: the index into `materials`, or −1 for the default reflectance.
  std::vector<int> triangle_material;
  /// Per mesh triangle: whether its object is named "floor" (the sensors' plane and the floor AOV).
  std::vector<std::uint8_t> triangle_is_floor;
  /// Total area (m²) and area-weighted reflectance per X, Y, Z channel, computed once on load
  /// (interior_area(), interior_geometry.h): the interreflection estimate needs them every frame.
  double area_m2 = 0;
  std::array<double, 3> mean_reflectance{0, 0, 0};
  std::array<double, 3> reflectance(std::size_t triangle) const {
    const int m = triangle_material[triangle];
    return m < 0 ? std::array<double, 3>{kDefaultInteriorReflectance, kDefaultInteriorReflectance, kDefaultInteriorReflectance}
                 : materials[static_cast<std::size_t>(m)].reflectance;
  }
};

struct SceneSite {
  std::string name;
  Observer observer;
  std::string zone;  ///< IANA name or offset
  /// The ground's reflectance ρ(λ) (`albedo` in [site]: a number, default 0.2, or a spectrum CSV
  /// `wavelength,reflectance`), held flat beyond its ends; the ground plane is z = 0.
  SampledSpectrum albedo{{300.0, 4000.0}, {0.2, 0.2}};
  std::string albedo_source = "0.2";  ///< the number or the CSV path, as written
};

struct Scene {
  std::filesystem::path file;
  SceneSite site;
  std::optional<Mesh> building;  ///< absent: no occluders, no Embree scene
  std::vector<Window> windows;
  std::vector<Pane> panes;
  Camera camera;
  std::vector<NamedView> views;  ///< the scene's `[[view]]`s, in file order
  std::optional<Interior> interior;
  Fidelity fidelity;
};

/// The camera of a named view: "default" (or "") the scene's [camera], a [[view]] by name, or "plan":
/// straight down from far above the interior (or the windows) with a narrow field, so the plan's
/// scale varies by under 1 % over the interior's height (a near-orthographic view; north is up).
/// InputError naming the views there are, with a suggestion.
Camera view_camera(const Scene& scene, const std::string& name);
/// The names view_camera() accepts for this scene.
std::vector<std::string> view_names(const Scene& scene);

/// Loads and validates a scene file (glass names against the bundled library). Throws InputError.
Scene load_scene(const std::filesystem::path& file);
/// load_scene on text already read: `file` names it in messages and anchors its relative paths
/// (meshes, spectra). The fuzz harness (tests/fuzz/fuzz_scene.cpp) enters here.
Scene parse_scene(std::string_view text, const std::filesystem::path& file);
/// The bundled default scene (data/scenes/st-vitus.toml).
std::filesystem::path default_scene_path();
/// The ids of the bundled scenes (data/scenes/*.toml without the extension), sorted.
std::vector<std::string> bundled_scene_ids();
/// What a user names a scene by: "" is the default scene; an existing file is itself; a bare id
/// ("chartres") is the bundled scene of that id. Otherwise an InputError naming the user's text, the
/// bundled ids and the closest one ("did you mean").
std::filesystem::path resolve_scene(std::string_view name);

}  // namespace vitrail
