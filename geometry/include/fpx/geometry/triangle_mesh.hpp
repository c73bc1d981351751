#pragma once
// A triangle soup with shared vertices and a texture class per triangle; the
// 3D world that render/ ray-casts and explorer/ samples landmarks on.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace fpx::geometry {

/// Surface texture classes: drive landmark density in the odometry model.
enum class TextureClass : std::uint8_t { kTextured = 0, kSparse = 1, kUntextured = 2 };

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;   ///< [m]
  std::vector<Eigen::Vector3i> triangles;  ///< vertex indices, CCW seen from the free side
  std::vector<TextureClass> texture;       ///< one per triangle
  std::vector<std::uint8_t> surface;       ///< one per triangle, see SurfaceKind

  enum SurfaceKind : std::uint8_t { kFloor = 0, kCeiling = 1, kWall = 2, kObstacle = 3 };

  std::size_t add_vertex(const Eigen::Vector3d& v) {
    vertices.push_back(v);
    return vertices.size() - 1;
  }
  void add_triangle(std::size_t a, std::size_t b, std::size_t c, TextureClass t, SurfaceKind s) {
    triangles.emplace_back(int(a), int(b), int(c));
    texture.push_back(t);
    surface.push_back(s);
  }
  /// Total surface area [m^2].
  double area() const;
};

}  // namespace fpx::geometry
