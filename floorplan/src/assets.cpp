#include "fpx/floorplan/assets.hpp"

#include <cstdlib>
#include <system_error>

namespace fpx::floorplan {

std::filesystem::path assets_dir() {
  if (const char* env = std::getenv("FPX_ASSETS_DIR"); env && *env) return env;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return "share/fpx/assets";  // no /proc: relative to the working directory
  return exe.parent_path().parent_path() / "share" / "fpx" / "assets";
}

}  // namespace fpx::floorplan
