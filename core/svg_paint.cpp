#include "core/svg_paint.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

#include <polyclipping/clipper.hpp>
#include <pugixml.hpp>

#include "core/error.h"
#include "core/glass_colour.h"
#include "core/svg_document.h"
#include "core/text.h"

namespace vitrail {

namespace cl = ClipperLib;

namespace {

constexpr double kMaxExtentM = 1e4;       // as svg_design: beyond this no window, and the integers would overflow
constexpr double kSubTexel = 256;         // Clipper integer units per nominal texel
// Chord error of curves and round joins and caps, texels. An inscribed polygon loses about 2/3 of it times
// the outline's length in area: at 1/32 a round cap of a 4-texel trace is 0.3 % short.
constexpr double kFlattenTexels = 1.0 / 32;

// ---------------------------------------------------------------------------------------------
// Reading

struct Style {
  svg::Affine ctm;
  svg::Prop fill{"black", 0}, stroke{"none", 0};
  bool evenodd = false;
  double stroke_width = 1;  // user units of the element it applies to
  double fill_opacity = 1, stroke_opacity = 1, opacity = 1;
  SvgPaintItem::Cap cap = SvgPaintItem::Cap::butt;
  SvgPaintItem::Join join = SvgPaintItem::Join::miter;
  double miter_limit = 4;
};

class Reader {
public:
  Reader(const svg::Source& src, SvgPaintDrawing& out) : src_(src), out_(out) {}

  void read() {
    pugi::xml_document doc;
    const pugi::xml_node root = svg::load_document(doc, src_);
    const std::optional<svg::ViewBox> vb = svg::view_box(src_, root);
    const glm::dvec2 size = out_.hi - out_.lo;
    if (!vb)
      src_.fail(src_.element_offset(root), "the paint drawing's <svg> has no viewBox: give viewBox=\"0 0 W H\" (it is stretched over the "
                                           "window's " + fixed(size.x, 3) + " x " + fixed(size.y, 3) + " m)");
    // User units → the layer's frame (metres from the viewBox's top-left corner, x right, y down).
    const double sx = size.x / vb->width, sy = size.y / vb->height;
    Style style;
    style.ctm = {sx, 0, 0, sy, -vb->x * sx, -vb->y * sy};
    walk(root, inherit(root, style));
  }

private:
  const svg::Source& src_;
  SvgPaintDrawing& out_;

  double tolerance_m() const { return kFlattenTexels * out_.texel_m; }

  // A number or a percentage in [0, 1] (CSS clamps values outside it).
  double opacity(const svg::Prop& p) const {
    std::string_view v = trim(p.value);
    double scale = 1;
    if (!v.empty() && v.back() == '%') v.remove_suffix(1), scale = 0.01;
    const auto d = parse_double(v);
    if (!d) src_.fail(p.offset, "opacity '" + clip_for_message(p.value, 40) + "' must be a number in [0, 1] or a percentage");
    return std::clamp(*d * scale, 0.0, 1.0);
  }

