#include "core/glare.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.h"
#include "core/text.h"

namespace vitrail {

namespace {

constexpr double kDeg = std::numbers::pi / 180;

/// c of c/θ² per steradian, θ in radians.
double spread_constant(double age_years) { return 10 * (1 + std::pow(age_years / 70, 4)) * kDeg * kDeg; }

/// One level of the pyramid: 3 floats a texel.
struct Level {
  int width = 0, height = 0;
  std::vector<float> rgb;
  float at(int x, int y, int c) const {
    if (x < 0 || y < 0 || x >= width || y >= height) return 0.0f;
    return rgb[(static_cast<std::size_t>(y) * width + x) * 3 + c];
  }
};

/// The next level: each texel the separable [1 3 3 1]/8 of the four pixels about its centre (texels past
/// the edge black). Unlike a 2 × 2 box it keeps a source's centroid exactly at every level (the box
/// moves it to its texel's centre, up to half a texel), so the veil stays centred on its window.
Level half(const Level& in) {
  constexpr float w[4] = {0.125f, 0.375f, 0.375f, 0.125f};
  Level rows{(in.width + 1) / 2, in.height, {}};
  rows.rgb.resize(static_cast<std::size_t>(rows.width) * rows.height * 3);
  for (int y = 0; y < rows.height; ++y)
    for (int x = 0; x < rows.width; ++x)
      for (int c = 0; c < 3; ++c) {
        float s = 0;
        for (int i = 0; i < 4; ++i) s += w[i] * in.at(2 * x - 1 + i, y, c);
        rows.rgb[(static_cast<std::size_t>(y) * rows.width + x) * 3 + c] = s;
      }
  Level out{rows.width, (in.height + 1) / 2, {}};
  out.rgb.resize(static_cast<std::size_t>(out.width) * out.height * 3);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x)
      for (int c = 0; c < 3; ++c) {
        float s = 0;
        for (int i = 0; i < 4; ++i) s += w[i] * rows.at(x, 2 * y - 1 + i, c);
        out.rgb[(static_cast<std::size_t>(y) * out.width + x) * 3 + c] = s;
      }
  return out;
}

/// One pass of the separable blur, along x (dx = 1) or y.
Level blur(const Level& in, const std::vector<float>& w, bool along_x) {
  const int r = static_cast<int>(w.size() / 2);
  Level out{in.width, in.height, std::vector<float>(in.rgb.size())};
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x)
      for (int c = 0; c < 3; ++c) {
        float s = 0;
        for (int i = -r; i <= r; ++i) s += w[i + r] * (along_x ? in.at(x + i, y, c) : in.at(x, y + i, c));
        out.rgb[(static_cast<std::size_t>(y) * in.width + x) * 3 + c] = s;
      }
  return out;
}

float clean(float v) { return std::isfinite(v) && v > 0 ? v : 0.0f; }

}  // namespace

std::optional<double> parse_glare(std::string_view text) {
  if (text == "on") return kGlareDefaultAge;
  if (text == "off") return std::nullopt;
  const std::optional<double> age = parse_double(text);
  if (!age || !(*age >= 1 && *age <= 100))
    throw InputError("--glare '" + std::string(text) + "': expected on, off or the observer's age in years (1-100)");
  return *age;
}

std::string glare_to_string(std::optional<double> age_years) {
  if (!age_years) return "off";
  if (*age_years == kGlareDefaultAge) return "on";
  return round_trip(*age_years);
}

double glare_spread(double theta_deg, double age_years) {
  return 10 * (1 + std::pow(age_years / 70, 4)) / (theta_deg * theta_deg);
}

double pixel_pitch_deg(double fov_deg, int height) {
  VITRAIL_CHECK(height > 0 && fov_deg > 0 && fov_deg < 180);
  return std::atan(2 * std::tan(0.5 * fov_deg * kDeg) / height) / kDeg;
}

std::vector<float> glare_taps(const GlareOctave& o) {
  std::vector<double> w(2 * o.radius + 1);
  double sum = 0;
  for (int i = -o.radius; i <= o.radius; ++i) sum += w[i + o.radius] = std::exp(-0.5 * i * i / (o.level_sigma * o.level_sigma));
  std::vector<float> out;
  for (double v : w) out.push_back(static_cast<float>(v / sum));
  return out;
}

