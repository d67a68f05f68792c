#include "core/scene.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <set>

#include <GeographicLib/Math.hpp>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "core/civil_time.h"
#include "core/data_path.h"
#include "core/error.h"
#include "core/glass.h"
#include "core/interior_geometry.h"
#include "core/scene_toml.h"
#include "core/sites.h"
#include "core/spectrum.h"
#include "core/glass_colour.h"
#include "core/svg_design.h"
#include "core/svg_paint.h"
#include "core/text.h"
#include "core/toml_guard.h"
#include "core/windows.h"

namespace vitrail {

using namespace toml_read;

WindowFrame WindowFrame::from(double azimuth_deg, double tilt_deg) {
  WindowFrame f;
  const Enu n = enu_from_az_el(azimuth_deg, 90.0 - tilt_deg);
  f.n = {n.east, n.north, n.up};
  glm::dvec3 up{0, 0, 1};
  glm::dvec3 v = up - glm::dot(up, f.n) * f.n;
  if (glm::length(v) < 1e-9) {  // a skylight: "up" in the window is north projected
    const glm::dvec3 north{0, 1, 0};
    v = north - glm::dot(north, f.n) * f.n;
  }
  f.v = glm::normalize(v);
  f.u = glm::cross(f.v, f.n);
  return f;
}

std::vector<std::string> view_names(const Scene& scene) {
  std::vector<std::string> names = {"default"};
  for (const NamedView& v : scene.views) names.push_back(v.name);
  names.push_back("plan");
  return names;
}

Camera view_camera(const Scene& scene, const std::string& name) {
  if (name.empty() || name == "default") return scene.camera;
  for (const NamedView& v : scene.views)
    if (v.name == name) return v.camera;
  if (name != "plan") {
    const std::vector<std::string> names = view_names(scene);
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
    throw InputError("--view '" + name + "': the scene has the views " + list + did_you_mean(name, names));
  }
  glm::dvec3 lo(1e300), hi(-1e300);
  const auto grow = [&](glm::dvec3 p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  };
  if (scene.interior)
    for (glm::vec3 v : scene.interior->mesh.vertices) grow(glm::dvec3(v));
  else
    for (const Pane& p : scene.panes)
      for (glm::dvec2 q : p.polygon) grow(scene.windows[static_cast<std::size_t>(p.window)].frame.to_world(scene.windows[static_cast<std::size_t>(p.window)].center, q));
  // From 100 extents up, the interior's height changes the scale by (height / distance) < 1 %.
  const double extent = std::max({hi.x - lo.x, hi.y - lo.y, 1.0});
  const double distance = 100 * std::max(extent, hi.z - lo.z);
  const glm::dvec3 centre = (lo + hi) / 2.0;
  Camera c;
  c.position = {centre.x, centre.y, hi.z + distance};
  c.look_at = {centre.x, centre.y, lo.z};
  // Fit the plan in a 16:9 frame with a 4 % margin.
  const double half_height = 0.52 * std::max(hi.y - lo.y, (hi.x - lo.x) * 9.0 / 16.0);
  c.fov_deg = 2 * std::atan(half_height / (distance + hi.z - lo.z)) * 180 / std::numbers::pi;
  c.near_m = 0.9 * distance;
  return c;
}

std::filesystem::path default_scene_path() { return data_dir() / "scenes" / "st-vitus.toml"; }

std::vector<std::string> bundled_scene_ids() {
  std::vector<std::string> ids;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(data_dir() / "scenes", ec))
    if (entry.path().extension() == ".toml" && entry.path().stem().string().front() != '.')
      ids.push_back(entry.path().stem().string());
  std::sort(ids.begin(), ids.end());
  return ids;
}

std::filesystem::path resolve_scene(std::string_view name) {
  if (name.empty()) return default_scene_path();
  const std::filesystem::path as_path{std::string(name)};
  std::error_code ec;
  // A path that exists, or one that cannot be looked at (a symlink loop): load_scene says which.
  if (std::filesystem::exists(as_path, ec) || (ec && ec != std::errc::no_such_file_or_directory)) return as_path;
  const std::vector<std::string> ids = bundled_scene_ids();
  if (std::find(ids.begin(), ids.end(), name) != ids.end()) return data_dir() / "scenes" / (std::string(name) + ".toml");
  std::string known;
  for (const std::string& id : ids) known += (known.empty() ? "" : ", ") + id;
  const bool looks_like_path = name.find('/') != std::string_view::npos || as_path.has_extension();
  const std::string shown = "'" + clip_for_message(name) + "'";
  if (looks_like_path) throw InputError(shown + ": scene file not found");
  throw InputError("scene " + shown + ": no such file and no bundled scene of that id" +
                   did_you_mean(name, ids) + " (bundled: " + known + ")");
}