  Style inherit(const pugi::xml_node& n, const Style& parent) const {
    Style s = parent;
    s.ctm = svg::element_transform(src_, n, parent.ctm);
    for (const char* unsupported : {"clip-path", "mask", "filter"})
      if (auto p = svg::property(src_, n, unsupported); p && trim(p->value) != "none")
        src_.fail(p->offset, std::string(unsupported) + " is not painted: apply it to the shapes (Inkscape: Path > Object to Path, "
                                                        "Object > Clip > Release) or leave it out");
    if (auto p = svg::property(src_, n, "fill")) s.fill = *p;
    if (auto p = svg::property(src_, n, "stroke")) s.stroke = *p;
    if (auto p = svg::property(src_, n, "fill-rule")) s.evenodd = svg::fill_rule_evenodd(src_, *p, parent.evenodd);
    if (auto p = svg::property(src_, n, "stroke-width")) s.stroke_width = svg::user_length(src_, *p, "stroke-width");
    if (auto p = svg::property(src_, n, "fill-opacity")) s.fill_opacity = opacity(*p);
    if (auto p = svg::property(src_, n, "stroke-opacity")) s.stroke_opacity = opacity(*p);
    s.opacity = parent.opacity;
    if (auto p = svg::property(src_, n, "opacity")) s.opacity *= opacity(*p);
    if (auto p = svg::property(src_, n, "stroke-linecap")) {
      const std::string_view v = trim(p->value);
      if (v == "butt") s.cap = SvgPaintItem::Cap::butt;
      else if (v == "round") s.cap = SvgPaintItem::Cap::round;
      else if (v == "square") s.cap = SvgPaintItem::Cap::square;
      else if (v != "inherit") src_.fail(p->offset, "stroke-linecap '" + clip_for_message(v, 40) + "': expected butt, round or square");
    }
    if (auto p = svg::property(src_, n, "stroke-linejoin")) {
      const std::string_view v = trim(p->value);
      if (v == "miter" || v == "miter-clip" || v == "arcs") s.join = SvgPaintItem::Join::miter;
      else if (v == "round") s.join = SvgPaintItem::Join::round;
      else if (v == "bevel") s.join = SvgPaintItem::Join::bevel;
      else if (v != "inherit") src_.fail(p->offset, "stroke-linejoin '" + clip_for_message(v, 40) + "': expected miter, round or bevel");
    }
    if (auto p = svg::property(src_, n, "stroke-miterlimit")) {
      const auto m = parse_double(trim(p->value));
      if (!m || *m < 1) src_.fail(p->offset, "stroke-miterlimit '" + clip_for_message(p->value, 40) + "' must be a number ≥ 1");
      s.miter_limit = std::min(*m, 100.0);
    }
    return s;
  }

  void walk(const pugi::xml_node& parent, const Style& parent_style) {
    svg::each_displayed_child(src_, parent, [&](const pugi::xml_node& n, std::string_view name) {
      const std::size_t el = src_.element_offset(n);
      if (svg::is_container(name)) {
        walk(n, inherit(n, parent_style));
      } else if (svg::is_shape(name)) {
        shape(n, name, inherit(n, parent_style));
      } else if (name == "use") {
        src_.fail(el, "<use> is not supported: unlink the clone (Inkscape: Edit > Clone > Unlink Clone)");
      } else if (name == "text") {
        src_.fail(el, "<text> is not painted: convert it to paths (Inkscape: Path > Object to Path)");
      } else if (name == "image") {
        src_.fail(el, "<image> is not painted: give a raster paint layer as a PNG (paint = \"file.png\")");
      }
      // Everything else (defs, title, metadata, editor elements) paints nothing.
    });
  }

  // The colour of a fill or stroke; nullopt for none.
  std::optional<PaintSample> colour(const svg::Prop& p, std::size_t el, const char* what) const {
    const std::string_view v = trim(p.value);
    if (v == "none") return std::nullopt;
    const std::optional<Rgb> c = parse_css_colour(v);
    if (!c)
      src_.fail(p.offset ? p.offset : el, std::string(what) + " '" + clip_for_message(v, 40) +
                                              "' is not a colour: a paint layer takes flat colours (#rrggbb, rgb(), a name; "
                                              "grey is grisaille, yellow silver stain)");
    return paint_of_colour(c->r, c->g, c->b);
  }

