// libFuzzer harness (ISO 8601 times, dates, durations and zone names: core/civil_time.h). vitrail::InputError is the expected answer to bad input; anything
// else (another exception, a sanitizer report, a crash, a hang) is a finding. docs/fuzzing.md.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/civil_time.h"
#include "core/error.h"
#include "tests/fuzz/fuzz_support.h"

// The first line is a zone ("Europe/Prague", "+02:00", "UTC-3"); every further line is read as a
// time in it (each DST choice), a date and a duration, and what parses is formatted back.
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace vitrail;
  std::string_view rest = fuzz::text(data, size);
  const std::size_t end = rest.find('\n');
  Zone zone = Zone::utc();
  try {
    zone = Zone::parse(rest.substr(0, end));
  } catch (const InputError&) {
  }
  rest = end == std::string_view::npos ? std::string_view{} : rest.substr(end + 1);
  while (!rest.empty()) {
    const std::size_t eol = rest.find('\n');
    const std::string_view line = rest.substr(0, eol);
    rest = eol == std::string_view::npos ? std::string_view{} : rest.substr(eol + 1);
    for (const Choose choose : {Choose::error, Choose::earliest, Choose::latest}) {
      try {
        const ParsedTime t = parse_iso8601_with_offset(line, zone, choose);
        (void)format_iso8601(t.instant, zone, 3);
        (void)format_date(local_date(t.instant, zone));
      } catch (const InputError&) {
      }
    }
    try {
      (void)format_date(parse_date(line));
    } catch (const InputError&) {
    }
    try {
      (void)parse_duration(line);
    } catch (const InputError&) {
    }
  }
  return 0;
}
