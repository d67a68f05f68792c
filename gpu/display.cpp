#include "gpu/display.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/error.h"
#include "core/exposure.h"
#include "core/spectrum.h"
#include "core/tone_map.h"
#include "gpu/shader_defines.h"
#include "vitrail/shaders.h"

namespace vitrail::gpu {

namespace {
Program display_program() {
  const Shader vert = Shader::embedded("display.vert");
  // The curve's constants come from core/tone_map.h, so the CPU and the GPU cannot drift apart;
  // "#line 2" keeps the compiler's line numbers those of the file.
  const Shader frag(GL_FRAGMENT_SHADER,
                    shader_with_prelude(shaders::shader_source("display.frag"),
                                        tone_map_shader_defines() + false_color_shader_defines() + shader_constants() +
                                            "#line 2\n"),
                    "display.frag");
  return Program({std::cref(vert), std::cref(frag)});
}
}  // namespace

Display::Display() : program_(display_program()) {}

void Display::draw(const Framebuffer& frame, const PixelRect& target, double ev100, const Adaptation& adaptation,
                   const GlareKernel* glare) const {
  draw_rect(frame, target, ev100, adaptation, nullptr, glare);
}

void Display::draw_false_color(const Framebuffer& frame, const PixelRect& target, const FalseColorScale& scale) const {
  draw_rect(frame, target, 0.0, Adaptation{}, &scale, nullptr);
}

void Display::draw_rect(const Framebuffer& frame, const PixelRect& target, double ev100, const Adaptation& adaptation,
                        const FalseColorScale* scale, const GlareKernel* glare) const {
  const int w = std::min(target.width, frame.width()), h = std::min(target.height, frame.height());
  if (w <= 0 || h <= 0) return;
  GLuint shown = frame.color_texture();
  if (glare) {
    GLint bound = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &bound);
    if (!glare_) glare_ = std::make_unique<GlarePass>();
    shown = glare_->apply(shown, frame.width(), frame.height(), *glare);
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(bound));
  }
  glViewport(target.x, target.y, w, h);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  program_.use();
  glUniform2i(display_uniform::kOrigin, target.x, target.y);
  glUniform1f(display_uniform::kScale, static_cast<float>(kMaxLuminousEfficacy / saturation_luminance(ev100)));
  const bool adapted = !adaptation.identity();
  glUniform1i(display_uniform::kAdapted, adapted ? 1 : 0);
  if (adapted) {
    float m[9];  // column-major: m[3 c + r] = row r, column c
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) m[3 * c + r] = static_cast<float>(adaptation.m[r][c]);
    glUniformMatrix3fv(display_uniform::kAdapt, 1, GL_FALSE, m);
  }
  glUniform1i(display_uniform::kFcBands, scale ? scale->bands() : 0);
  if (scale) {
    VITRAIL_CHECK(scale->bands() <= kMaxFalseColorBands);
    glUniform1f(display_uniform::kFcLogMin, static_cast<float>(std::log10(scale->min_cd_m2())));
    glUniform1f(display_uniform::kFcPerDecade, static_cast<float>(scale->bands_per_decade));
    glUniform1f(display_uniform::kFcEfficacy, static_cast<float>(kMaxLuminousEfficacy));
    std::vector<float> table;
    for (int b = 0; b < scale->bands(); ++b)
      for (std::uint8_t c : false_color_band_rgb8(b, *scale)) table.push_back(static_cast<float>(c) / 255.0f);
    glUniform3fv(display_uniform::kFcTable, scale->bands(), table.data());
  }
  glBindTextureUnit(0, shown);
  empty_.bind();
  glDrawArrays(GL_TRIANGLES, 0, 3);
  check_gl("Display::draw");
}

}  // namespace vitrail::gpu
