// libFuzzer harness (Wavefront OBJ meshes: core/mesh.h load_obj, with tinyobjloader). vitrail::InputError is the expected answer to bad input; anything
// else (another exception, a sanitizer report, a crash, a hang) is a finding. docs/fuzzing.md.
#include <cstddef>
#include <cstdint>

#include "core/error.h"
#include "core/mesh.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = vitrail::fuzz::as_file(data, size, ".obj");
  vitrail::MeshTransform transform;
  transform.y_up = size % 2 == 1;
  transform.rotation_deg = 30;
  try {
    vitrail::load_obj(path, transform);
  } catch (const vitrail::InputError&) {
  }
  return 0;
}
