#include "core/svg_design.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <numeric>
#include <set>
#include <sstream>

#include <polyclipping/clipper.hpp>
#include <pugixml.hpp>

#include "core/error.h"
#include "core/glass_colour.h"
#include "core/glass.h"
#include "core/svg_document.h"
#include "core/svg_path.h"
#include "core/text.h"

namespace vitrail {

namespace cl = ClipperLib;

// ---------------------------------------------------------------------------------------------
// Units

std::optional<double> svg_unit_metres(std::string_view unit) {
  if (unit == "mm") return 0.001;
  if (unit == "cm") return 0.01;
  if (unit == "m") return 1.0;
  if (unit == "in") return 0.0254;
  if (unit == "pt") return 0.0254 / 72;
  if (unit == "pc") return 0.0254 / 6;
  if (unit == "px") return 0.0254 / 96;
  return std::nullopt;
}

// ---------------------------------------------------------------------------------------------
// The document

namespace {

constexpr double kClipperScale = 1e8;  // integer units per metre: 10 nm
constexpr double kMaxExtentM = 1e4;    // no window is 10 km wide; beyond this the integers would overflow
constexpr double kSliverWidthM = 1e-4, kSliverAreaM2 = 1e-6;
constexpr double kThinOverlapM = 1.5e-3;

using svg::Prop;
using svg::Source;

struct Style {
  svg::Affine ctm;
  Prop fill{"black", 0};
  bool evenodd = false;
  Prop stroke{"none", 0};
  double stroke_width = 1;  // user units of the element it applies to
  std::optional<Prop> glass;
};

struct Shape {
  std::size_t offset = 0;
  std::string id;
  std::string glass;
  std::size_t colour = 0;  // index into SvgDesign::colours
  std::optional<double> came_mm;
  std::vector<Polygon> rings;  // metres, (u, v)
  bool evenodd = false;
  cl::Paths region;
  cl::IntRect box{0, 0, 0, 0};
  double area = 0;  // of region, integer units²
};

cl::IntPoint to_int(glm::dvec2 p) { return {std::llround(p.x * kClipperScale), std::llround(p.y * kClipperScale)}; }
glm::dvec2 to_metres(const cl::IntPoint& p) { return {p.X / kClipperScale, p.Y / kClipperScale}; }

double paths_area(const cl::Paths& paths) {
  double a = 0;
  for (const cl::Path& p : paths) a += cl::Area(p);
  return a;
}

cl::IntRect bounds(const cl::Paths& paths) {
  cl::IntRect r{0, 0, 0, 0};
  bool first = true;
  for (const cl::Path& p : paths)
    for (const cl::IntPoint& q : p) {
      if (first) r = {q.X, q.Y, q.X, q.Y}, first = false;
      r.left = std::min(r.left, q.X), r.right = std::max(r.right, q.X);
      r.top = std::min(r.top, q.Y), r.bottom = std::max(r.bottom, q.Y);
    }
  return r;
}

bool overlap(const cl::IntRect& a, const cl::IntRect& b) {
  return a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom;
}

// Whether every piece where `region` and `later` overlap is thinner than kThinOverlapM on average
// (2 area / perimeter): the chord mismatch of two flattened curves along a shared border (a generated
// rose's centre against its first ring), hidden under any came. Such shapes keep their outline.
bool thin_overlap(const cl::Paths& region, const cl::Paths& later) {
  cl::Clipper c;
  c.AddPaths(region, cl::ptSubject, true);
  c.AddPaths(later, cl::ptClip, true);
  cl::Paths overlap;
  c.Execute(cl::ctIntersection, overlap, cl::pftNonZero, cl::pftNonZero);
  for (const cl::Path& p : overlap) {
    double perimeter = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const glm::dvec2 e = to_metres(p[(i + 1) % p.size()]) - to_metres(p[i]);
      perimeter += std::sqrt(e.x * e.x + e.y * e.y);
    }
    const double a = std::abs(cl::Area(p)) / (kClipperScale * kClipperScale);
    if (perimeter > 0 && 2 * a / perimeter >= kThinOverlapM) return false;
  }
  return true;
}

class Reader {
public:
  Reader(const Source& src, const SvgOptions& options) : src_(src), options_(options) {
    for (const Glass& g : bundled_glasses()) glass_ids_.push_back(g.id);
    for (const auto& [text, glass] : options.colors)
      if (const auto c = parse_css_colour(text)) colour_table_[css_hex(*c)] = glass;
  }