  void shape(const pugi::xml_node& n, std::string_view name, const Style& st) {
    const std::size_t el = src_.element_offset(n);
    const std::optional<PaintSample> fill = name == "line" ? std::nullopt : colour(st.fill, el, "fill");
    const std::optional<PaintSample> stroke = colour(st.stroke, el, "stroke");
    if (!fill && !stroke) return;
    std::vector<svg::Subpath> subs = svg::shape_subpaths(src_, n, name, st.ctm, tolerance_m());
    for (const svg::Subpath& sp : subs)
      for (glm::dvec2 q : sp.points)
        if (!(std::abs(q.x) < kMaxExtentM && std::abs(q.y) < kMaxExtentM))
          src_.fail(el, "a point lies " + fixed(std::max(std::abs(q.x), std::abs(q.y)), 0) + " m from the paint layer: outside any window");
    const double stretch = std::sqrt(std::abs(st.ctm.det()));
    const double half_width_m = st.stroke_width * stretch / 2;
    if (stroke && !(half_width_m < kMaxExtentM))
      src_.fail(el, "the stroke is wider than any window (its stroke-width through the transforms is 10 km or more)");
    if (fill) {
      SvgPaintItem it;
      it.subpaths = subs;
      it.evenodd = st.evenodd;
      it.paint = *fill;
      it.opacity = st.fill_opacity * st.opacity;
      if (it.opacity > 0) out_.items.push_back(std::move(it));
    }
    if (stroke && half_width_m > 0) {
      SvgPaintItem it;
      it.subpaths = std::move(subs);
      it.stroke = true;
      it.half_width_m = half_width_m;
      it.cap = st.cap, it.join = st.join, it.miter_limit = st.miter_limit;
      it.paint = *stroke;
      it.opacity = st.stroke_opacity * st.opacity;
      if (it.opacity > 0) out_.items.push_back(std::move(it));
    }
  }
};

// ---------------------------------------------------------------------------------------------
// Rasterising

// Exact-area coverage of closed polygons on a grid (the signed-area accumulation of font-rs / libart):
// each edge deposits, per row it crosses, its signed height split between the cells it passes by the area
// to its right; a prefix sum along the row is then the winding-weighted area of each cell.
class Accumulator {
public:
  // `buffer` is reused from shape to shape (cleared here over w × h).
  Accumulator(int w, int h, std::vector<double>& buffer) : w_(w), h_(h), stride_(static_cast<std::size_t>(w) + 2), a_(buffer) {
    a_.assign(stride_ * static_cast<std::size_t>(h), 0.0);
  }

  // p0, p1 in cell units, within [0, w] × [0, h].
  void line(glm::dvec2 p0, glm::dvec2 p1) {
    if (p0.y == p1.y) return;
    double dir = 1;
    if (p0.y > p1.y) std::swap(p0, p1), dir = -1;
    const double dxdy = (p1.x - p0.x) / (p1.y - p0.y);
    double x = p0.x;
    const int y_end = std::min(h_, static_cast<int>(std::ceil(p1.y)));
    for (int y = std::max(0, static_cast<int>(std::floor(p0.y))); y < y_end; ++y) {
      double* row = &a_[static_cast<std::size_t>(y) * stride_];
      const double dy = std::min(y + 1.0, p1.y) - std::max(static_cast<double>(y), p0.y);
      const double xnext = x + dxdy * dy;
      const double d = dy * dir;
      const double x0 = std::clamp(std::min(x, xnext), 0.0, static_cast<double>(w_));
      const double x1 = std::clamp(std::max(x, xnext), 0.0, static_cast<double>(w_));
      const double x0floor = std::floor(x0);
      const int x0i = static_cast<int>(x0floor);
      const int x1i = static_cast<int>(std::ceil(x1));
      if (x1i <= x0i + 1) {
        const double xmf = 0.5 * (x0 + x1) - x0floor;
        row[x0i] += d - d * xmf;
        row[x0i + 1] += d * xmf;
      } else {
        const double s = 1 / (x1 - x0);
        const double x0f = x0 - x0floor;
        const double a0 = 0.5 * s * (1 - x0f) * (1 - x0f);
        const double x1f = x1 - x1i + 1;
        const double am = 0.5 * s * x1f * x1f;
        row[x0i] += d * a0;
        if (x1i == x0i + 2) {
          row[x0i + 1] += d * (1 - a0 - am);
        } else {
          const double a1 = s * (1.5 - x0f);
          row[x0i + 1] += d * (a1 - a0);
          for (int xi = x0i + 2; xi < x1i - 1; ++xi) row[xi] += d * s;
          const double a2 = a1 + (x1i - x0i - 3) * s;
          row[x1i - 1] += d * (1 - a2 - am);
        }
        row[x1i] += d * am;
      }
      x = xnext;
    }
  }

