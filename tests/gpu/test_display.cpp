// The display pass (gpu/display.h, gpu/shaders/display.frag) against the CPU display transform
// (core/tone_map.h) that writes the PNGs: per channel within one 8-bit step over a test image of
// saturated, out-of-gamut, dark, overexposed and non-finite colours.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "core/chromatic_adaptation.h"
#include "core/exposure.h"
#include "core/false_color.h"
#include "core/glass.h"
#include "core/spectrum.h"
#include "core/tone_map.h"
#include "gpu/context.h"
#include "core/glare.h"
#include "gpu/display.h"
#include "gpu/glare_pass.h"
#include "tests/support/glass_colour.h"

namespace vitrail::gpu {
namespace {

class DisplayPass : public ::testing::Test {
protected:
  static void SetUpTestSuite() { context_ = std::make_unique<GlContext>(GlContext::headless()); }
  static void TearDownTestSuite() { context_.reset(); }
  void SetUp() override { context_->make_current(); }
  static inline std::unique_ptr<GlContext> context_;
};

// Photometric colours (cd/m² scale) for an exposure with L_max = l_max.
std::vector<Rgb> test_colours(double l_max) {
  std::vector<Rgb> out;
  // D65 through every bundled glass, 1e-3 .. 1e3 × L_max in luminance.
  for (const Glass& g : bundled_glasses()) {
    const Xyz c = testing::d65_through(g, WavelengthGrid::sampled(32));
    const Rgb rgb = xyz_to_linear_srgb(c);
    for (int i = -24; i <= 24; ++i) {
      const double k = std::pow(10.0, i / 8.0) * l_max / c.y;
      out.push_back({rgb.r * k, rgb.g * k, rgb.b * k});
    }
  }
  // Random colours, negative channels included, 1e-5 .. 1e4 × L_max.
  std::mt19937 random(12);
  std::uniform_real_distribution<double> channel(-0.3, 1.0), decade(-5.0, 4.0);
  for (int i = 0; i < 4000; ++i) {
    const double k = std::pow(10.0, decade(random)) * l_max;
    out.push_back({channel(random) * k, channel(random) * k, channel(random) * k});
  }
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  for (const Rgb& c : {Rgb{0, 0, 0}, Rgb{nan, 0.5, 0.5}, Rgb{inf, 0, 0}, Rgb{-inf, 0.5, 0.5}, Rgb{-1, -1, -1},
                       Rgb{l_max, l_max, l_max}, Rgb{16 * l_max, 16 * l_max, 16 * l_max}})
    out.push_back(c);
  return out;
}

// Draws `frame` with `draw` into an 8-bit target, as a window's default framebuffer, and reads it back (RGBA).
template <class Draw>
std::vector<std::uint8_t> show(const Framebuffer& frame, int w, int h, Draw draw) {
  (void)frame;
  GLuint texture = 0, fbo = 0;
  glCreateTextures(GL_TEXTURE_2D, 1, &texture);
  glTextureStorage2D(texture, 1, GL_RGBA8, w, h);
  glCreateFramebuffers(1, &fbo);
  glNamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT0, texture, 0);
  EXPECT_EQ(glCheckNamedFramebufferStatus(fbo, GL_FRAMEBUFFER), static_cast<GLenum>(GL_FRAMEBUFFER_COMPLETE));
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  const Display display;
  draw(display);
  std::vector<std::uint8_t> shown(4 * static_cast<std::size_t>(w * h));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, shown.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDeleteFramebuffers(1, &fbo);
  glDeleteTextures(1, &texture);
  check_gl("display test");
  return shown;
}

// RGBA float texels of a w × h frame holding the colours as radiance (W m⁻² sr⁻¹), as the renderer's
// frame does: photometric / 683; the rest 0.
std::vector<float> radiance_texels(const std::vector<Rgb>& colours, int w, int h) {
  std::vector<float> texels(4 * static_cast<std::size_t>(w * h), 0.0f);
  for (std::size_t i = 0; i < colours.size(); ++i) {
    texels[4 * i] = static_cast<float>(colours[i].r / kMaxLuminousEfficacy);
    texels[4 * i + 1] = static_cast<float>(colours[i].g / kMaxLuminousEfficacy);
    texels[4 * i + 2] = static_cast<float>(colours[i].b / kMaxLuminousEfficacy);
  }
  return texels;
}

TEST_F(DisplayPass, ShowsWhatThePngWriterWritesWithinOneStep) {
  const double ev100 = 11.3;
  const double l_max = saturation_luminance(ev100);
  const std::vector<Rgb> colours = test_colours(l_max);
  const int w = 128, h = static_cast<int>((colours.size() + w - 1) / w);
  const std::vector<float> texels = radiance_texels(colours, w, h);
  const Framebuffer frame(w, h);
  glTextureSubImage2D(frame.color_texture(), 0, 0, 0, w, h, GL_RGBA, GL_FLOAT, texels.data());

  const std::vector<std::uint8_t> shown = show(frame, w, h, [&](const Display& d) { d.draw(frame, {0, 0, w, h}, ev100); });

  std::size_t off_by_one = 0, lit = 0;
  for (std::size_t i = 0; i < colours.size(); ++i) {
    // The PNG path: app/image_io's frame_image multiplies the radiance by 683 in float.
    const float k = static_cast<float>(kMaxLuminousEfficacy);
    const Rgb photometric{k * texels[4 * i], k * texels[4 * i + 1], k * texels[4 * i + 2]};
    const auto cpu = display_rgb8(photometric, l_max);
    for (int c = 0; c < 3; ++c) {
      const int d = std::abs(int(shown[4 * i + c]) - int(cpu[c]));
      EXPECT_LE(d, 1) << "colour " << i << " (" << colours[i].r << ", " << colours[i].g << ", " << colours[i].b << ") channel " << c;
      off_by_one += d == 1;
      lit += cpu[c] > 0;
    }
  }
  std::printf("[ display  ] %zu colours, %zu lit channels, %zu off by one\n", colours.size(), lit, off_by_one);
  EXPECT_GT(lit, colours.size());        // the image is mostly lit …
  EXPECT_LT(off_by_one, colours.size() / 20);  // … and float and double round alike almost everywhere
}

// With a chromatic adaptation (core/chromatic_adaptation.h: a purple room's light, as St. Vitus's
// December noon), the GPU applies the same matrix before the tone curve as write_png does.
TEST_F(DisplayPass, AdaptedShowsWhatThePngWriterWritesWithinOneStep) {
  const double ev100 = 9.0;
  const double l_max = saturation_luminance(ev100);
  const Adaptation a = adaptation_to_d65({0.33 / 0.28, 1.0, 0.39 / 0.28}, 0.86);
  ASSERT_FALSE(a.identity());
  std::vector<Rgb> colours;
  for (const Rgb& c : test_colours(l_max))
    if (std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b)) colours.push_back(c);
  const int w = 128, h = static_cast<int>((colours.size() + w - 1) / w);
  const std::vector<float> texels = radiance_texels(colours, w, h);
  const Framebuffer frame(w, h);
  glTextureSubImage2D(frame.color_texture(), 0, 0, 0, w, h, GL_RGBA, GL_FLOAT, texels.data());
  const std::vector<std::uint8_t> shown = show(frame, w, h, [&](const Display& d) { d.draw(frame, {0, 0, w, h}, ev100, a); });
  std::size_t changed = 0;
  for (std::size_t i = 0; i < colours.size(); ++i) {
    const float k = static_cast<float>(kMaxLuminousEfficacy);
    const Rgb photometric{k * texels[4 * i], k * texels[4 * i + 1], k * texels[4 * i + 2]};
    const auto cpu = display_rgb8(a.apply(photometric), l_max);
    const auto plain = display_rgb8(photometric, l_max);
    changed += cpu != plain;
    for (int c = 0; c < 3; ++c)
      EXPECT_LE(std::abs(int(shown[4 * i + c]) - int(cpu[c])), 1) << "colour " << i << " channel " << c;
  }
  EXPECT_GT(changed, colours.size() / 2);  // the adaptation does change most pixels
}

