// Prints gpu::shader_constants(), the #define lines the C++ side inserts after every shader's #version
// line, so that glslang_check.cmake validates each stage file as the renderer assembles it.
#include <cstdio>

#include "gpu/shader_defines.h"

int main() {
  std::fputs(vitrail::gpu::shader_constants().c_str(), stdout);
  return 0;
}