namespace {

struct Reader {
  std::string file;
  std::filesystem::path dir;

  [[noreturn]] void fail(const toml::source_region& at, const std::string& message) const {
    throw InputError(location(file, at) + ": " + message);
  }
  const toml::source_region& at(const toml::table& t, const char* key) const {
    const toml::node* n = t.get(key);
    return n ? n->source() : t.source();
  }
  // Re-throws an InputError from a lower layer (zones, glasses, generators) at a key's location.
  template <class F>
  auto located(const toml::table& t, const char* key, F&& fn) const {
    try {
      return fn();
    } catch (const InputError& e) {
      fail(at(t, key), e.what());
    }
  }

  SceneSite site(const toml::table& root) const {
    const toml::node* node = root.get("site");
    if (!node) fail(root.source(), "the scene lacks its site: give site = \"st-vitus\" or a [site] table");
    SceneSite s;
    if (node->is_string()) {
      const BundledSite& b = located(root, "site", [&]() -> const BundledSite& { return find_site(node->as_string()->get()); });
      s.name = std::string(b.name);
      s.observer = b.observer();
      s.zone = std::string(b.zone);
      return s;
    }
    const toml::table* t = node->as_table();
    if (!t) fail(node->source(), "'site' must be a bundled site id or a [site] table");
    static const std::vector<std::string> keys = {"name", "latitude", "longitude", "elevation", "timezone", "albedo"};
    check_keys(file, *t, keys, "[site]");
    s.name = string(file, *t, "name").value_or("unnamed site");
    s.observer.latitude_deg = required_number(file, *t, "latitude", "[site]");
    s.observer.longitude_deg = required_number(file, *t, "longitude", "[site]");
    s.observer.elevation_m = number(file, *t, "elevation").value_or(0.0);
    s.zone = required_string(file, *t, "timezone", "[site]");
    if (const auto p = s.observer.problem()) fail(at(*t, p->field.c_str()), p->field + ": " + p->message);
    located(*t, "timezone", [&] { return Zone::parse(s.zone); });
    albedo(*t, s);
    return s;
  }

  // `albedo = 0.2` or `albedo = "ground.csv"` (wavelength,reflectance) in [site].
  void albedo(const toml::table& t, SceneSite& s) const {
    const toml::node* n = t.get("albedo");
    if (!n) return;
    if (n->is_number()) {
      const double r = *n->value<double>();
      if (!(r >= 0 && r <= 1)) fail(n->source(), "albedo " + round_trip(r) + " must be in [0, 1]");
      s.albedo = SampledSpectrum{{300.0, 4000.0}, {r, r}};
      s.albedo_source = round_trip(r);
      return;
    }
    if (!n->is_string()) fail(n->source(), "'albedo' must be a reflectance in [0, 1] or a spectrum CSV path");
    const std::filesystem::path path = dir / n->as_string()->get();
    if (!std::filesystem::exists(path)) fail(n->source(), "albedo spectrum '" + path.string() + "' not found");
    const std::vector<SpectrumTable> tables = located(t, "albedo", [&] { return read_spectrum_csv(path.string(), 1); });
    const SpectrumTable& r = tables.at(0);
    SampledSpectrum a;
    // Held flat from 300 nm to 4000 nm beyond the file's own range (SPCTRAL2's wavelengths).
    if (r.wavelength_nm.front() > 300) a.wavelength_nm.push_back(300), a.value.push_back(r.value.front());
    for (std::size_t i = 0; i < r.value.size(); ++i) {
      if (!(r.value[i] >= 0 && r.value[i] <= 1))
        fail(n->source(), path.string() + ": reflectance " + round_trip(r.value[i]) + " at " + round_trip(r.wavelength_nm[i]) +
                              " nm must be in [0, 1]");
      a.wavelength_nm.push_back(r.wavelength_nm[i]);
      a.value.push_back(r.value[i]);
    }
    if (r.wavelength_nm.back() < 4000) a.wavelength_nm.push_back(4000), a.value.push_back(r.value.back());
    s.albedo = std::move(a);
    s.albedo_source = n->as_string()->get();
  }