// False colour on the GPU shows the band the PNG writer draws (core/false_color.h) for every pixel but
// those within float rounding of a band edge; every band, and below/above the scale, is exercised.
TEST_F(DisplayPass, FalseColourShowsTheCpuBand) {
  FalseColorScale scale;
  scale.max_cd_m2 = 1e4;
  scale.decades = 6;
  scale.bands_per_decade = 2;
  const int w = 256, h = 64;
  std::vector<float> texels(4 * static_cast<std::size_t>(w * h), 0.0f);
  std::vector<double> luminance(static_cast<std::size_t>(w * h));
  std::mt19937 random(5);
  std::uniform_real_distribution<double> decade(-3.5, 4.5), channel(0.05, 1.0);
  for (std::size_t i = 0; i < luminance.size(); ++i) {
    // A colour of luminance L in radiance units (the renderer's frame): photometric / 683.
    const double target = std::pow(10.0, decade(random));
    Rgb c{channel(random), channel(random), channel(random)};
    const double y = kLuma[0] * c.r + kLuma[1] * c.g + kLuma[2] * c.b;
    for (int k = 0; k < 3; ++k) texels[4 * i + k] = static_cast<float>((&c.r)[k] * target / y / kMaxLuminousEfficacy);
    luminance[i] = kMaxLuminousEfficacy * (kLuma[0] * texels[4 * i] + kLuma[1] * texels[4 * i + 1] + kLuma[2] * texels[4 * i + 2]);
  }
  luminance[0] = 0, texels[0] = texels[1] = texels[2] = 0;  // no light: black
  const Framebuffer frame(w, h);
  glTextureSubImage2D(frame.color_texture(), 0, 0, 0, w, h, GL_RGBA, GL_FLOAT, texels.data());
  const auto shown = show(frame, w, h, [&](const Display& d) { d.draw_false_color(frame, {0, 0, w, h}, scale); });
  std::size_t differ = 0, near_edge = 0;
  std::vector<bool> seen(static_cast<std::size_t>(scale.bands() + 2), false);
  for (std::size_t i = 0; i < luminance.size(); ++i) {
    const int band = scale.band(luminance[i]);
    seen[static_cast<std::size_t>(band + 1)] = true;
    const auto cpu = false_color_band_rgb8(band, scale);
    const bool same = shown[4 * i] == cpu[0] && shown[4 * i + 1] == cpu[1] && shown[4 * i + 2] == cpu[2];
    if (same) continue;
    ++differ;
    // Only where float log10 can land on the other side of an edge: within 1e-5 decades of it.
    const double x = scale.bands_per_decade * (std::log10(luminance[i]) - std::log10(scale.min_cd_m2()));
    const bool edge = std::abs(x - std::round(x)) < 1e-5 * scale.bands_per_decade;
    near_edge += edge;
    EXPECT_TRUE(edge) << "pixel " << i << " luminance " << luminance[i] << " band " << band;
  }
  for (std::size_t b = 0; b < seen.size(); ++b) EXPECT_TRUE(seen[b]) << "band " << static_cast<int>(b) - 1 << " not exercised";
  EXPECT_EQ(differ, near_edge);
}

