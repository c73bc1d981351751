#pragma once
// Plan -> 3D triangle mesh of the building: floor, walls with a height,
// ceiling, and raised obstacles (shelves) as prisms with their own heights.
// Every triangle carries a texture class (landmark density later) and a
// surface kind. Normals face the free space.

#include <string>
#include <vector>

#include "fpx/floorplan/plan.hpp"
#include "fpx/geometry/triangle_mesh.hpp"

namespace fpx::floorplan {

/// Walls whose midpoint lies in `box` take `texture`.
struct TextureZone {
  Eigen::AlignedBox2d box;  ///< [m]
  geometry::TextureClass texture = geometry::TextureClass::kTextured;
};

struct ExtrudeConfig {
  double wall_height_m = 3.0;  ///< floor to ceiling [m]
  bool floor = true;           ///< emit the floor
  bool ceiling = true;         ///< emit the ceiling
  geometry::TextureClass wall_texture =
      geometry::TextureClass::kTextured;  ///< walls outside any zone
  geometry::TextureClass floor_texture = geometry::TextureClass::kSparse;
  geometry::TextureClass ceiling_texture = geometry::TextureClass::kSparse;
  geometry::TextureClass obstacle_texture = geometry::TextureClass::kSparse;
  std::vector<TextureZone> texture_zones;  ///< first matching zone wins
};

geometry::TriangleMesh extrude(const Plan& plan, const ExtrudeConfig& config);

/// Writes Wavefront OBJ (one group per surface kind, `usemtl` per texture class).
void write_obj(const geometry::TriangleMesh& mesh, const std::string& path);
/// Writes ASCII PLY with per-face `texture` and `surface` properties.
void write_ply(const geometry::TriangleMesh& mesh, const std::string& path);
/// Writes OBJ or PLY by the file extension; InputError for another extension.
void write_mesh(const geometry::TriangleMesh& mesh, const std::string& path);

const char* to_string(geometry::TextureClass texture);

}  // namespace fpx::floorplan