  // The mesh of [building] or [interior]: the file and how its coordinates map to ENU.
  Mesh mesh(const toml::table& t, const std::string& context) const {
    const std::string mesh = required_string(file, t, "mesh", context);
    MeshTransform tr;
    const std::string units = string(file, t, "units").value_or("m");
    if (units == "m") tr.scale = 1;
    else if (units == "cm") tr.scale = 0.01;
    else if (units == "mm") tr.scale = 0.001;
    else if (units == "ft") tr.scale = 0.3048;
    else fail(at(t, "units"), "units '" + units + "': expected m, cm, mm or ft");
    const std::string up = string(file, t, "up").value_or("z");
    if (up != "z" && up != "y") fail(at(t, "up"), "up '" + up + "': expected z or y");
    tr.y_up = up == "y";
    tr.rotation_deg = number(file, t, "rotation").value_or(0.0);
    if (const auto o = numbers(file, t, "offset", 3)) tr.offset = {(*o)[0], (*o)[1], (*o)[2]};
    const std::filesystem::path path = dir / mesh;
    if (!std::filesystem::exists(path)) fail(at(t, "mesh"), "mesh file '" + path.string() + "' not found");
    return load_obj(path, tr);
  }

  Mesh building(const toml::table& t) const {
    static const std::vector<std::string> keys = {"mesh", "units", "up", "rotation", "offset"};
    check_keys(file, t, keys, "[building]");
    return mesh(t, "[building]");
  }

  Interior interior(const toml::table& t) const {
    static const std::vector<std::string> keys = {"mesh", "units", "up", "rotation", "offset", "material"};
    check_keys(file, t, keys, "[interior]");
    Interior in;
    in.mesh = mesh(t, "[interior]");
    if (const toml::node* m = t.get("material")) {
      const toml::array* a = m->as_array();
      if (!a || !a->is_array_of_tables()) fail(m->source(), "'material' must be [[interior.material]] tables");
      for (const toml::node& node : *a) in.materials.push_back(material(*node.as_table(), in));
    }
    in.triangle_material.assign(in.mesh.triangle_count(), -1);
    in.triangle_is_floor.assign(in.mesh.triangle_count(), 0);
    std::vector<int> object_material(in.mesh.object_names.size(), -1);
    for (std::size_t k = 0; k < in.materials.size(); ++k)
      for (const std::string& o : in.materials[k].objects)
        for (std::size_t j = 0; j < in.mesh.object_names.size(); ++j)
          if (in.mesh.object_names[j] == o) object_material[j] = static_cast<int>(k);
    for (std::size_t i = 0; i < in.mesh.triangle_count(); ++i) {
      const std::uint32_t o = in.mesh.triangle_object[i];
      in.triangle_material[i] = object_material[o];
      in.triangle_is_floor[i] = in.mesh.object_names[o] == "floor";
    }
    interior_area(in, in.area_m2, in.mean_reflectance);
    return in;
  }

  InteriorMaterial material(const toml::table& t, const Interior& in) const {
    static const std::vector<std::string> keys = {"name", "objects", "reflectance"};
    check_keys(file, t, keys, "[[interior.material]]");
    InteriorMaterial m;
    m.name = required_string(file, t, "name", "[[interior.material]]");
    const std::string context = "[[interior.material]] '" + m.name + "'";
    const toml::node* objects = t.get("objects");
    if (!objects) fail(t.source(), context + " lacks the required key 'objects'");
    const toml::array* a = objects->as_array();
    if (!a || a->empty()) fail(objects->source(), "'objects' must be a non-empty array of OBJ object names");
    for (const toml::node& e : *a) {
      if (!e.is_string()) fail(e.source(), "'objects' must hold OBJ object names (strings)");
      const std::string name = e.as_string()->get();
      if (std::find(in.mesh.object_names.begin(), in.mesh.object_names.end(), name) == in.mesh.object_names.end())
        fail(e.source(), "object '" + name + "' is not in " + in.mesh.file.filename().string() +
                             did_you_mean(name, in.mesh.object_names));
      for (const InteriorMaterial& other : in.materials)
        for (const std::string& o : other.objects)
          if (o == name) fail(e.source(), "object '" + name + "' already has the material '" + other.name + "'");
      m.objects.push_back(name);
    }
    const toml::node* r = t.get("reflectance");
    if (!r) fail(t.source(), context + " lacks the required key 'reflectance'");
    if (r->is_number()) {
      const double v = *r->value<double>();
      if (!(v >= 0 && v <= 0.95)) fail(r->source(), "reflectance must be in [0, 0.95]");
      m.reflectance = {v, v, v};
      m.source = fixed(v, 3);
    } else if (r->is_string()) {
      const std::filesystem::path path = dir / r->as_string()->get();
      if (!std::filesystem::exists(path)) fail(r->source(), "reflectance spectrum '" + path.string() + "' not found");
      m.reflectance = located(t, "reflectance", [&] { return d65_reflectance(read_spectrum_csv(path.string(), 1).front()); });
      for (double c : m.reflectance)
        if (!(c >= 0 && c <= 0.95)) fail(r->source(), "the spectrum's reflectance must lie in [0, 0.95]");
      m.source = path.string();
    } else {
      fail(r->source(), "'reflectance' must be a number in [0, 0.95] or the path of a spectrum CSV");
    }
    return m;
  }

