// tinyobjloader compiled from its header for the fuzz build (tests/fuzz/deps.cmake): the same code as
// Debian's libtinyobjloader.so, with the fuzz instrumentation.
#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>
