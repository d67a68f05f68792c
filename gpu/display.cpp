#include "gpu/display.h"

#include <algorithm>
#include <cmath>

#include "core/spectrum.h"

namespace vitrail::gpu {

Display::Display() : program_(Program::embedded({"display.vert", "display.frag"})) {}

void Display::draw(const Framebuffer& frame, const PixelRect& target, double exposure_ev) const {
  const int w = std::min(target.width, frame.width()), h = std::min(target.height, frame.height());
  if (w <= 0 || h <= 0) return;
  glViewport(target.x, target.y, w, h);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  program_.use();
  glUniform2i(0, target.x, target.y);
  glUniform1f(1, static_cast<float>(kMaxLuminousEfficacy * std::exp2(exposure_ev)));
  glBindTextureUnit(0, frame.color_texture());
  empty_.bind();
  glDrawArrays(GL_TRIANGLES, 0, 3);
  check_gl("Display::draw");
}

}  // namespace vitrail::gpu