  // Cell (x, y)'s coverage in [0, 1] (the region is non-overlapping: |winding area| ≤ 1 up to rounding).
  template <class F>
  void each_row(int y, F&& f) const {
    const double* row = &a_[static_cast<std::size_t>(y) * stride_];
    double acc = 0;
    for (int x = 0; x < w_; ++x) {
      acc += row[x];
      f(x, std::min(1.0, std::abs(acc)));
    }
  }

private:
  int w_, h_;
  std::size_t stride_;
  std::vector<double>& a_;
};

cl::Path to_path(const std::vector<glm::dvec2>& points, double k) {
  cl::Path p;
  p.reserve(points.size());
  for (glm::dvec2 q : points) {
    const cl::IntPoint i{std::llround(q.x * k), std::llround(q.y * k)};
    if (p.empty() || !(p.back() == i)) p.push_back(i);
  }
  return p;
}

// The item's region clipped to the layer, in integer units (k per metre).
cl::Paths region(const SvgPaintItem& it, double k, const cl::Path& layer) {
  cl::Paths shape;
  if (!it.stroke) {
    for (const svg::Subpath& sp : it.subpaths)
      if (cl::Path p = to_path(sp.points, k); p.size() >= 3) shape.push_back(std::move(p));
  } else {
    const cl::JoinType join = it.join == SvgPaintItem::Join::round   ? cl::jtRound
                              : it.join == SvgPaintItem::Join::bevel ? cl::jtSquare
                                                                     : cl::jtMiter;
    const cl::EndType open = it.cap == SvgPaintItem::Cap::round    ? cl::etOpenRound
                             : it.cap == SvgPaintItem::Cap::square ? cl::etOpenSquare
                                                                   : cl::etOpenButt;
    // Clipper's miter limit is in offsets (half widths); SVG's in stroke widths.
    cl::ClipperOffset co(2 * it.miter_limit, kFlattenTexels * kSubTexel);
    for (const svg::Subpath& sp : it.subpaths) {
      cl::Path p = to_path(sp.points, k);
      if (p.empty()) continue;
      const bool closed = sp.closed && p.size() >= 3;
      if (closed && p.back() == p.front()) p.pop_back();
      co.AddPath(p, join, closed ? cl::etClosedLine : open);
    }
    co.Execute(shape, it.half_width_m * k);
  }
  if (shape.empty()) return {};
  cl::Clipper c;
  c.AddPaths(shape, cl::ptSubject, true);
  c.AddPath(layer, cl::ptClip, true);
  const cl::PolyFillType ft = it.stroke ? cl::pftNonZero : it.evenodd ? cl::pftEvenOdd : cl::pftNonZero;
  cl::Paths out;
  c.Execute(cl::ctIntersection, out, ft, cl::pftNonZero);
  return out;
}

}  // namespace

SvgPaintDrawing parse_svg_paint(std::string_view text, const std::string& source, glm::dvec2 lo, glm::dvec2 hi, double texel_m) {
  VITRAIL_CHECK(hi.x > lo.x && hi.y > lo.y);
  VITRAIL_CHECK(texel_m > 0);
  SvgPaintDrawing d;
  d.file = source;
  d.lo = lo, d.hi = hi;
  const glm::dvec2 size = hi - lo;
  const auto texels = [&](double t, int& w, int& h) {
    w = static_cast<int>(std::clamp(std::ceil(size.x / t - 1e-9), 1.0, 1e9));
    h = static_cast<int>(std::clamp(std::ceil(size.y / t - 1e-9), 1.0, 1e9));
    return static_cast<std::int64_t>(w) * h;
  };
  d.texel_m = texel_m;
  for (std::int64_t n = texels(d.texel_m, d.width, d.height); n > kMaxPaintTexels; n = texels(d.texel_m, d.width, d.height)) {
    d.texel_m *= std::sqrt(static_cast<double>(n) / static_cast<double>(kMaxPaintTexels)) * 1.001;
    d.coarsened = true;
  }
  const svg::Source src{source, text};
  Reader r(src, d);
  r.read();
  return d;
}

SvgPaintDrawing load_svg_paint(const std::filesystem::path& file, glm::dvec2 lo, glm::dvec2 hi, double texel_m, const std::string& where) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) throw InputError(where + " '" + clip_for_message(file.string()) + "' is a directory");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(where + " '" + clip_for_message(file.string()) + "' not found or unreadable");
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  return parse_svg_paint(text, file.string(), lo, hi, texel_m);
}