// A frame of a dark room with a sunlit lancet in it, the sun's disk behind one pane, out-of-gamut glass
// and bad pixels: radiance (W m⁻² sr⁻¹), 4 floats a texel, rows top first.
std::vector<float> window_frame(int w, int h) {
  std::vector<float> t(4 * static_cast<std::size_t>(w * h), 0.0f);
  std::mt19937 random(7);
  std::uniform_real_distribution<float> stone(0.005f, 0.02f), glass(0.0f, 3.0f);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float* p = &t[4 * (static_cast<std::size_t>(y) * w + x)];
      const bool lancet = x > w / 3 && x < w / 3 + w / 10 && y > h / 5 && y < 3 * h / 4;
      for (int c = 0; c < 3; ++c) p[c] = lancet ? glass(random) : stone(random);
      if (lancet && (x + y) % 7 == 0) p[0] = -0.3f * p[1];  // cobalt blue's negative red
    }
  const auto at = [&](int x, int y) { return &t[4 * (static_cast<std::size_t>(y) * w + x)]; };
  at(w / 3 + 5, h / 3)[0] = at(w / 3 + 5, h / 3)[1] = at(w / 3 + 5, h / 3)[2] = 2e7f;  // the sun's disk
  at(3, 3)[1] = std::numeric_limits<float>::quiet_NaN();
  at(w - 4, h - 4)[2] = std::numeric_limits<float>::infinity();
  return t;
}