  NamedView view(const toml::table& t, const std::vector<NamedView>& seen) const {
    static const std::vector<std::string> keys = {"name", "position", "look_at", "fov"};
    check_keys(file, t, keys, "[[view]]");
    NamedView v;
    v.name = required_string(file, t, "name", "[[view]]");
    if (v.name.empty() || v.name == "plan") fail(at(t, "name"), "view name '" + v.name + "' is reserved or empty");
    for (const NamedView& other : seen)
      if (other.name == v.name) fail(at(t, "name"), "duplicate view name '" + v.name + "'");
    v.camera = camera(t, "[[view]] '" + v.name + "'");
    return v;
  }

  std::string glass_name(const toml::table& t, const char* key, const std::string& name) const {
    std::vector<std::string> ids;
    for (const Glass& g : bundled_glasses()) {
      if (g.id == name) return name;
      ids.push_back(g.id);
    }
    fail(at(t, key), "unknown glass '" + name + "'" + did_you_mean(name, ids) + " (vitrail glass --list)");
  }

  void window(const toml::table& t, Scene& scene) const {
    Window w;
    const std::string layout = string(file, t, "layout").value_or("");
    std::vector<std::string> keys = {"name", "center", "facing_azimuth", "tilt", "came_width", "layout", "glasses", "glass", "pane", "paint", "paint_resolution_mm"};
    const std::vector<std::string> layouts = {"lancet", "rose", "grid"};
    if (layout == "lancet") keys.insert(keys.end(), {"width", "height", "arch", "rows", "columns"});
    else if (layout == "rose") keys.insert(keys.end(), {"radius", "petals", "rings", "center_radius"});
    else if (layout == "grid") keys.insert(keys.end(), {"width", "height", "rows", "columns"});
    else if (!layout.empty())
      fail(at(t, "layout"), "unknown layout '" + layout + "'" + did_you_mean(layout, layouts) + ": expected lancet, rose or grid");
    const bool svg = t.contains("svg");
    if (svg) keys.insert(keys.end(), {"svg", "width", "height", "units", "chord_error", "colors"});
    check_keys(file, t, keys, "[[window]]");
    w.name = required_string(file, t, "name", "[[window]]");
    const std::string context = "[[window]] '" + w.name + "'";
    if (w.name.empty() || w.name.find('/') != std::string::npos) fail(at(t, "name"), "window name '" + w.name + "' must be non-empty and without '/'");
    for (const Window& other : scene.windows)
      if (other.name == w.name) fail(at(t, "name"), "duplicate window name '" + w.name + "'");
    const auto c = numbers(file, t, "center", 3);
    if (!c) fail(t.source(), context + " lacks the required key 'center'");
    w.center = {(*c)[0], (*c)[1], (*c)[2]};
    w.facing_azimuth_deg = required_number(file, t, "facing_azimuth", context);
    w.tilt_deg = number(file, t, "tilt").value_or(90.0);
    if (!(w.tilt_deg >= 0 && w.tilt_deg <= 180)) fail(at(t, "tilt"), "tilt must be in [0, 180] degrees");
    w.came_width_mm = number(file, t, "came_width").value_or(8.0);
    if (!(w.came_width_mm >= 0 && w.came_width_mm <= 200)) fail(at(t, "came_width"), "came_width must be in [0, 200] mm");
    w.frame = WindowFrame::from(w.facing_azimuth_deg, w.tilt_deg);
    w.layout = svg ? "svg" : layout.empty() ? "panes" : layout;

    // Panes: from a generator with a palette, or explicit.
    std::vector<std::pair<std::string, Polygon>> outlines;
    std::vector<std::string> glasses;
    const toml::node* pane_node = t.get("pane");
    if (!layout.empty() && pane_node) fail(pane_node->source(), context + ": give either a layout or [[window.pane]]s, not both");
    if (svg) {
      if (!layout.empty()) fail(at(t, "svg"), context + ": give either a layout or an svg design, not both");
      if (pane_node) fail(pane_node->source(), context + ": give either an svg design or [[window.pane]]s, not both");
      svg_window(t, context, w, outlines, glasses);
    } else if (layout.empty()) {
      const toml::array* panes = pane_node ? pane_node->as_array() : nullptr;
      if (!panes || panes->empty()) fail(t.source(), context + " needs a layout or at least one [[window.pane]]");
      std::set<std::string> seen_ids;
      for (const toml::node& pn : *panes) {
        const toml::table* p = pn.as_table();
        if (!p) fail(pn.source(), "[[window.pane]] must be a table");
        static const std::vector<std::string> pane_keys = {"id", "glass", "polygon"};
        check_keys(file, *p, pane_keys, "[[window.pane]]");
        const std::string id = required_string(file, *p, "id", "[[window.pane]] of '" + w.name + "'");
        if (!seen_ids.insert(id).second) fail(at(*p, "id"), "duplicate pane id '" + w.name + "/" + id + "'");  // O(log n), not a scan
        const std::string glass = glass_name(*p, "glass", required_string(file, *p, "glass", "pane '" + w.name + "/" + id + "'"));
        const toml::node* poly = p->get("polygon");
        if (!poly) fail(p->source(), "pane '" + w.name + "/" + id + "' lacks the required key 'polygon'");
        const toml::array* a = poly->as_array();
        if (!a) fail(poly->source(), "'polygon' must be an array of [u, v] points");
        Polygon outline;
        for (const toml::node& v : *a) {
          const toml::array* uv = v.as_array();
          if (!uv || uv->size() != 2 || !(*uv)[0].is_number() || !(*uv)[1].is_number() ||
              !std::isfinite(*(*uv)[0].value<double>()) || !std::isfinite(*(*uv)[1].value<double>()))
            fail(v.source(), "polygon points must be [u, v] pairs of finite numbers (metres)");
          outline.push_back({*(*uv)[0].value<double>(), *(*uv)[1].value<double>()});
        }
        check_polygon(poly->source(), w.name + "/" + id, outline);
        outlines.emplace_back(id, outline);
        glasses.push_back(glass);
      }
    } else {
      std::vector<GeneratedPane> generated = located(t, "layout", [&] {
        const auto count = [&](const char* key, int fallback) {
          const auto v = integer(file, t, key);
          return v ? static_cast<int>(*v) : fallback;
        };
        if (layout == "lancet") {
          LancetLayout l;
          l.width = required_number(file, t, "width", context);
          l.height = required_number(file, t, "height", context);
          const std::string arch = string(file, t, "arch").value_or("pointed");
          if (arch == "pointed") l.arch = ArchShape::pointed;
          else if (arch == "round") l.arch = ArchShape::round;
          else if (arch == "flat") l.arch = ArchShape::flat;
          else fail(at(t, "arch"), "arch '" + arch + "': expected pointed, round or flat");
          l.rows = count("rows", 4);
          l.columns = count("columns", 2);
          return generate_lancet(l);
        }
        if (layout == "rose") {
          RoseLayout r;
          r.radius = required_number(file, t, "radius", context);
          r.petals = count("petals", 12);
          r.rings = count("rings", 2);
          r.center_radius = number(file, t, "center_radius").value_or(r.radius / 4);
          return generate_rose(r);
        }
        GridLayout g;
        g.width = required_number(file, t, "width", context);
        g.height = required_number(file, t, "height", context);
        g.rows = count("rows", 4);
        g.columns = count("columns", 4);
        return generate_grid(g);
      });
      std::vector<std::string> palette;
      if (const toml::node* g = t.get("glasses")) {
        const toml::array* a = g->as_array();
        if (!a || a->empty()) fail(g->source(), "'glasses' must be a non-empty array of glass names");
        for (const toml::node& e : *a) {
          if (!e.is_string()) fail(e.source(), "'glasses' must hold glass names (strings)");
          palette.push_back(glass_name(t, "glasses", e.as_string()->get()));
        }
      } else if (const auto single = string(file, t, "glass")) {
        palette.push_back(glass_name(t, "glass", *single));
      } else {
        fail(t.source(), context + " lacks its glass: give glasses = [...] or glass = \"name\"");
      }
      for (std::size_t i = 0; i < generated.size(); ++i) {
        check_polygon(at(t, "layout"), w.name + "/" + generated[i].id, generated[i].polygon);
        outlines.emplace_back(generated[i].id, std::move(generated[i].polygon));
        glasses.push_back(palette[i % palette.size()]);
      }
    }
    if (t.contains("paint")) paint(t, w, outlines);
    else if (t.contains("paint_resolution_mm")) fail(at(t, "paint_resolution_mm"), "paint_resolution_mm without paint = \"file.svg\"");
    std::set<std::string> ids;
    const int window_index = static_cast<int>(scene.windows.size());
    for (std::size_t i = 0; i < outlines.size(); ++i) {
      const std::string id = w.name + "/" + outlines[i].first;
      if (!ids.insert(id).second) fail(pane_node ? pane_node->source() : t.source(), "duplicate pane id '" + id + "'");
      w.panes.push_back(static_cast<int>(scene.panes.size()));
      scene.panes.push_back({id, glasses[i], std::move(outlines[i].second), window_index});
    }
    scene.windows.push_back(std::move(w));
  }

