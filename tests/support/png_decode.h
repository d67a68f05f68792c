#pragma once
// PNG decoding for the tests (stb_image): what a viewer would see of vitrail's PNG outputs.
#include <filesystem>
#include <vector>

namespace vitrail::testing {

struct DecodedPng {
  int width = 0, height = 0;
  int channels = 0;                ///< the file's own channel count (rgb is always 3 a pixel)
  std::vector<unsigned char> rgb;  ///< rows top to bottom, 3 bytes a pixel; empty when the file did not decode
};

DecodedPng decode_png(const std::filesystem::path& path);

}  // namespace vitrail::testing