std::string svg_paint_summary(const SvgPaintDrawing& d) {
  const auto strokes = std::count_if(d.items.begin(), d.items.end(), [](const SvgPaintItem& it) { return it.stroke; });
  const auto fills = static_cast<std::ptrdiff_t>(d.items.size()) - strokes;
  return "SVG drawing, " + std::to_string(fills) + " fills and " + std::to_string(strokes) + " strokes on " + std::to_string(d.width) +
         " x " + std::to_string(d.height) + " texels of " + fixed(d.texel_m * 1000, 2) + " mm" +
         (d.coarsened ? " (coarsened to fit " + std::to_string(kMaxPaintTexels) + " texels)" : "");
}

PaintLayer rasterise_svg_paint(const SvgPaintDrawing& d) {
  VITRAIL_CHECK(d.width >= 1 && d.height >= 1);
  const std::size_t n = static_cast<std::size_t>(d.width) * static_cast<std::size_t>(d.height);
  std::vector<double> c(n, 0.0), s(n, 0.0);
  const glm::dvec2 size = d.hi - d.lo;
  const double k = kSubTexel / d.texel_m;  // integer units per metre
  const cl::cInt xmax = std::llround(size.x * k), ymax = std::llround(size.y * k);
  const cl::Path layer{{0, 0}, {xmax, 0}, {xmax, ymax}, {0, ymax}};
  // Integer units → texels (the texels are size / (width, height), not exactly texel_m).
  const glm::dvec2 to_texel{d.width / static_cast<double>(xmax), d.height / static_cast<double>(ymax)};
  std::vector<double> buffer;
  for (const SvgPaintItem& it : d.items) {
    const cl::Paths paths = region(it, k, layer);
    if (paths.empty()) continue;
    cl::cInt left = xmax, right = 0, top = ymax, bottom = 0;
    for (const cl::Path& p : paths)
      for (const cl::IntPoint& q : p)
        left = std::min(left, q.X), right = std::max(right, q.X), top = std::min(top, q.Y), bottom = std::max(bottom, q.Y);
    const int x0 = std::clamp(static_cast<int>(std::floor(static_cast<double>(left) * to_texel.x)), 0, d.width - 1);
    const int y0 = std::clamp(static_cast<int>(std::floor(static_cast<double>(top) * to_texel.y)), 0, d.height - 1);
    const int x1 = std::clamp(static_cast<int>(std::ceil(static_cast<double>(right) * to_texel.x)), x0 + 1, d.width);
    const int y1 = std::clamp(static_cast<int>(std::ceil(static_cast<double>(bottom) * to_texel.y)), y0 + 1, d.height);
    Accumulator acc(x1 - x0, y1 - y0, buffer);
    for (const cl::Path& p : paths)
      for (std::size_t i = 0; i < p.size(); ++i) {
        const cl::IntPoint& a = p[i];
        const cl::IntPoint& b = p[(i + 1) % p.size()];
        const auto cell = [&](const cl::IntPoint& q) {
          return glm::dvec2{std::clamp(static_cast<double>(q.X) * to_texel.x - x0, 0.0, static_cast<double>(x1 - x0)),
                            std::clamp(static_cast<double>(q.Y) * to_texel.y - y0, 0.0, static_cast<double>(y1 - y0))};
        };
        acc.line(cell(a), cell(b));
      }
    for (int y = y0; y < y1; ++y)
      acc.each_row(y - y0, [&](int x, double cover) {
        const double a = cover * it.opacity;
        if (a <= 0) return;
        const std::size_t t = static_cast<std::size_t>(y) * static_cast<std::size_t>(d.width) + static_cast<std::size_t>(x + x0);
        c[t] += (it.paint.coverage - c[t]) * a;  // source-over
        s[t] += (it.paint.stain - s[t]) * a;
      });
  }
  PaintLayer L = make_paint_layer(d.width, d.height, c, s, d.lo, d.hi);
  L.file = d.file;
  return L;
}

}  // namespace vitrail