  // `svg = "design.svg"` (core/svg_design.h): the size from width/height (metres) or units, the
  // fill-colour table [window.colors], the chord error in mm; the design's came width unless the window
  // gives one.
  void svg_window(const toml::table& t, const std::string& context, Window& w,
                  std::vector<std::pair<std::string, Polygon>>& outlines, std::vector<std::string>& glasses) const {
    const std::string svg = required_string(file, t, "svg", context);
    for (const char* key : {"glasses", "glass"})
      if (t.contains(key)) fail(at(t, key), context + ": an svg window takes its glasses from the design (data-glass, [window.colors] or the fill)");
    SvgOptions o;
    o.width_m = number(file, t, "width");
    o.height_m = number(file, t, "height");
    for (const auto& [key, v] : {std::pair{"width", o.width_m}, std::pair{"height", o.height_m}})
      if (v && !(*v > 0 && *v < 1000)) fail(at(t, key), std::string(key) + " must be in (0, 1000) metres");
    if (const auto u = string(file, t, "units")) {
      if (o.width_m || o.height_m) fail(at(t, "units"), context + ": give width/height or units, not both");
      o.unit_m = svg_unit_metres(*u);
      if (!o.unit_m) fail(at(t, "units"), "units '" + clip_for_message(*u) + "': expected mm, cm, m, in, pt, pc or px (one viewBox unit)");
    }
    if (const auto c = number(file, t, "chord_error")) {
      if (!(*c >= 0.01 && *c <= 100)) fail(at(t, "chord_error"), "chord_error must be in [0.01, 100] mm");
      o.chord_error_m = *c / 1000;
    }
    if (const toml::node* c = t.get("colors")) {
      const toml::table* table = c->as_table();
      if (!table) fail(c->source(), "'colors' must be a [window.colors] table of \"#rrggbb\" = \"glass\"");
      for (auto&& [key, node] : *table) {
        if (!parse_css_colour(key.str()))
          fail(key.source(), "colour '" + clip_for_message(key.str()) + "': expected #rgb, #rrggbb, rgb(r, g, b) or a colour name");
        if (!node.is_string()) fail(node.source(), "[window.colors] values must be glass names (strings)");
        o.colors.emplace_back(std::string(key.str()), glass_name(*table, std::string(key.str()).c_str(), node.as_string()->get()));
      }
    }
    const std::filesystem::path path = dir / svg;
    if (!std::filesystem::exists(path)) fail(at(t, "svg"), "svg design '" + path.string() + "' not found");
    SvgDesign d = load_svg_design(path, o);
    if (!t.contains("came_width") && d.came_width_mm) {
      if (!(*d.came_width_mm <= 200)) fail(at(t, "svg"), path.string() + ": its stroke gives cames of " + fixed(*d.came_width_mm, 1) + " mm (at most 200)");
      w.came_width_mm = *d.came_width_mm;
    }
    WindowDesign info{path, d.colours, d.shapes, d.covered, d.slivers, d.holes_split, 0, 0};
    info.width_m = d.width_m;
    info.height_m = d.height_m;
    bool first = true;
    for (DesignPane& p : d.panes) {
      if (p.came_width_mm) {
        info.came_min_mm = first ? *p.came_width_mm : std::min(info.came_min_mm, *p.came_width_mm);
        info.came_max_mm = first ? *p.came_width_mm : std::max(info.came_max_mm, *p.came_width_mm);
        first = false;
      }
      outlines.emplace_back(std::move(p.id), std::move(p.polygon));
      glasses.push_back(std::move(p.glass));
    }
    w.design = std::move(info);
  }

