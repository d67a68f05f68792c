#pragma once
// The eye's disability glare on the GPU (core/glare.h): core/glare.cpp's pyramid, blurs and sum as
// fragment passes into RGBA32F levels (shaders/glare.frag), equal to the CPU to float rounding (test
// GlarePass.EqualsTheCpuGlare). What the GUI's viewport shows through gpu/display.h.
#include <memory>
#include <vector>

#include "core/glare.h"
#include "gpu/gl.h"

namespace vitrail::gpu {

class GlarePass {
public:
  /// Needs a current GL 4.5 context.
  GlarePass();
  /// `color` (an RGBA32F texture of width × height, the frame's radiance) with the kernel's glare, in a
  /// texture this pass owns; valid until the next apply. The levels are kept while the size stays.
  GLuint apply(GLuint color, int width, int height, const GlareKernel& kernel);
  /// The last apply's result, 4 floats a pixel, top row first.
  std::vector<float> read_rgba() const;

private:
  void draw(const FloatTarget& target) const;
  Program down_, blur_, sum_;  // glare.frag's three modes
  VertexArray empty_;
  int width_ = 0, height_ = 0;
  std::vector<std::unique_ptr<FloatTarget>> pyramid_;  // levels 1, 2, … (level 0 is the frame)
  std::vector<std::unique_ptr<FloatTarget>> blurred_, scratch_;  // per octave: its level's size
  std::vector<std::unique_ptr<FloatTarget>> sums_;  // the sum at levels 1, 2, … (level 0's is out_)
  std::unique_ptr<FloatTarget> out_;
};

}  // namespace vitrail::gpu
