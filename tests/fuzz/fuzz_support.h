#pragma once
// Shared by the libFuzzer harnesses (tests/fuzz/): the input as text, and as a file for the readers
// that take a path (they are public entry points; the CSV readers keep their signatures when their
// insides change).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include <unistd.h>

namespace vitrail::fuzz {

inline std::string_view text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// Writes the input to one file per process (in /dev/shm where it exists) and returns its path.
inline std::filesystem::path as_file(const std::uint8_t* data, std::size_t size, const std::string& extension) {
  static const std::filesystem::path dir =
      std::filesystem::exists("/dev/shm") ? std::filesystem::path("/dev/shm") : std::filesystem::temp_directory_path();
  const std::filesystem::path path = dir / ("vitrail-fuzz-" + std::to_string(::getpid()) + extension);
  struct Remove {  // when the process exits normally
    std::filesystem::path path;
    ~Remove() {
      std::error_code ec;
      std::filesystem::remove(path, ec);
    }
  };
  static const Remove remove_at_exit{path};
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                                static_cast<std::streamsize>(size));
  return path;
}

}  // namespace vitrail::fuzz