  SvgDesign read() {
    pugi::xml_document doc;
    const pugi::xml_node root = svg::load_document(doc, src_);
    Style style;
    style.ctm = viewport(root);
    walk(root, style);
    return finish();
  }

private:
  const Source& src_;
  const SvgOptions& options_;
  std::vector<std::string> glass_ids_;
  std::map<std::string, std::string> colour_table_;
  SvgDesign design_;
  std::vector<Shape> shapes_;
  std::map<std::tuple<std::string, std::string, std::string>, std::size_t> colour_index_;
  std::vector<double> strokes_mm_;
  double tolerance_ = 0.001;

  // Parses "120mm" (or "120" = px) into metres; nullopt for an absent or relative (%) length.
  std::optional<double> length_m(const pugi::xml_node& n, const char* name) const {
    const pugi::xml_attribute a = n.attribute(name);
    if (!a) return std::nullopt;
    const std::string_view v = trim(a.value());
    if (!v.empty() && v.back() == '%') return std::nullopt;
    std::size_t k = v.size();
    while (k > 0 && std::isalpha(static_cast<unsigned char>(v[k - 1]))) --k;
    const std::string_view unit = v.substr(k);
    const auto num = parse_double(v.substr(0, k));
    const auto scale = unit.empty() ? svg_unit_metres("px") : svg_unit_metres(unit);
    const std::size_t at = src_.attribute_offset(src_.element_offset(n), name);
    if (!num || !scale) src_.fail(at, std::string(name) + " '" + clip_for_message(v, 40) + "': expected a length such as 3000mm, 3m or 120in");
    if (!(*num > 0)) src_.fail(at, std::string(name) + " must be positive");
    return *num * *scale;
  }

  // The map from the root's user units to window (u, v) metres.
  svg::Affine viewport(const pugi::xml_node& root) {
    const std::size_t el = src_.element_offset(root);
    const std::optional<double> wm = length_m(root, "width"), hm = length_m(root, "height");
    double x0 = 0, y0 = 0, vw = 0, vh = 0;
    if (const std::optional<svg::ViewBox> vb = svg::view_box(src_, root)) {
      x0 = vb->x, y0 = vb->y, vw = vb->width, vh = vb->height;
    } else {
      if (!wm || !hm) src_.fail(el, "the <svg> has no viewBox and no width and height: give viewBox=\"0 0 W H\" (or width/height with units)");
      const double px = *svg_unit_metres("px");
      vw = *wm / px, vh = *hm / px;
    }
    // Metres per user unit, per axis.
    double sx = 0, sy = 0;
    const auto aspect_check = [&](double w, double h, const std::string& from) {
      if (std::abs((w / h) / (vw / vh) - 1) > 1e-3)
        src_.fail(el, from + " " + fixed(w, 4) + " x " + fixed(h, 4) + " m does not keep the viewBox's aspect (" +
                          fixed(vw, 4) + " x " + fixed(vh, 4) + ")");
    };
    if (options_.width_m || options_.height_m) {
      if (options_.width_m && options_.height_m) aspect_check(*options_.width_m, *options_.height_m, "the scene's width/height");
      sx = sy = options_.width_m ? *options_.width_m / vw : *options_.height_m / vh;
    } else if (options_.unit_m) {
      sx = sy = *options_.unit_m;
    } else if (wm || hm) {
      if (wm && hm) aspect_check(*wm, *hm, "width/height");
      sx = sy = wm ? *wm / vw : *hm / vh;
    } else {
      src_.fail(el, "the design has no physical size: give width/height with units on the <svg> (3000mm), or width/height "
                    "(metres) or units in the scene");
    }
    design_.width_m = vw * sx, design_.height_m = vh * sy;
    if (!(design_.width_m < kMaxExtentM && design_.height_m < kMaxExtentM))
      src_.fail(el, "the design is " + fixed(design_.width_m, 1) + " x " + fixed(design_.height_m, 1) + " m: too large for a window");
    tolerance_ = options_.chord_error_m;
    const double cx = x0 + vw / 2, cy = y0 + vh / 2;
    return {-sx, 0, 0, -sy, cx * sx, cy * sy};
  }

