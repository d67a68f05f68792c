#include "gpu/glare_pass.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "gpu/shader_defines.h"
#include "vitrail/shaders.h"

namespace vitrail::gpu {

namespace {

Program glare_program() {
  const Shader vert = Shader::embedded("display.vert");
  const Shader frag(GL_FRAGMENT_SHADER, shader_with_prelude(shaders::shader_source("glare.frag"), shader_constants() + "#line 2\n"),
                    "glare.frag");
  return Program({std::cref(vert), std::cref(frag)});
}

}  // namespace

GlarePass::GlarePass() : program_(glare_program()) {}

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
    pyramid_.clear(), blurred_.clear(), scratch_.clear();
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
  program_.use();
  empty_.bind();
  glUniform1i(glare_uniform::kMode, 0);
  for (int m = 1; m <= top; ++m) {
    glBindTextureUnit(0, level_texture(m - 1));
    glUniform2i(glare_uniform::kSrcSize, size[m - 1].first, size[m - 1].second);
    draw(*pyramid_[m - 1]);
  }
  glUniform1i(glare_uniform::kMode, 1);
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
  glUniform1i(glare_uniform::kMode, 2);
  glUniform2i(glare_uniform::kSrcSize, width, height);
  glUniform1f(glare_uniform::kKeep, static_cast<float>(1 - kernel.scattered));
  glUniform1i(glare_uniform::kOctaves, static_cast<GLint>(kernel.octaves.size()));
  for (std::size_t k = 0; k < kernel.octaves.size(); ++k) {
    const GlareOctave& o = kernel.octaves[k];
    const GLint i = static_cast<GLint>(k);
    glUniform1f(glare_uniform::kWeight + i, static_cast<float>(o.weight));
    glUniform1f(glare_uniform::kScale + i, 1.0f / static_cast<float>(1 << o.level));
    glUniform2i(glare_uniform::kLevelSize + i, size[o.level].first, size[o.level].second);
    glBindTextureUnit(1 + static_cast<GLuint>(k), blurred_[k]->texture());
  }
  glBindTextureUnit(0, color);
  draw(*out_);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  check_gl("GlarePass::apply");
  return out_->texture();
}

std::vector<float> GlarePass::read_rgba() const {
  VITRAIL_CHECK(out_ != nullptr);
  return out_->read_rgba();
}

}  // namespace vitrail::gpu