GlareKernel glare_kernel(double pixel_deg, double age_years, double min_texels) {
  VITRAIL_CHECK(pixel_deg > 0 && min_texels >= 1);
  GlareKernel k;
  const double w = 2 * std::numbers::pi * spread_constant(age_years) * std::numbers::ln2;
  for (int i = 0; i < kGlareOctaves; ++i) {
    GlareOctave o;
    o.sigma_px = kGlareSigma0Deg * std::ldexp(1.0, i) / pixel_deg;
    o.weight = w;
    // The coarsest level where σ spans a texel; its pyramid (each [1 3 3 1]/8 step at texel t adds
    // 0.75 t²: (4^m − 1)/4 pixels² in all) and the way back up (a bilinear step from texel 2^j to 2^(j−1)
    // is a tent of half-width 2^j: Σ 4^j/6 = (4^(m+1) − 4)/18) are taken out of σ².
    while (o.sigma_px / std::ldexp(1.0, o.level + 1) >= min_texels) ++o.level;
    const double texel2 = std::ldexp(1.0, 2 * o.level);
    const double spread = (texel2 - 1) / 4 + (4 * texel2 - 4) / 18;
    o.level_sigma = std::sqrt(std::max(o.sigma_px * o.sigma_px - spread, 0.25 * texel2) / texel2);
    o.radius = static_cast<int>(std::ceil(3 * o.level_sigma));
    k.scattered += w;
    k.octaves.push_back(o);
  }
  return k;
}

GlareKernel view_glare_kernel(double fov_deg, int height, double age_years) {
  return glare_kernel(pixel_pitch_deg(fov_deg, height), age_years);
}

void apply_glare(std::span<float> rgb, int width, int height, const GlareKernel& kernel) {
  VITRAIL_CHECK(width > 0 && height > 0);
  VITRAIL_CHECK_OP(rgb.size(), ==, static_cast<std::size_t>(width) * height * 3);
  int top = 0;
  for (const GlareOctave& o : kernel.octaves) top = std::max(top, o.level);
  std::vector<Level> pyramid{{width, height, std::vector<float>(rgb.size())}};
  std::transform(rgb.begin(), rgb.end(), pyramid[0].rgb.begin(), clean);
  for (int m = 1; m <= top; ++m) pyramid.push_back(half(pyramid.back()));
  std::vector<Level> blurred;
  for (const GlareOctave& o : kernel.octaves) {
    const std::vector<float> w = glare_taps(o);
    blurred.push_back(blur(blur(pyramid[o.level], w, true), w, false));
  }
  // Coarse to fine: the sum at level m is the one at m + 1 brought up by bilinear interpolation between
  // texel centres ((x + 0.5)/2 − 0.5 texels there), plus each octave blurred at m times its weight.
  // Level 0's is the veil.
  Level sum;
  for (int m = top; m >= 0; --m) {
    Level next{pyramid[m].width, pyramid[m].height, std::vector<float>(pyramid[m].rgb.size())};
    for (int y = 0; y < next.height; ++y) {
      const float fy = (static_cast<float>(y) + 0.5f) * 0.5f - 0.5f;
      const int y0 = static_cast<int>(std::floor(fy));
      const float ty = fy - static_cast<float>(y0);
      for (int x = 0; x < next.width; ++x) {
        const float fx = (static_cast<float>(x) + 0.5f) * 0.5f - 0.5f;
        const int x0 = static_cast<int>(std::floor(fx));
        const float tx = fx - static_cast<float>(x0);
        for (int c = 0; c < 3; ++c) {
          float v = 0.0f;
          if (m < top) {
            const float a = sum.at(x0, y0, c) + tx * (sum.at(x0 + 1, y0, c) - sum.at(x0, y0, c));
            const float b = sum.at(x0, y0 + 1, c) + tx * (sum.at(x0 + 1, y0 + 1, c) - sum.at(x0, y0 + 1, c));
            v = a + ty * (b - a);
          }
          for (std::size_t k = 0; k < kernel.octaves.size(); ++k)
            if (kernel.octaves[k].level == m) v += static_cast<float>(kernel.octaves[k].weight) * blurred[k].at(x, y, c);
          next.rgb[(static_cast<std::size_t>(y) * next.width + x) * 3 + c] = v;
        }
      }
    }
    sum = std::move(next);
  }
  const float keep = static_cast<float>(1 - kernel.scattered);
  for (std::size_t i = 0; i < rgb.size(); ++i)
    if (std::isfinite(rgb[i])) rgb[i] = keep * rgb[i] + sum.rgb[i];
}

}  // namespace vitrail
