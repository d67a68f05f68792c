#include "tests/support/png_decode.h"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wimplicit-fallthrough"
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#include <stb/stb_image.h>
#pragma GCC diagnostic pop

namespace vitrail::testing {

DecodedPng decode_png(const std::filesystem::path& path) {
  DecodedPng out;
  unsigned char* data = stbi_load(path.c_str(), &out.width, &out.height, &out.channels, 3);
  if (data == nullptr) return {};
  out.rgb.assign(data, data + static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height) * 3);
  stbi_image_free(data);
  return out;
}

}  // namespace vitrail::testing