  Style inherit(const pugi::xml_node& n, const Style& parent) const {
    Style s = parent;
    s.ctm = svg::element_transform(src_, n, parent.ctm);
    if (auto p = svg::property(src_, n, "fill")) s.fill = *p;
    if (auto p = svg::property(src_, n, "fill-rule")) s.evenodd = svg::fill_rule_evenodd(src_, *p, parent.evenodd);
    if (auto p = svg::property(src_, n, "stroke")) s.stroke = *p;
    if (auto p = svg::property(src_, n, "stroke-width")) s.stroke_width = svg::user_length(src_, *p, "stroke-width");
    if (const pugi::xml_attribute g = n.attribute("data-glass"))
      s.glass = Prop{g.value(), src_.attribute_offset(src_.element_offset(n), "data-glass")};
    return s;
  }

  void walk(const pugi::xml_node& parent, const Style& parent_style) {
    svg::each_displayed_child(src_, parent, [&](const pugi::xml_node& n, std::string_view name) {
      if (svg::is_container(name)) {
        walk(n, inherit(n, parent_style));
      } else if (svg::is_shape(name) && name != "line") {  // a line has no area: no glass
        shape(n, name, inherit(n, parent_style));
      } else if (name == "use") {
        src_.fail(src_.element_offset(n), "<use> is not supported: unlink the clone (Inkscape: Edit > Clone > Unlink Clone)");
      }
      // Everything else (defs, title, text, images, gradients, metadata, editor elements) holds no glass.
    });
  }

