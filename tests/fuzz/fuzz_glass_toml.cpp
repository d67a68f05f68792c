// libFuzzer harness (glass definitions: core/glass.h parse_glass_toml). vitrail::InputError is the expected answer to bad input; anything
// else (another exception, a sanitizer report, a crash, a hang) is a finding. docs/fuzzing.md.
#include <cstddef>
#include <cstdint>

#include "core/error.h"
#include "core/glass.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    vitrail::parse_glass_toml(vitrail::fuzz::text(data, size), "fuzz-glass.toml");
  } catch (const vitrail::InputError&) {
  }
  return 0;
}
