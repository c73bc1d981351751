#include "fpx/floorplan/assets.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <system_error>

namespace fpx::floorplan {

namespace {

// The file of the executable or shared object this function was linked into.
std::filesystem::path this_binary() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&this_binary), &info) != 0 && info.dli_fname &&
      *info.dli_fname) {
    std::error_code ec;
    const std::filesystem::path p = std::filesystem::canonical(info.dli_fname, ec);
    if (!ec) return p;
  }
  std::error_code ec;
  return std::filesystem::read_symlink("/proc/self/exe", ec);
}

}  // namespace

std::filesystem::path assets_dir() {
  if (const char* env = std::getenv("FPX_ASSETS_DIR"); env && *env) return env;
  const std::filesystem::path binary = this_binary();
  const std::filesystem::path relative = std::filesystem::path("share") / "fpx" / "assets";
  if (binary.empty()) return relative;  // relative to the working directory
  std::error_code ec;
  for (std::filesystem::path dir = binary.parent_path(); !dir.empty(); dir = dir.parent_path()) {
    if (std::filesystem::is_directory(dir / relative, ec)) return dir / relative;
    if (dir == dir.root_path()) break;
  }
  // None found: where the program's own prefix would have it.
  return binary.parent_path().parent_path() / relative;
}

}  // namespace fpx::floorplan
