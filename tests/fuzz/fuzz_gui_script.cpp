// libFuzzer harness (the GUI's --script files: app/gui_model.h parse_script). vitrail::InputError is the expected answer to bad input; anything
// else (another exception, a sanitizer report, a crash, a hang) is a finding. docs/fuzzing.md.
#include <cstddef>
#include <cstdint>

#include "app/gui_model.h"
#include "core/error.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    vitrail::app::gui::parse_script(vitrail::fuzz::text(data, size), "fuzz-script.txt");
  } catch (const vitrail::InputError&) {
  }
  return 0;
}
