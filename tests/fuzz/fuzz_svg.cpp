// libFuzzer harness (SVG window designs: core/svg_design.h parse_svg_design, with core/svg_path.h's
// transform and path grammars and the Clipper pieces). vitrail::InputError is the expected answer to
// bad input; anything else (another exception, a sanitizer report, a crash, a hang) is a finding.
// docs/fuzzing.md.
#include <cstddef>
#include <cstdint>

#include "core/error.h"
#include "core/svg_design.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  vitrail::SvgOptions options;
  options.unit_m = 0.001;  // designs without a physical size still reach the geometry
  options.colors = {{"#ff0000", "copper-ruby"}};
  try {
    vitrail::parse_svg_design(vitrail::fuzz::text(data, size), "fuzz.svg", options);
  } catch (const vitrail::InputError&) {
  }
  return 0;
}
