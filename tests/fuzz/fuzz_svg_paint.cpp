// libFuzzer harness (SVG paint layers: core/svg_paint.h parse_svg_paint, then rasterise_svg_paint of what
// it read, through core/svg_document.h and core/svg_path.h, Clipper's offset and clipping and the
// exact-area accumulation). The layer is 0.1 m × 0.1 m at 2 mm texels (2 500 texels), so any drawing the
// input can hold rasterises quickly. vitrail::InputError is the expected answer to bad input; anything
// else (another exception, a sanitizer report, a crash, a hang) is a finding. docs/fuzzing.md.
#include <cstddef>
#include <cstdint>

#include "core/error.h"
#include "core/svg_paint.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const vitrail::SvgPaintDrawing d = vitrail::parse_svg_paint(vitrail::fuzz::text(data, size), "fuzz.svg", {-0.05, -0.05}, {0.05, 0.05}, 0.002);
    const vitrail::PaintLayer L = vitrail::rasterise_svg_paint(d);
    // Source-over of values in [0, 1] stays in [0, 1]: the means say so.
    if (!(L.mean_coverage >= 0 && L.mean_coverage <= 1 && L.mean_stain >= 0 && L.mean_stain <= 1)) __builtin_trap();
  } catch (const vitrail::InputError&) {
  }
  return 0;
}
