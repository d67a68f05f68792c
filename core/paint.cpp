#include "core/paint.h"

#include <algorithm>
#include <cmath>
#include <string>

#define STB_IMAGE_STATIC  // private to this file: the tests' png_decode.cpp has its own copy
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#define STBI_NO_STDIO
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wsign-conversion"
#pragma GCC diagnostic ignored "-Wdouble-promotion"
#pragma GCC diagnostic ignored "-Wold-style-cast"
#pragma GCC diagnostic ignored "-Wcast-qual"
#pragma GCC diagnostic ignored "-Wuseless-cast"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wimplicit-fallthrough"
#pragma GCC diagnostic ignored "-Wmissing-declarations"
#endif
#include <stb/stb_image.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

#include <fstream>
#include <iterator>

#include "core/error.h"
#include "core/glass.h"
#include "core/text.h"

namespace vitrail {

double grisaille_transmittance(double nm, double coverage) {
  const double d = kTraceDensity * (1 + kGrisailleSlope * (550.0 - nm) / 100.0);
  return std::pow(10.0, -coverage * d);
}

double stain_transmittance(double nm) {
  static const Glass& g = find_glass("silver-stain-yellow");
  if (!g.flash) return 1.0;
  return std::exp(-g.flash->alpha_per_mm.at(nm) * g.flash->thickness_mm * kStainDepthScale);
}

PaintSample paint_of_colour(double r, double g, double b) {
  return {1 - std::max({r, g, b}), std::clamp((std::min(r, g) - b) / std::max({r, g, 1e-6}), 0.0, 1.0)};
}

namespace {

std::uint32_t pack(double c, double s) {
  const auto q = [](double v) { return static_cast<std::uint32_t>(std::lround(65535.0 * std::clamp(v, 0.0, 1.0))); };
  return q(c) | (q(s) << 16);
}
double unpack_c(std::uint32_t t) { return static_cast<double>(t & 0xffffu) / 65535.0; }
double unpack_s(std::uint32_t t) { return static_cast<double>(t >> 16) / 65535.0; }

}  // namespace

glm::dvec2 PaintLayer::texels_per_metre() const {
  return {widths[0] / std::max(1e-12, hi.x - lo.x), heights[0] / std::max(1e-12, hi.y - lo.y)};
}

PaintLayer make_paint_layer(int width, int height, const std::vector<double>& coverage, const std::vector<double>& stain,
                            glm::dvec2 lo, glm::dvec2 hi) {
  VITRAIL_CHECK(width >= 1 && height >= 1);
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  VITRAIL_CHECK_OP(coverage.size(), ==, n);
  VITRAIL_CHECK_OP(stain.size(), ==, n);
  PaintLayer L;
  L.lo = lo;
  L.hi = hi;
  // Level 0 in the neutral transmittance domain t = 10^(−c D), and the stain, as the quantised values.
  std::vector<double> t(n), s(n);
  double sum_c = 0, sum_s = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t q = pack(coverage[k], stain[k]);
    sum_c += unpack_c(q);
    sum_s += unpack_s(q);
    t[k] = std::pow(10.0, -unpack_c(q) * kTraceDensity);
    s[k] = unpack_s(q);
  }
  L.mean_coverage = sum_c / static_cast<double>(n);
  L.mean_stain = sum_s / static_cast<double>(n);
  int w = width, h = height;
  for (;;) {
    L.widths.push_back(w);
    L.heights.push_back(h);
    L.offsets.push_back(static_cast<std::uint32_t>(L.texels.size()));
    for (std::size_t k = 0; k < t.size(); ++k) L.texels.push_back(pack(-std::log10(std::max(t[k], 1e-300)) / kTraceDensity, s[k]));
    if (w == 1 && h == 1) break;
    const int w2 = std::max(1, (w + 1) / 2), h2 = std::max(1, (h + 1) / 2);
    std::vector<double> t2(static_cast<std::size_t>(w2) * static_cast<std::size_t>(h2)), s2(t2.size());
    for (int y = 0; y < h2; ++y)
      for (int x = 0; x < w2; ++x) {
        double st = 0, ss = 0;
        int m = 0;
        for (int dy = 0; dy < 2; ++dy)
          for (int dx = 0; dx < 2; ++dx) {
            const int xx = 2 * x + dx, yy = 2 * y + dy;
            if (xx >= w || yy >= h) continue;
            const std::size_t k = static_cast<std::size_t>(yy) * static_cast<std::size_t>(w) + static_cast<std::size_t>(xx);
            st += t[k];
            ss += s[k];
            ++m;
          }
        const std::size_t k2 = static_cast<std::size_t>(y) * static_cast<std::size_t>(w2) + static_cast<std::size_t>(x);
        t2[k2] = st / m;
        s2[k2] = ss / m;
      }
    t = std::move(t2);
    s = std::move(s2);
    w = w2;
    h = h2;
  }
  return L;
}

