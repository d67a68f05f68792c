// libFuzzer harness (measured-transmittance CSV: core/glass.h glass_from_transmittance_csv). vitrail::InputError is the expected answer to bad input; anything
// else (another exception, a sanitizer report, a crash, a hang) is a finding. docs/fuzzing.md.
#include <cstddef>
#include <cstdint>

#include "core/error.h"
#include "core/glass.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = vitrail::fuzz::as_file(data, size, ".csv");
  try {
    vitrail::glass_from_transmittance_csv(path.string(), 3.0);
  } catch (const vitrail::InputError&) {
  }
  return 0;
}