  void shape(const pugi::xml_node& n, std::string_view name, const Style& st) {
    const std::size_t el = src_.element_offset(n);
    if (trim(st.fill.value) == "none") return;  // an outline only: no glass
    Shape s;
    s.offset = el;
    s.evenodd = st.evenodd;
    const std::vector<svg::Subpath> subs = svg::shape_subpaths(src_, n, name, st.ctm, tolerance_);
    if (subs.empty() && (name == "rect" || name == "circle" || name == "ellipse")) return;  // zero size: no glass
    if (name == "path")
      for (const svg::Subpath& sp : subs)
        if (!sp.closed)
          src_.fail(src_.attribute_offset(el, "d") + sp.offset,
                    "path data: the subpath is not closed (end it with Z, or give the shape fill=\"none\")");
    for (const svg::Subpath& sp : subs) {
      Polygon ring;
      for (glm::dvec2 q : sp.points) {
        if (!(std::abs(q.x) < kMaxExtentM && std::abs(q.y) < kMaxExtentM))
          src_.fail(el, "a point lies " + fixed(std::max(std::abs(q.x), std::abs(q.y)), 0) + " m from the window centre: outside any window");
        if (ring.empty() || ring.back() != q) ring.push_back(q);
      }
      while (ring.size() > 1 && ring.back() == ring.front()) ring.pop_back();
      if (ring.size() >= 3) s.rings.push_back(std::move(ring));
    }
    ++design_.shapes;
    // Glass.
    std::string fill_key = std::string(trim(st.fill.value));
    const std::optional<Rgb> colour = parse_css_colour(fill_key);
    if (colour) fill_key = css_hex(*colour);
    std::string source;
    double delta_e = 0;
    if (st.glass) {
      s.glass = std::string(trim(st.glass->value));
      if (std::find(glass_ids_.begin(), glass_ids_.end(), s.glass) == glass_ids_.end())
        src_.fail(st.glass->offset, "data-glass: unknown glass '" + clip_for_message(s.glass, 40) + "'" + did_you_mean(s.glass, glass_ids_) +
                                        " (vitrail glass --list)");
      source = "data-glass";
      if (colour) delta_e = ciede2000(srgb_lab(*colour), glass_lab_d65(s.glass));
    } else if (!colour) {
      src_.fail(st.fill.offset ? st.fill.offset : el, "fill '" + clip_for_message(st.fill.value, 40) +
                                                          "' is not a colour: give the shape a data-glass=\"glass-name\"");
    } else if (const auto it = colour_table_.find(fill_key); it != colour_table_.end()) {
      s.glass = it->second;
      source = "colors";
      delta_e = ciede2000(srgb_lab(*colour), glass_lab_d65(s.glass));
    } else {
      const GlassMatch m = nearest_glass(*colour);
      s.glass = m.glass, delta_e = m.delta_e, source = "nearest";
    }
    const auto key = std::make_tuple(fill_key, s.glass, source);
    auto [it, fresh] = colour_index_.emplace(key, design_.colours.size());
    if (fresh) design_.colours.push_back({fill_key, s.glass, source, delta_e, 0});
    s.colour = it->second;
    // Came: the stroke width through the transform (the geometric mean of its stretch).
    if (trim(st.stroke.value) != "none") {
      s.came_mm = st.stroke_width * std::sqrt(std::abs(st.ctm.det())) * 1000;
      strokes_mm_.push_back(*s.came_mm);
    }
    if (const pugi::xml_attribute id = n.attribute("id")) {
      s.id = id.value();
      if (s.id.empty() || s.id.find('/') != std::string::npos)
        src_.fail(src_.attribute_offset(el, "id"), "id '" + clip_for_message(s.id, 40) + "': a pane id must be non-empty and without '/'");
    } else {
      s.id = "p" + std::to_string(design_.shapes);
    }
    shapes_.push_back(std::move(s));
  }

  // Each outer node of `tree` (and each island inside its holes) → hole-free paths.
  void pieces_of(const cl::PolyNode& node, cl::Paths& out, int depth) {
    for (const cl::PolyNode* outer : node.Childs) {
      if (outer->IsHole()) continue;
      if (outer->ChildCount() == 0) {
        out.push_back(outer->Contour);
      } else if (depth > 64) {
        ++design_.slivers;  // a hole narrower than the integer grid can cut: nothing visible
      } else {
        cl::Paths region{outer->Contour};
        for (const cl::PolyNode* hole : outer->Childs) region.push_back(hole->Contour);
        const cl::IntRect hb = bounds({outer->Childs.front()->Contour}), ob = bounds({outer->Contour});
        const cl::cInt mid = hb.left + (hb.right - hb.left) / 2;
        for (int side = 0; side < 2; ++side) {
          const cl::cInt x0 = side == 0 ? ob.left - 1 : mid, x1 = side == 0 ? mid : ob.right + 1;
          const cl::Path half{{x0, ob.top - 1}, {x1, ob.top - 1}, {x1, ob.bottom + 1}, {x0, ob.bottom + 1}};
          cl::Clipper c(cl::ioStrictlySimple);
          c.AddPaths(region, cl::ptSubject, true);
          c.AddPath(half, cl::ptClip, true);
          cl::PolyTree t;
          c.Execute(cl::ctIntersection, t, cl::pftNonZero, cl::pftNonZero);
          pieces_of(t, out, depth + 1);
        }
      }
      for (const cl::PolyNode* hole : outer->Childs) pieces_of(*hole, out, depth);
    }
  }

