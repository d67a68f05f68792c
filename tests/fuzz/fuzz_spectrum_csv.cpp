// libFuzzer harness (spectrum CSV tables: core/spectrum.h read_spectrum_csv). vitrail::InputError is the expected answer to bad input; anything
// else (another exception, a sanitizer report, a crash, a hang) is a finding. docs/fuzzing.md.
#include <cstddef>
#include <cstdint>

#include "core/error.h"
#include "core/spectrum.h"
#include "tests/fuzz/fuzz_support.h"

// The same table read as 1, 2 and 3 value columns (CIE files have 3, reflectances 1).
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = vitrail::fuzz::as_file(data, size, ".csv");
  for (std::size_t columns = 1; columns <= 3; ++columns) {
    try {
      vitrail::read_spectrum_csv(path.string(), columns);
    } catch (const vitrail::InputError&) {
    }
  }
  return 0;
}