TEST_F(DisplayPass, GlareEqualsTheCpuGlare) {
  // 301 × 173: odd sizes, so every level's [1 3 3 1] and edges are exercised; 0.2° a pixel puts the
  // octaves at levels 0 to 5.
  const int w = 301, h = 173;
  const std::vector<float> texels = window_frame(w, h);
  const GlareKernel kernel = glare_kernel(0.2);
  const FloatTarget frame(w, h);
  frame.upload(texels);
  GlarePass pass;
  pass.apply(frame.texture(), w, h, kernel);
  const std::vector<float> gpu = pass.read_rgba();
  std::vector<float> cpu(3 * static_cast<std::size_t>(w * h));
  for (std::size_t i = 0; i < cpu.size() / 3; ++i)
    for (int c = 0; c < 3; ++c) cpu[3 * i + c] = texels[4 * i + c];
  apply_glare(cpu, w, h, kernel);
  double worst = 0;
  for (std::size_t i = 0; i < cpu.size() / 3; ++i)
    for (int c = 0; c < 3; ++c) {
      const float a = gpu[4 * i + c], b = cpu[3 * i + c];
      if (!std::isfinite(b)) {
        EXPECT_EQ(std::isnan(a), std::isnan(b)) << i;
        continue;
      }
      // Float sums in another order (and fused multiply-adds): relative to the pixel and its veil.
      const double err = std::abs(a - b) / (std::abs(b) + 1e-3);
      worst = std::max(worst, err);
      EXPECT_LT(err, 1e-4) << "pixel " << i % w << "," << i / w << " channel " << c << ": " << a << " vs " << b;
    }
  std::printf("[ glare    ] GPU against CPU, worst relative difference %.2e\n", worst);
  // The veil is there: the stone beside the lancet is lit by it.
  EXPECT_GT(cpu[3 * (static_cast<std::size_t>(h / 2) * w + w / 3 - 10) + 1], 0.05f);
}

TEST_F(DisplayPass, ShowsTheGlareThePngWriterWritesWithinOneStep) {
  const int w = 301, h = 173;
  const std::vector<float> texels = window_frame(w, h);
  const GlareKernel kernel = glare_kernel(0.2);
  const double ev100 = 6.0, l_max = saturation_luminance(ev100);
  const Framebuffer frame(w, h);
  glTextureSubImage2D(frame.color_texture(), 0, 0, 0, w, h, GL_RGBA, GL_FLOAT, texels.data());
  const std::vector<std::uint8_t> shown =
      show(frame, w, h, [&](const Display& d) { d.draw(frame, {0, 0, w, h}, ev100, {}, &kernel); });
  // The PNG path: photometric (× 683 in float), glare, display transform. Rows: the Framebuffer's
  // texels went in bottom-up (GL rows), so the CPU's image is the texels flipped.
  std::vector<float> rgb(3 * static_cast<std::size_t>(w * h));
  const float k = static_cast<float>(kMaxLuminousEfficacy);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c)
        rgb[3 * (static_cast<std::size_t>(h - 1 - y) * w + x) + c] = k * texels[4 * (static_cast<std::size_t>(y) * w + x) + c];
  apply_glare(rgb, w, h, kernel);
  std::size_t lit = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i = static_cast<std::size_t>(h - 1 - y) * w + x, g = static_cast<std::size_t>(y) * w + x;
      const auto cpu = display_rgb8({rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2]}, l_max);
      for (int c = 0; c < 3; ++c) {
        EXPECT_LE(std::abs(int(shown[4 * g + c]) - int(cpu[c])), 1) << "pixel " << x << "," << y << " channel " << c;
        lit += cpu[c] > 0;
      }
    }
  EXPECT_GT(lit, static_cast<std::size_t>(w * h));
}

}  // namespace
}  // namespace vitrail::gpu
