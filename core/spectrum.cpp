#include "core/spectrum.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <string>

#include <GeographicLib/Math.hpp>

#include "core/data_path.h"
#include "core/csv.h"
#include "core/error.h"
#include "core/text.h"

namespace vitrail {

using GeographicLib::Math;

double SpectrumTable::at(double nm) const {
  VITRAIL_CHECK(!wavelength_nm.empty() && wavelength_nm.size() == value.size());
  if (nm <= wavelength_nm.front()) return value.front();
  if (nm >= wavelength_nm.back()) return value.back();
  const auto hi = static_cast<std::size_t>(
      std::upper_bound(wavelength_nm.begin(), wavelength_nm.end(), nm) - wavelength_nm.begin());
  const std::size_t lo = hi - 1;
  const double t = (nm - wavelength_nm[lo]) / (wavelength_nm[hi] - wavelength_nm[lo]);
  return value[lo] + t * (value[hi] - value[lo]);
}

namespace {


}  // namespace

std::vector<SpectrumTable> read_spectrum_csv(const std::string& path, std::size_t columns) {
  CsvOptions options;
  options.comment = '#';
  CsvReader reader = CsvReader::open(path, "spectrum CSV", options);
  std::vector<SpectrumTable> tables(columns);
  std::optional<CsvHeader> header;
  std::vector<std::string> fields;
  while (reader.next(fields)) {
    const std::string where = reader.where();
    if (!header) {
      header.emplace(fields, where);  // names must be unique
      if (header->size() != columns + 1)
        throw InputError(where + ": expected " + std::to_string(columns + 1) + " columns in the header, found " +
                         std::to_string(header->size()));
      continue;
    }
    if (fields.size() != columns + 1)
      throw InputError(where + ": expected " + std::to_string(columns + 1) + " fields, found " +
                       std::to_string(fields.size()));
    for (std::size_t c = 0; c <= columns; ++c) {
      const auto v = parse_double(fields[c]);
      const std::string& name = header->names()[c];
      if (!v) throw InputError(where + ": column '" + name + "': '" + clip_for_message(fields[c]) + "' is not a number");
      if (c == 0) {
        if (!(*v > 0 && *v <= 1e5)) throw InputError(where + ": column '" + name + "': the wavelength must be in (0, 1e5] nm");
        if (!tables[0].wavelength_nm.empty() && *v <= tables[0].wavelength_nm.back())
          throw InputError(where + ": column '" + name + "': wavelengths must increase");
        for (auto& t : tables) t.wavelength_nm.push_back(*v);
      } else {
        tables[c - 1].value.push_back(*v);
      }
    }
  }
  if (!header || tables[0].wavelength_nm.size() < 2)
    throw InputError(path + ": needs a header row and at least two data rows");
  return tables;
}

const CieObserver& cie1931_observer() {
  static const CieObserver observer = [] {
    const auto t = read_spectrum_csv(data_file("spectra/cie1931_2deg_cmf.csv").string(), 3);
    CieObserver o{t[0].wavelength_nm, t[0].value, t[1].value, t[2].value};
    // The grids below rely on the 1 nm spacing of the table.
    VITRAIL_CHECK_OP(o.wavelength_nm.size(), ==, std::size_t{471});
    VITRAIL_CHECK_OP(o.wavelength_nm.front(), ==, 360.0);
    VITRAIL_CHECK_OP(o.wavelength_nm.back(), ==, 830.0);
    return o;
  }();
  return observer;
}

const SpectrumTable& cie_d65() {
  static const SpectrumTable d65 = read_spectrum_csv(data_file("spectra/cie_d65.csv").string(), 1)[0];
  return d65;
}

namespace {

constexpr double kGridLo = 380, kGridHi = 780;
// rgb band edges (nm): blue [360, 490], green [490, 590], red [590, 830].
constexpr double kBandEdge[4] = {360, 490, 590, 830};
constexpr double kBandMid[3] = {435, 540, 685};

// Trapezoid weight of CIE sample k on the 1 nm table.
double trapezoid(std::size_t k, std::size_t n) { return (k == 0 || k + 1 == n) ? 0.5 : 1.0; }

// Hat function of node i (nodes evenly spaced by h from kGridLo), ends held constant.
double hat(std::size_t i, std::size_t count, double h, double nm) {
  const double x = (nm - kGridLo) / h - static_cast<double>(i);
  if ((i == 0 && x <= 0) || (i + 1 == count && x >= 0)) return 1.0;
  return std::max(0.0, 1.0 - std::abs(x));
}

}  // namespace

WavelengthGrid WavelengthGrid::reference() {
  const CieObserver& o = cie1931_observer();
  WavelengthGrid g;
  g.kind_ = Kind::reference;
  g.nodes_ = o.wavelength_nm;
  const std::size_t n = o.wavelength_nm.size();
  for (std::size_t k = 0; k < n; ++k) {
    const double w = trapezoid(k, n);
    g.weights_.push_back({w * o.xbar[k], w * o.ybar[k], w * o.zbar[k]});
  }
  return g;
}

WavelengthGrid WavelengthGrid::sampled(int count) {
  if (count < kMinSamples || count > kMaxSamples)
    throw InputError("spectral samples " + std::to_string(count) + ": expected " + std::to_string(kMinSamples) + " to " +
                     std::to_string(kMaxSamples) + " (or rgb)");
  const CieObserver& o = cie1931_observer();
  WavelengthGrid g;
  g.kind_ = Kind::sampled;
  const auto nodes = static_cast<std::size_t>(count);
  const double h = (kGridHi - kGridLo) / static_cast<double>(count - 1);
  for (std::size_t i = 0; i < nodes; ++i) g.nodes_.push_back(kGridLo + h * static_cast<double>(i));
  g.nodes_.back() = kGridHi;
  g.weights_.assign(nodes, {});
  const std::size_t n = o.wavelength_nm.size();
  for (std::size_t k = 0; k < n; ++k) {
    const double w = trapezoid(k, n);
    for (std::size_t i = 0; i < nodes; ++i) {
      const double phi = hat(i, nodes, h, o.wavelength_nm[k]) * w;
      if (phi == 0) continue;
      g.weights_[i].x += phi * o.xbar[k];
      g.weights_[i].y += phi * o.ybar[k];
      g.weights_[i].z += phi * o.zbar[k];
    }
  }
  return g;
}

WavelengthGrid WavelengthGrid::rgb() {
  const CieObserver& o = cie1931_observer();
  WavelengthGrid g;
  g.kind_ = Kind::rgb;
  g.nodes_.assign(std::begin(kBandMid), std::end(kBandMid));
  g.weights_.assign(3, {});
  const std::size_t n = o.wavelength_nm.size();
  for (std::size_t b = 0; b < 3; ++b) {
    g.band_[b].assign(n, 0.0);
    for (std::size_t k = 0; k < n; ++k) {
      const double nm = o.wavelength_nm[k];
      double m = (nm > kBandEdge[b] && nm < kBandEdge[b + 1]) ? 1.0 : 0.0;
      // An inner edge counts half to each side; the outer ends belong to their band wholly.
      if (nm == kBandEdge[b]) m = b == 0 ? 1.0 : 0.5;
      if (nm == kBandEdge[b + 1]) m = b == 2 ? 1.0 : 0.5;
      g.band_[b][k] = m;
      const double w = m * trapezoid(k, n);
      g.weights_[b].x += w * o.xbar[k];
      g.weights_[b].y += w * o.ybar[k];
      g.weights_[b].z += w * o.zbar[k];
    }
  }
  return g;
}

WavelengthGrid WavelengthGrid::parse(std::string_view text) {
  text = trim(text);
  if (text == "rgb") return rgb();
  if (text == "reference" || text == "1nm") return reference();
  if (const auto n = parse_int(text)) {
    if (*n < kMinSamples || *n > kMaxSamples)
      throw InputError("--samples " + std::string(text) + ": expected " + std::to_string(kMinSamples) + " to " +
                       std::to_string(kMaxSamples) + ", rgb or reference");
    return sampled(static_cast<int>(*n));
  }
  throw InputError("--samples '" + std::string(text) + "': expected rgb, a count from " + std::to_string(kMinSamples) +
                   " to " + std::to_string(kMaxSamples) + ", or reference");
}

std::string WavelengthGrid::name() const {
  switch (kind_) {
    case Kind::rgb: return "rgb";
    case Kind::reference: return "reference";
    case Kind::sampled: break;
  }
  return std::to_string(nodes_.size());
}

std::vector<double> WavelengthGrid::project(const std::function<double(double)>& f) const {
  std::vector<double> v;
  v.reserve(size());
  if (kind_ != Kind::rgb) {
    for (double nm : nodes_) v.push_back(f(nm));
    return v;
  }
  const CieObserver& o = cie1931_observer();
  const std::size_t n = o.wavelength_nm.size();
  for (std::size_t b = 0; b < 3; ++b) {
    double sum = 0, weight = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const double w = band_[b][k] * trapezoid(k, n) * (o.xbar[k] + o.ybar[k] + o.zbar[k]);
      if (w == 0) continue;
      sum += w * f(o.wavelength_nm[k]);
      weight += w;
    }
    v.push_back(sum / weight);
  }
  return v;
}