  // `paint = "file.png"` (core/paint.h) or `paint = "file.svg"` (core/svg_paint.h, its texels
  // `paint_resolution_mm` on a side, default 1): stretched over an svg window's placed viewBox, else over
  // the bounding box of the window's panes.
  void paint(const toml::table& t, Window& w, const std::vector<std::pair<std::string, Polygon>>& outlines) const {
    const std::string text = required_string(file, t, "paint", "[[window]] '" + w.name + "'");
    const std::string where = location(file, at(t, "paint")) + ": paint = \"" + clip_for_message(text) + "\":";
    std::string ext = std::filesystem::path(text).extension().string();
    for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    if (ext != ".png" && ext != ".svg")
      throw InputError(where + " a paint layer must be a PNG image (greyscale or RGBA) or an SVG drawing (docs/scenes.md \"Paint layers\")");
    const std::optional<double> resolution_mm = number(file, t, "paint_resolution_mm");
    if (resolution_mm && ext != ".svg") fail(at(t, "paint_resolution_mm"), "paint_resolution_mm applies to an SVG paint layer (a PNG's pixels are its texels)");
    if (resolution_mm && !(*resolution_mm >= 0.1 && *resolution_mm <= 100))
      fail(at(t, "paint_resolution_mm"), "paint_resolution_mm must be in [0.1, 100] mm");
    glm::dvec2 lo{1e300}, hi{-1e300};
    if (w.design && w.design->width_m > 0 && w.design->height_m > 0) {
      lo = {-w.design->width_m / 2, -w.design->height_m / 2};
      hi = -lo;
    } else {
      for (const auto& [id, poly] : outlines)
        for (const glm::dvec2& q : poly) {
          lo = glm::min(lo, q);
          hi = glm::max(hi, q);
        }
    }
    if (!(hi.x > lo.x && hi.y > lo.y)) throw InputError(where + " the window has no extent to paint");
    if (ext == ".png") {
      w.paint = std::make_shared<const PaintSource>(dir / text, lo, hi, where);
    } else {
      // Read (and its errors reported) now; rasterised when a renderer first asks for the layer.
      auto drawing = std::make_shared<const SvgPaintDrawing>(load_svg_paint(dir / text, lo, hi, resolution_mm.value_or(1.0) / 1000, where));
      w.paint = std::make_shared<const PaintSource>(dir / text, [drawing] { return rasterise_svg_paint(*drawing); }, svg_paint_summary(*drawing));
    }
  }