PaintSample PaintLayer::sample(glm::dvec2 uv, double omega) const {
  PaintSample out;
  if (texels.empty() || uv.x < lo.x || uv.y < lo.y || uv.x > hi.x || uv.y > hi.y) return out;
  const glm::dvec2 tpm = texels_per_metre();
  const double rho = std::max(omega * std::max(tpm.x, tpm.y), 1.0);
  const double level = std::clamp(std::log2(rho), 0.0, static_cast<double>(levels() - 1));
  const int k0 = static_cast<int>(std::floor(level));
  const int k1 = std::min(k0 + 1, levels() - 1);
  const double fl = level - k0;
  const double fu = (hi.x - uv.x) / (hi.x - lo.x), fv = (hi.y - uv.y) / (hi.y - lo.y);  // seen from inside
  const auto bilinear = [&](int k) {
    const int w = widths[static_cast<std::size_t>(k)], h = heights[static_cast<std::size_t>(k)];
    const double x = fu * w - 0.5, y = fv * h - 0.5;
    const double x0 = std::floor(x), y0 = std::floor(y);
    const double tx = x - x0, ty = y - y0;
    const auto at = [&](double xi, double yi) {
      const int cx = std::clamp(static_cast<int>(xi), 0, w - 1), cy = std::clamp(static_cast<int>(yi), 0, h - 1);
      return texels[offsets[static_cast<std::size_t>(k)] + static_cast<std::uint32_t>(cy * w + cx)];
    };
    const std::uint32_t a = at(x0, y0), b = at(x0 + 1, y0), c = at(x0, y0 + 1), d = at(x0 + 1, y0 + 1);
    const auto mix2 = [&](double va, double vb, double vc, double vd) {
      const double lo_ = va + (vb - va) * tx, hi_ = vc + (vd - vc) * tx;
      return lo_ + (hi_ - lo_) * ty;
    };
    return PaintSample{mix2(unpack_c(a), unpack_c(b), unpack_c(c), unpack_c(d)),
                       mix2(unpack_s(a), unpack_s(b), unpack_s(c), unpack_s(d))};
  };
  const PaintSample p0 = bilinear(k0), p1 = bilinear(k1);
  out.coverage = p0.coverage + (p1.coverage - p0.coverage) * fl;
  out.stain = p0.stain + (p1.stain - p0.stain) * fl;
  return out;
}

namespace {

constexpr std::size_t kPaintFileLimit = std::size_t{1} << 30;

// The file's bytes, at most `limit` of them (InputError naming the user's path where it is missing or
// larger).
std::vector<unsigned char> read_paint_bytes(const std::filesystem::path& path, const std::string& where, std::size_t limit) {
  const std::string name = clip_for_message(path.string());
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(where + " '" + name + "' not found or unreadable");
  std::vector<unsigned char> bytes;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    bytes.insert(bytes.end(), buffer, buffer + in.gcount());
    if (bytes.size() > limit) break;
  }
  if (limit == kPaintFileLimit && bytes.size() > limit) throw InputError(where + " '" + name + "' is larger than 1 GiB");
  return bytes;
}

