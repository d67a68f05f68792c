// libFuzzer harness (the scene TOML: core/scene.h parse_scene, with toml++ and core/toml_guard.h). vitrail::InputError is the expected answer to bad input; anything
// else (another exception, a sanitizer report, a crash, a hang) is a finding. docs/fuzzing.md.
#include <cstddef>
#include <cstdint>

#include "core/error.h"
#include "core/scene.h"
#include "tests/fuzz/fuzz_support.h"

// The scene stands in tests/scenes/, so its relative mesh paths reach the small test meshes there.
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    vitrail::parse_scene(vitrail::fuzz::text(data, size), std::filesystem::path(VITRAIL_TESTS_DIR) / "scenes" / "fuzz-input.toml");
  } catch (const vitrail::InputError&) {
  }
  return 0;
}
