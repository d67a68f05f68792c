#pragma once
// Where vitrail finds its data files (spectra, glasses, scenes, meshes).
#include <filesystem>
#include <string_view>

namespace vitrail {

/// The data directory: $VITRAIL_DATA_DIR if set; else, for an installed vitrail (`cmake --install`),
/// <prefix>/share/vitrail/data beside its <prefix>/bin; else the source tree's data/ this build was
/// configured from (so a build tree works without installing).
std::filesystem::path data_dir();
/// data_dir() / relative; throws InputError naming the path if the file does not exist.
std::filesystem::path data_file(std::string_view relative);

}  // namespace vitrail