// The header checks on `bytes` (the whole file, or its start): a PNG of at most kMaxPaintTexels.
void check_paint_header(const std::vector<unsigned char>& bytes, const std::filesystem::path& path, const std::string& where,
                        int& w, int& h, int& channels) {
  const std::string name = clip_for_message(path.string());
  static constexpr unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() < 8 || !std::equal(kSignature, kSignature + 8, bytes.begin()))
    throw InputError(where + " '" + name + "' is not a PNG image (it does not start with the PNG signature)");
  if (!stbi_info_from_memory(bytes.data(), static_cast<int>(bytes.size()), &w, &h, &channels))
    throw InputError(where + " '" + name + "' is not a PNG image (" + stbi_failure_reason() + ")");
  if (static_cast<std::int64_t>(w) * h > kMaxPaintTexels)
    throw InputError(where + " '" + name + "' has " + std::to_string(w) + "x" + std::to_string(h) +
                     " pixels, more than " + std::to_string(kMaxPaintTexels) + "");
}

}  // namespace

void check_paint_png(const std::filesystem::path& path, const std::string& where) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > kPaintFileLimit)
    throw InputError(where + " '" + clip_for_message(path.string()) + "' is larger than 1 GiB");
  int w = 0, h = 0, channels = 0;
  check_paint_header(read_paint_bytes(path, where, 1 << 16), path, where, w, h, channels);  // IHDR is at byte 16
}

PaintSource::PaintSource(std::filesystem::path file, glm::dvec2 lo, glm::dvec2 hi, std::string where)
    : file_(std::move(file)), summary_("PNG image") {
  check_paint_png(file_, where);
  make_ = [path = file_, lo, hi, where = std::move(where)] { return load_paint_png(path, lo, hi, where); };
}

PaintSource::PaintSource(std::filesystem::path file, std::function<PaintLayer()> make, std::string summary)
    : file_(std::move(file)), summary_(std::move(summary)), make_(std::move(make)) {
  VITRAIL_CHECK(make_);
}

PaintSource::PaintSource(PaintLayer layer) : file_(layer.file), summary_("in memory"), layer_(std::make_unique<const PaintLayer>(std::move(layer))) {
  std::call_once(once_, [] {});
}

const PaintLayer& PaintSource::layer() const {
  std::call_once(once_, [&] { layer_ = std::make_unique<const PaintLayer>(make_()); });
  return *layer_;
}

PaintLayer load_paint_png(const std::filesystem::path& path, glm::dvec2 lo, glm::dvec2 hi, const std::string& where) {
  const std::string name = clip_for_message(path.string());
  const std::vector<unsigned char> bytes = read_paint_bytes(path, where, kPaintFileLimit);
  int w = 0, h = 0, channels = 0;
  check_paint_header(bytes, path, where, w, h, channels);
  const int len = static_cast<int>(bytes.size());
  const bool wide = stbi_is_16_bit_from_memory(bytes.data(), len) != 0;
  const int want = channels <= 2 ? 2 : 4;  // grey + alpha, or RGBA
  std::vector<double> px;
  if (wide) {
    stbi_us* data = stbi_load_16_from_memory(bytes.data(), len, &w, &h, &channels, want);
    if (!data) throw InputError(where + " '" + name + "' does not decode (" + stbi_failure_reason() + ")");
    px.assign(data, data + static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * static_cast<std::size_t>(want));
    for (double& v : px) v /= 65535.0;
    stbi_image_free(data);
  } else {
    stbi_uc* data = stbi_load_from_memory(bytes.data(), len, &w, &h, &channels, want);
    if (!data) throw InputError(where + " '" + name + "' does not decode (" + stbi_failure_reason() + ")");
    px.assign(data, data + static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * static_cast<std::size_t>(want));
    for (double& v : px) v /= 255.0;
    stbi_image_free(data);
  }
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  std::vector<double> c(n), s(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double* p = &px[k * static_cast<std::size_t>(want)];
    if (want == 2) {
      c[k] = (1 - p[0]) * p[1];
      s[k] = 0;
    } else {
      const PaintSample paint = paint_of_colour(p[0], p[1], p[2]);
      c[k] = paint.coverage * p[3];
      s[k] = paint.stain * p[3];
    }
  }
  PaintLayer L = make_paint_layer(w, h, c, s, lo, hi);
  L.file = path;
  return L;
}

}  // namespace vitrail