  SvgDesign finish() {
    // Regions by fill-rule.
    for (Shape& s : shapes_) {
      cl::Paths rings;
      for (const Polygon& r : s.rings) {
        cl::Path p;
        for (glm::dvec2 q : r) p.push_back(to_int(q));
        rings.push_back(std::move(p));
      }
      cl::Clipper c;
      c.AddPaths(rings, cl::ptSubject, true);
      const cl::PolyFillType ft = s.evenodd ? cl::pftEvenOdd : cl::pftNonZero;
      c.Execute(cl::ctUnion, s.region, ft, ft);
      s.area = paths_area(s.region);
      s.box = bounds(s.region);
    }
    // A uniform grid over the shapes' bounds for the later-shape candidates.
    cl::IntRect all{0, 0, 0, 0};
    bool any = false;
    for (const Shape& s : shapes_)
      if (s.area > 0) {
        if (!any) all = s.box, any = true;
        all.left = std::min(all.left, s.box.left), all.right = std::max(all.right, s.box.right);
        all.top = std::min(all.top, s.box.top), all.bottom = std::max(all.bottom, s.box.bottom);
      }
    const int cells = std::clamp(static_cast<int>(std::sqrt(static_cast<double>(shapes_.size()))), 1, 256);
    const double cw = std::max(1.0, static_cast<double>(all.right - all.left) / cells);
    const double ch = std::max(1.0, static_cast<double>(all.bottom - all.top) / cells);
    const auto cell_range = [&](const cl::IntRect& b, int& i0, int& i1, int& j0, int& j1) {
      i0 = std::clamp(static_cast<int>((b.left - all.left) / cw), 0, cells - 1);
      i1 = std::clamp(static_cast<int>((b.right - all.left) / cw), 0, cells - 1);
      j0 = std::clamp(static_cast<int>((b.top - all.top) / ch), 0, cells - 1);
      j1 = std::clamp(static_cast<int>((b.bottom - all.top) / ch), 0, cells - 1);
    };
    std::vector<std::vector<std::size_t>> grid(static_cast<std::size_t>(cells * cells));
    for (std::size_t k = 0; k < shapes_.size(); ++k) {
      if (shapes_[k].area <= 0) continue;
      int i0, i1, j0, j1;
      cell_range(shapes_[k].box, i0, i1, j0, j1);
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) grid[static_cast<std::size_t>(j * cells + i)].push_back(k);
    }
    std::vector<std::size_t> stamp(shapes_.size(), SIZE_MAX);
    std::set<std::string> ids;
    for (std::size_t k = 0; k < shapes_.size(); ++k) {
      Shape& s = shapes_[k];
      if (s.area <= 0) {
        ++design_.covered;
        continue;
      }
      cl::Paths later;
      int i0, i1, j0, j1;
      cell_range(s.box, i0, i1, j0, j1);
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i)
          for (std::size_t m : grid[static_cast<std::size_t>(j * cells + i)])
            if (m > k && stamp[m] != k && overlap(s.box, shapes_[m].box)) {
              stamp[m] = k;
              later.insert(later.end(), shapes_[m].region.begin(), shapes_[m].region.end());
            }
      std::vector<Polygon> polys;
      bool untouched = later.empty();
      cl::PolyTree visible;
      if (!untouched) {
        // The later shapes' union first (strictly simple output is quadratic in the output count).
        if (later.size() > 1) {
          cl::Clipper u;
          u.AddPaths(later, cl::ptSubject, true);
          cl::Paths merged;
          u.Execute(cl::ctUnion, merged, cl::pftNonZero, cl::pftNonZero);
          later = std::move(merged);
        }
        cl::Clipper c(cl::ioStrictlySimple);
        c.AddPaths(s.region, cl::ptSubject, true);
        c.AddPaths(later, cl::ptClip, true);
        c.Execute(cl::ctDifference, visible, cl::pftNonZero, cl::pftNonZero);
        cl::Paths flat;
        cl::PolyTreeToPaths(visible, flat);
        untouched = std::abs(paths_area(flat) - s.area) <= 1e-9 * s.area || thin_overlap(s.region, later);
      }
      // A simple ring nothing paints over keeps its own vertices.
      if (untouched && s.rings.size() == 1 && s.region.size() == 1 &&
          std::abs(std::abs(cl::Area(s.region[0])) - std::abs(signed_area(s.rings[0])) * kClipperScale * kClipperScale) <= 1e-6 * s.area &&
          !polygon_problem(s.rings[0], 0.0)) {
        polys.push_back(s.rings[0]);
      } else {
        if (untouched) {
          cl::Clipper c(cl::ioStrictlySimple);
          c.AddPaths(s.region, cl::ptSubject, true);
          c.Execute(cl::ctUnion, visible, cl::pftNonZero, cl::pftNonZero);
        }
        cl::Paths pieces;
        const std::size_t before = static_cast<std::size_t>(design_.slivers);
        pieces_of(visible, pieces, 0);
        bool had_holes = false;
        for (const cl::PolyNode* o : visible.Childs) had_holes = had_holes || o->ChildCount() > 0;
        design_.holes_split += had_holes ? 1 : 0;
        (void)before;
        for (const cl::Path& p : pieces) {
          Polygon poly;
          for (const cl::IntPoint& q : p) poly.push_back(to_metres(q));
          polys.push_back(std::move(poly));
        }
      }
      // Slivers (thinner than 0.1 mm: under any came) and invalid pieces are dropped and counted.
      std::vector<Polygon> kept;
      for (Polygon& p : polys) {
        double perimeter = 0;
        for (std::size_t i = 0; i < p.size(); ++i) {
          const glm::dvec2 e = p[(i + 1) % p.size()] - p[i];
          perimeter += std::sqrt(e.x * e.x + e.y * e.y);
        }
        const double a = std::abs(signed_area(p));
        if (a < kSliverAreaM2 || 2 * a / perimeter < kSliverWidthM || polygon_problem(p, kSliverAreaM2)) {
          ++design_.slivers;
          continue;
        }
        kept.push_back(std::move(p));
      }
      if (kept.empty()) {
        ++design_.covered;
        continue;
      }
      for (std::size_t i = 0; i < kept.size(); ++i) {
        DesignPane pane;
        pane.id = kept.size() == 1 ? s.id : s.id + "." + std::to_string(i + 1);
        if (!ids.insert(pane.id).second) src_.fail(s.offset, "duplicate pane id '" + clip_for_message(pane.id, 40) + "'");
        pane.glass = s.glass;
        pane.polygon = std::move(kept[i]);
        pane.came_width_mm = s.came_mm;
        design_.panes.push_back(std::move(pane));
        ++design_.colours[s.colour].panes;
      }
    }
    if (design_.panes.empty()) src_.fail(0, "the design has no panes: no filled path, rect, circle, ellipse or polygon with an area");
    if (!strokes_mm_.empty()) {
      std::nth_element(strokes_mm_.begin(), strokes_mm_.begin() + static_cast<std::ptrdiff_t>(strokes_mm_.size() / 2), strokes_mm_.end());
      design_.came_width_mm = strokes_mm_[strokes_mm_.size() / 2];
    }
    return std::move(design_);
  }
};

}  // namespace

SvgDesign parse_svg_design(std::string_view text, const std::string& source, const SvgOptions& options) {
  VITRAIL_CHECK(options.chord_error_m > 0);
  const Source src{source, text};
  Reader r(src, options);
  return r.read();
}

SvgDesign load_svg_design(const std::filesystem::path& file, const SvgOptions& options) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot read the SVG design");
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  return parse_svg_design(text, file.string(), options);
}

}  // namespace vitrail
