#include "core/data_path.h"

#include <cstdlib>
#include <system_error>

#include "core/error.h"

namespace vitrail {

namespace {

// The installed data folder beside an installed executable: <prefix>/bin/vitrail finds
// <prefix>/share/vitrail/data (VITRAIL_INSTALL_DATA_REL, from CMake's GNUInstallDirs). Empty when
// this executable is not installed (a build tree has no such folder next to it).
std::filesystem::path installed_data_dir() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  const std::filesystem::path candidate = (exe.parent_path() / VITRAIL_INSTALL_DATA_REL).lexically_normal();
  if (std::filesystem::is_directory(candidate / "scenes", ec)) return candidate;
  return {};
}

}  // namespace

std::filesystem::path data_dir() {
  if (const char* env = std::getenv("VITRAIL_DATA_DIR"); env && *env) return env;
  static const std::filesystem::path installed = installed_data_dir();
  if (!installed.empty()) return installed;
  return VITRAIL_SOURCE_DATA_DIR;
}

std::filesystem::path data_file(std::string_view relative) {
  const std::filesystem::path p = data_dir() / relative;
  if (!std::filesystem::exists(p))
    throw InputError(p.string() + ": data file not found (set VITRAIL_DATA_DIR to vitrail's data/ folder)");
  return p;
}

}  // namespace vitrail