  void check_polygon(const toml::source_region& where, const std::string& id, const Polygon& p) const {
    if (const auto problem = polygon_problem(p)) fail(where, "pane '" + id + "': polygon " + *problem);
  }

  Camera camera(const toml::table& t, const std::string& context = "[camera]") const {
    static const std::vector<std::string> keys = {"position", "look_at", "fov"};
    if (context == "[camera]") check_keys(file, t, keys, context);
    Camera c;
    if (const auto p = numbers(file, t, "position", 3)) c.position = {(*p)[0], (*p)[1], (*p)[2]};
    if (const auto p = numbers(file, t, "look_at", 3)) c.look_at = {(*p)[0], (*p)[1], (*p)[2]};
    c.fov_deg = number(file, t, "fov").value_or(60.0);
    if (!(c.fov_deg > 1 && c.fov_deg < 179)) fail(at(t, "fov"), "fov must be in (1, 179) degrees");
    if (glm::length(c.look_at - c.position) < 1e-9) fail(at(t, "look_at"), "look_at must differ from position");
    return c;
  }

  Fidelity fidelity(const toml::table& t) const {
    static const std::vector<std::string> keys = {"preset", "solar", "spectral", "shadow_samples", "sun_samples",
                                                  "sky", "sky_type", "sky_samples", "texture", "paint", "lobe_spread",
                                                  "masonry", "sky_visibility"};
    check_keys(file, t, keys, "[fidelity]");
    Fidelity f = located(t, "preset", [&] { return Fidelity::preset_named(string(file, t, "preset").value_or("balanced")); });
    if (const auto s = string(file, t, "solar")) f.solar = located(t, "solar", [&] { return parse_solar_algorithm(*s); });
    if (const toml::node* s = t.get("spectral")) {
      if (s->is_string() && s->as_string()->get() == "rgb") f.spectral_samples = 0;
      else if (s->is_integer()) {
        const long long n = s->as_integer()->get();
        // Checked before the cast: 4294967312 would wrap to 16.
        if (n < 4 || n > 81) fail(s->source(), "spectral: " + std::to_string(n) + " samples is outside 4..81 (or \"rgb\")");
        f.spectral_samples = static_cast<int>(n);
      }
      else fail(s->source(), "'spectral' must be \"rgb\" or a sample count 4..81");
    }
    const auto count = [&](const char* key, int& out) {
      if (const auto v = integer(file, t, key)) out = static_cast<int>(*v);
    };
    count("shadow_samples", f.shadow_samples);
    count("sun_samples", f.sun_samples);
    count("sky_type", f.sky_type);
    count("sky_samples", f.sky_samples);
    if (const toml::node* x = t.get("paint")) {  // the windows' painted detail (core/paint.h), on except in draft
      if (!x->is_boolean()) fail(x->source(), "'paint' must be true or false");
      f.paint = x->as_boolean()->get();
    }
    if (const toml::node* x = t.get("lobe_spread")) {  // textured glass spreads the pools (docs/interior.md), on except in draft
      if (!x->is_boolean()) fail(x->source(), "'lobe_spread' must be true or false");
      f.lobe_spread = x->as_boolean()->get();
    }
    if (const toml::node* x = t.get("masonry")) {  // ashlar on the interior's stone (core/masonry.h), on except in draft
      if (!x->is_boolean()) fail(x->source(), "'masonry' must be true or false");
      f.masonry = x->as_boolean()->get();
    }
    if (const toml::node* x = t.get("sky_visibility")) {  // piers and tracery block the interior's sky light, on except in draft
      if (!x->is_boolean()) fail(x->source(), "'sky_visibility' must be true or false");
      f.sky_visibility = x->as_boolean()->get();
    }
    if (const toml::node* x = t.get("texture")) {  // the glasses' texture (GlassTexture), on except in draft
      if (!x->is_boolean()) fail(x->source(), "'texture' must be true or false");
      f.texture = x->as_boolean()->get();
    }
    if (const auto s = string(file, t, "sky")) {
      if (*s == "cie") f.sky = SkyModel::cie;
      else if (*s == "off") f.sky = SkyModel::off;
      else fail(at(t, "sky"), "sky '" + *s + "': expected cie or off");
    }
    located(t, "preset", [&] {
      f.validate();
      return 0;
    });
    return f;
  }
};

}  // namespace

