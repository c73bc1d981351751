#pragma once
// Where fpx's built-in environments, plans and planner presets live.

#include <filesystem>

namespace fpx::floorplan {

/// The assets folder: FPX_ASSETS_DIR when set, else share/fpx/assets beside the
/// running executable's directory (<prefix>/bin/fpx reads <prefix>/share/fpx/assets;
/// the build tree has the same layout, its share/fpx/assets a link to the sources).
/// The folder may not exist; callers report what they looked for.
std::filesystem::path assets_dir();

}  // namespace fpx::floorplan
