#include "gpu/glare_pass.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "gpu/shader_defines.h"
#include "vitrail/shaders.h"

namespace vitrail::gpu {

namespace {

/// glare.frag's program for one mode: 0 the pyramid's next level, 1 a blur pass, 2 a step of the sum.
Program glare_program(int mode) {
  const Shader vert = Shader::embedded("display.vert");
  const Shader frag(GL_FRAGMENT_SHADER,
                    shader_with_prelude(shaders::shader_source("glare.frag"), shader_constants() + "#define VITRAIL_GLARE_MODE " +
                                                                                  std::to_string(mode) + "\n#line 2\n"),
                    "glare.frag");
  return Program({std::cref(vert), std::cref(frag)});
}

}  // namespace

GlarePass::GlarePass() : down_(glare_program(0)), blur_(glare_program(1)), sum_(glare_program(2)) {}

void GlarePass::draw(const FloatTarget& target) const {
  target.begin();
  glUniform1i(glare_uniform::kDstHeight, target.height());
  glDrawArrays(GL_TRIANGLES, 0, 3);
}

GLuint GlarePass::apply(GLuint color, int width, int height, const GlareKernel& kernel) {
  VITRAIL_CHECK(width > 0 && height > 0);
  VITRAIL_CHECK(kernel.octaves.size() <= static_cast<std::size_t>(kGlareOctaves));
  int top = 0;
  for (const GlareOctave& o : kernel.octaves) top = std::max(top, o.level);
  if (width != width_ || height != height_) {
    pyramid_.clear(), blurred_.clear(), scratch_.clear(), sums_.clear();
    out_ = std::make_unique<FloatTarget>(width, height);
    width_ = width, height_ = height;
  }
  // The level sizes of core/glare.cpp: ⌈n / 2⌉ per step.
  std::vector<std::pair<int, int>> size{{width, height}};
  for (int m = 1; m <= top; ++m) size.emplace_back((size.back().first + 1) / 2, (size.back().second + 1) / 2);
  while (static_cast<int>(pyramid_.size()) < top)
    pyramid_.push_back(std::make_unique<FloatTarget>(size[pyramid_.size() + 1].first, size[pyramid_.size() + 1].second));
  const auto level_texture = [&](int m) { return m == 0 ? color : pyramid_[m - 1]->texture(); };

  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  empty_.bind();
  down_.use();
  for (int m = 1; m <= top; ++m) {
    glBindTextureUnit(0, level_texture(m - 1));
    glUniform2i(glare_uniform::kSrcSize, size[m - 1].first, size[m - 1].second);
    draw(*pyramid_[m - 1]);
  }
  blur_.use();
  for (std::size_t k = 0; k < kernel.octaves.size(); ++k) {
    const GlareOctave& o = kernel.octaves[k];
    VITRAIL_CHECK(o.radius <= glare_uniform::kGlareMaxRadius);
    const auto [w, h] = size[o.level];
    if (blurred_.size() <= k) blurred_.push_back(nullptr), scratch_.push_back(nullptr);
    if (!blurred_[k] || blurred_[k]->width() != w || blurred_[k]->height() != h) {
      blurred_[k] = std::make_unique<FloatTarget>(w, h);
      scratch_[k] = std::make_unique<FloatTarget>(w, h);
    }
    const std::vector<float> t = glare_taps(o);
    glUniform1fv(glare_uniform::kTaps, static_cast<GLsizei>(t.size()), t.data());
    glUniform1i(glare_uniform::kRadius, o.radius);
    glUniform2i(glare_uniform::kSrcSize, w, h);
    glUniform1i(glare_uniform::kAxis, 0);
    glBindTextureUnit(0, level_texture(o.level));
    draw(*scratch_[k]);
    glUniform1i(glare_uniform::kAxis, 1);
    glBindTextureUnit(0, scratch_[k]->texture());
    draw(*blurred_[k]);
  }
  // The sum, coarse to fine (core/glare.cpp): level m from the sum at m + 1 and the octaves blurred at m.
  sum_.use();
  glUniform1f(glare_uniform::kKeep, static_cast<float>(1 - kernel.scattered));
  glBindTextureUnit(7, color);
  while (static_cast<int>(sums_.size()) < top) sums_.push_back(nullptr);
  for (int m = top; m >= 0; --m) {
    FloatTarget* target = m == 0 ? out_.get() : sums_[m - 1].get();
    if (m > 0 && (!target || target->width() != size[m].first || target->height() != size[m].second)) {
      sums_[m - 1] = std::make_unique<FloatTarget>(size[m].first, size[m].second);
      target = sums_[m - 1].get();
    }
    glUniform1i(glare_uniform::kCoarser, m < top ? 1 : 0);
    if (m < top) {
      glBindTextureUnit(0, sums_[m]->texture());
      glUniform2i(glare_uniform::kSrcSize, size[m + 1].first, size[m + 1].second);
    }
    GLint count = 0;
    for (std::size_t k = 0; k < kernel.octaves.size(); ++k) {
      if (kernel.octaves[k].level != m) continue;
      glUniform1f(glare_uniform::kWeight + count, static_cast<float>(kernel.octaves[k].weight));
      glBindTextureUnit(1 + static_cast<GLuint>(count), blurred_[k]->texture());
      ++count;
    }
    glUniform1i(glare_uniform::kOctaves, count);
    glUniform1i(glare_uniform::kFinal, m == 0 ? 1 : 0);
    draw(*target);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  check_gl("GlarePass::apply");
  return out_->texture();
}

std::vector<float> GlarePass::read_rgba() const {
  VITRAIL_CHECK(out_ != nullptr);
  return out_->read_rgba();
}

}  // namespace vitrail::gpu
