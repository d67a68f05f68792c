#pragma once
// The display pass: a rendered frame (gpu/gl.h Framebuffer, RGBA32F radiance) drawn into a rectangle of
// the window through core/tone_map.h's display transform at an EV100 (core/exposure.h), exactly as
// `vitrail render` writes its PNGs, one texel per window pixel. What the GUI's viewport shows (docs/gui.md).
#include "core/chromatic_adaptation.h"
#include "core/false_color.h"
#include "core/glare.h"
#include "gpu/gl.h"
#include "gpu/glare_pass.h"

#include <memory>

namespace vitrail::gpu {

/// A rectangle of the default framebuffer in GL window pixels: (x, y) is its lower-left corner.
struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;
};

class Display {
public:
  /// Needs a current GL 4.5 context.
  Display();
  /// Draws `frame` 1:1 into `target` of the framebuffer bound now (frame.width × frame.height pixels;
  /// the rectangle is clipped to the frame), exposed at ev100, adapted by `adaptation` first as write_png
  /// does (core/chromatic_adaptation.h), with the eye's glare first when `glare` is given (core/glare.h,
  /// gpu/glare_pass.h: as the PNG writer's callers apply it). Leaves depth test, culling and blending off
  /// and the framebuffer bound now bound.
  void draw(const Framebuffer& frame, const PixelRect& target, double ev100, const Adaptation& adaptation = {},
            const GlareKernel* glare = nullptr) const;
  /// The same rectangle in false colour on `scale` (core/false_color.h; the legend is the caller's).
  void draw_false_color(const Framebuffer& frame, const PixelRect& target, const FalseColorScale& scale) const;

private:
  void draw_rect(const Framebuffer& frame, const PixelRect& target, double ev100, const Adaptation& adaptation,
                 const FalseColorScale* scale, const GlareKernel* glare) const;
  Program program_;
  mutable std::unique_ptr<GlarePass> glare_;  // made on the first draw with glare
  VertexArray empty_;  // core profile: a draw needs a vertex array, even without attributes
};

}  // namespace vitrail::gpu