std::vector<double> WavelengthGrid::project_optical_depth(const std::function<double(double)>& g) const {
  if (kind_ != Kind::rgb) return project(g);
  const CieObserver& o = cie1931_observer();
  const std::size_t n = o.wavelength_nm.size();
  std::vector<double> v;
  for (std::size_t b = 0; b < 3; ++b) {
    // −ln mean exp(−g) = g_min − ln mean exp(−(g − g_min)); the mean is at least the weight share of
    // the minimum, so it never underflows to zero.
    std::vector<double> depth(n, 0.0);
    double g_min = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < n; ++k) {
      if (band_[b][k] == 0) continue;
      depth[k] = g(o.wavelength_nm[k]);
      g_min = std::min(g_min, depth[k]);
    }
    double sum = 0, weight = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const double w = band_[b][k] * trapezoid(k, n) * (o.xbar[k] + o.ybar[k] + o.zbar[k]);
      if (w == 0) continue;
      sum += w * std::exp(-(depth[k] - g_min));
      weight += w;
    }
    v.push_back(g_min - std::log(sum / weight));
  }
  return v;
}

Xyz WavelengthGrid::to_xyz(std::span<const double> values) const {
  VITRAIL_CHECK_OP(values.size(), ==, weights_.size());
  Xyz s;
  for (std::size_t i = 0; i < values.size(); ++i) {
    s.x += values[i] * weights_[i].x;
    s.y += values[i] * weights_[i].y;
    s.z += values[i] * weights_[i].z;
  }
  return s;
}

