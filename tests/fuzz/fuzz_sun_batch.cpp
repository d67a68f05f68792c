// libFuzzer harness (the batch sun CSV: app/sun_batch.h run_sun_batch). vitrail::InputError is the expected answer to bad input; anything
// else (another exception, a sanitizer report, a crash, a hang) is a finding. docs/fuzzing.md.
#include <cstddef>
#include <cstdint>

#include "app/sun_batch.h"
#include "core/error.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = vitrail::fuzz::as_file(data, size, ".csv");
  try {
    vitrail::app::run_sun_batch(path.string(), size % 2 == 0 ? vitrail::SolarAlgorithm::spa : vitrail::SolarAlgorithm::fast);
  } catch (const vitrail::InputError&) {
  }
  return 0;
}
