// libFuzzer harness (EnergyPlus weather files: core/epw.h EpwFile::parse). vitrail::InputError is the expected
// answer to bad input; anything else (another exception, a sanitizer report, a crash, a hang) is a finding.
// docs/fuzzing.md. A file that parses is also interpolated at a few instants.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/epw.h"
#include "core/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const vitrail::EpwFile f = vitrail::EpwFile::parse(text, "fuzz.epw");
    for (const char* t : {"2026-01-01T00:10Z", "2026-06-21T12:30Z", "2028-02-29T23:59Z", "2026-12-31T23:59Z"})
      (void)f.at(vitrail::parse_iso8601(t, vitrail::Zone::utc()));
  } catch (const vitrail::InputError&) {
  }
  return 0;
}