double luminance(const WavelengthGrid& grid, std::span<const double> values) {
  return kMaxLuminousEfficacy * grid.to_xyz(values).y;
}

Rgb xyz_to_linear_srgb(const Xyz& c) {
  const auto& m = kXyzToLinearSrgb;
  return {m[0][0] * c.x + m[0][1] * c.y + m[0][2] * c.z, m[1][0] * c.x + m[1][1] * c.y + m[1][2] * c.z,
          m[2][0] * c.x + m[2][1] * c.y + m[2][2] * c.z};
}

Xyz linear_srgb_to_xyz(const Rgb& c) {
  return {0.4124 * c.r + 0.3576 * c.g + 0.1805 * c.b, 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b,
          0.0193 * c.r + 0.1192 * c.g + 0.9505 * c.b};
}

double srgb_encode(double linear) {
  const double x = std::clamp(linear, 0.0, 1.0);
  return x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1 / 2.4) - 0.055;
}

std::array<double, 2> chromaticity(const Xyz& c) {
  const double s = c.x + c.y + c.z;
  if (s == 0) return {0, 0};
  return {c.x / s, c.y / s};
}

Lab xyz_to_lab(const Xyz& c, const Xyz& white) {
  VITRAIL_CHECK(white.x > 0 && white.y > 0 && white.z > 0);
  constexpr double d = 6.0 / 29.0;
  const auto f = [](double t) { return t > d * d * d ? std::cbrt(t) : t / (3 * d * d) + 4.0 / 29.0; };
  const double fx = f(c.x / white.x), fy = f(c.y / white.y), fz = f(c.z / white.z);
  return {116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)};
}

