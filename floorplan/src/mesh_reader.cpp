#include "fpx/floorplan/mesh_reader.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "fpx/geometry/input_error.hpp"

namespace fpx::floorplan {

using geometry::TextureClass;
using geometry::TriangleMesh;

TriangleMesh read_mesh(const std::string& path, TextureClass default_texture) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".obj") return read_obj(path, default_texture);
  if (ext == ".ply") return read_ply(path, default_texture);
  throw geometry::InputError(path, "a world mesh must be .ply or .obj");
}

}  // namespace fpx::floorplan