Scene load_scene(const std::filesystem::path& path) {
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  // A symlink loop, a directory or a device (/dev/zero) is bad input named for what it is.
  if (ec && ec != std::errc::no_such_file_or_directory)
    throw InputError(path.string() + ": cannot read the scene file (" + ec.message() + ")");
  if (!std::filesystem::exists(st)) throw InputError(path.string() + ": scene file not found");
  if (std::filesystem::is_directory(st)) throw InputError(path.string() + ": the scene is a directory, not a TOML file");
  if (!std::filesystem::is_regular_file(st)) throw InputError(path.string() + ": the scene is not a regular file (a device or a pipe?)");
  return parse_scene(read_toml_file(path), path);
}

Scene parse_scene(std::string_view text, const std::filesystem::path& path) {
  Reader r{path.string(), path.parent_path()};
  const toml::table root = parse_toml(text, r.file);  // core/toml_guard.h: depth and toml++'s blind spots
  static const std::vector<std::string> keys = {"site", "building", "interior", "window", "camera", "view", "fidelity"};
  check_keys(r.file, root, keys, "the scene");
  Scene scene;
  scene.file = path;
  scene.site = r.site(root);
  if (const toml::node* b = root.get("building")) {
    if (!b->is_table()) r.fail(b->source(), "[building] must be a table");
    scene.building = r.building(*b->as_table());
  }
  const toml::node* windows = root.get("window");
  if (!windows || !windows->is_array_of_tables() || windows->as_array()->empty())
    r.fail(windows ? windows->source() : root.source(), "the scene needs at least one [[window]]");
  for (const toml::node& w : *windows->as_array()) r.window(*w.as_table(), scene);
  if (const toml::node* c = root.get("camera")) {
    if (!c->is_table()) r.fail(c->source(), "[camera] must be a table");
    scene.camera = r.camera(*c->as_table());
  }
  if (const toml::node* v = root.get("view")) {
    if (!v->is_array_of_tables()) r.fail(v->source(), "'view' must be [[view]] tables");
    for (const toml::node& t : *v->as_array()) scene.views.push_back(r.view(*t.as_table(), scene.views));
  }
  if (const toml::node* i = root.get("interior")) {
    if (!i->is_table()) r.fail(i->source(), "[interior] must be a table");
    scene.interior = r.interior(*i->as_table());
  }
  if (const toml::node* f = root.get("fidelity")) {
    if (!f->is_table()) r.fail(f->source(), "[fidelity] must be a table");
    scene.fidelity = r.fidelity(*f->as_table());
  }
  return scene;
}

}  // namespace vitrail