double ciede2000(const Lab& p, const Lab& q) {
  const double pow25_7 = 6103515625.0;  // 25⁷
  const double c1 = std::hypot(p.a, p.b), c2 = std::hypot(q.a, q.b);
  const double cbar7 = std::pow((c1 + c2) / 2, 7);
  const double g = 0.5 * (1 - std::sqrt(cbar7 / (cbar7 + pow25_7)));
  const double a1 = (1 + g) * p.a, a2 = (1 + g) * q.a;
  const double cp1 = std::hypot(a1, p.b), cp2 = std::hypot(a2, q.b);
  const auto hue = [](double b, double a) {
    if (a == 0 && b == 0) return 0.0;
    const double h = Math::atan2d(b, a);
    return h < 0 ? h + 360 : h;
  };
  const double h1 = hue(p.b, a1), h2 = hue(q.b, a2);
  const double dl = q.l - p.l, dc = cp2 - cp1;
  const bool achromatic = cp1 * cp2 == 0;
  double dh = 0;
  if (!achromatic) {
    dh = h2 - h1;
    if (dh > 180) dh -= 360;
    else if (dh < -180) dh += 360;
  }
  const double dhh = 2 * std::sqrt(cp1 * cp2) * Math::sind(dh / 2);
  const double lbar = (p.l + q.l) / 2, cpbar = (cp1 + cp2) / 2;
  double hbar = h1 + h2;
  if (!achromatic) {
    if (std::abs(h1 - h2) <= 180) hbar = (h1 + h2) / 2;
    else if (h1 + h2 < 360) hbar = (h1 + h2 + 360) / 2;
    else hbar = (h1 + h2 - 360) / 2;
  }
  const double t = 1 - 0.17 * Math::cosd(hbar - 30) + 0.24 * Math::cosd(2 * hbar) + 0.32 * Math::cosd(3 * hbar + 6) -
                   0.20 * Math::cosd(4 * hbar - 63);
  const double dtheta = 30 * std::exp(-std::pow((hbar - 275) / 25, 2));
  const double cpbar7 = std::pow(cpbar, 7);
  const double rc = 2 * std::sqrt(cpbar7 / (cpbar7 + pow25_7));
  const double l50 = (lbar - 50) * (lbar - 50);
  const double sl = 1 + 0.015 * l50 / std::sqrt(20 + l50);
  const double sc = 1 + 0.045 * cpbar;
  const double sh = 1 + 0.015 * cpbar * t;
  const double rt = -Math::sind(2 * dtheta) * rc;
  const double tl = dl / sl, tc = dc / sc, th = dhh / sh;
  // |rt| ≤ 2 sin 60° < 2, so the quadratic form is positive definite.
  return std::sqrt(tl * tl + tc * tc + th * th + rt * tc * th);
}

std::array<double, 3> d65_reflectance(const SpectrumTable& reflectance) {
  const CieObserver& o = cie1931_observer();
  const SpectrumTable& d65 = cie_d65();
  std::array<double, 3> num{0, 0, 0}, den{0, 0, 0};
  for (std::size_t i = 0; i < o.wavelength_nm.size(); ++i) {
    const double nm = o.wavelength_nm[i], e = d65.at(nm), r = reflectance.at(nm);
    const double bar[3] = {o.xbar[i], o.ybar[i], o.zbar[i]};
    for (int c = 0; c < 3; ++c) {
      num[c] += e * r * bar[c];
      den[c] += e * bar[c];
    }
  }
  return {num[0] / den[0], num[1] / den[1], num[2] / den[2]};
}

}  // namespace vitrail
