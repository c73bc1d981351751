#pragma once
// Triangle meshes from files: ASCII PLY (with fpx's own per-face `texture`
// and `surface` properties when present) and Wavefront OBJ (`v`, `f`, and
// fpx's `g <surface>` / `usemtl <texture>`). Polygons are fan-triangulated.

#include <string>

#include "fpx/geometry/triangle_mesh.hpp"

namespace fpx::floorplan {

/// Reads a .ply or .obj mesh; faces without a texture class get
/// `default_texture`, faces without a surface kind are walls. Throws
/// InputError(path, ...) saying what is wrong on a malformed file.
geometry::TriangleMesh read_mesh(const std::string& path, geometry::TextureClass default_texture);

geometry::TriangleMesh read_ply(const std::string& path, geometry::TextureClass default_texture);
geometry::TriangleMesh read_obj(const std::string& path, geometry::TextureClass default_texture);

}  // namespace fpx::floorplan
