#include "gpu/display.h"

#include <algorithm>
#include <cmath>

#include "core/exposure.h"
#include "core/spectrum.h"
#include "core/tone_map.h"
#include "vitrail/shaders.h"

namespace vitrail::gpu {

namespace {
Program display_program() {
  const Shader vert = Shader::embedded("display.vert");
  // The curve's constants come from core/tone_map.h, so the CPU and the GPU cannot drift apart;
  // "#line 2" keeps the compiler's line numbers those of the file.
  const Shader frag(GL_FRAGMENT_SHADER,
                    shader_with_prelude(shaders::shader_source("display.frag"), tone_map_shader_defines() + "#line 2\n"),
                    "display.frag");
  return Program({std::cref(vert), std::cref(frag)});
}
}  // namespace

Display::Display() : program_(display_program()) {}

void Display::draw(const Framebuffer& frame, const PixelRect& target, double ev100) const {
  const int w = std::min(target.width, frame.width()), h = std::min(target.height, frame.height());
  if (w <= 0 || h <= 0) return;
  glViewport(target.x, target.y, w, h);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  program_.use();
  glUniform2i(0, target.x, target.y);
  glUniform1f(1, static_cast<float>(kMaxLuminousEfficacy / saturation_luminance(ev100)));
  glBindTextureUnit(0, frame.color_texture());
  empty_.bind();
  glDrawArrays(GL_TRIANGLES, 0, 3);
  check_gl("Display::draw");
}

}  // namespace vitrail::gpu
