#pragma once
// Where fpx's built-in environments, plans and planner presets live.

#include <filesystem>

namespace fpx::floorplan {

/// The assets folder: FPX_ASSETS_DIR when set, else share/fpx/assets under the
/// nearest ancestor of the directory of the binary that holds this code: the
/// program (<prefix>/bin/fpx reads <prefix>/share/fpx/assets) or the Python
/// module (<prefix>/lib/python3/dist-packages/fpx*.so reads the same). The
/// build tree has that layout, its share/fpx/assets a link to the sources.
/// The folder may not exist; callers report what they looked for.
std::filesystem::path assets_dir();

}  // namespace fpx::floorplan
