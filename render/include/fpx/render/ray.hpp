#pragma once
// Value types of the ray-casting API: rays, hits and segments in world
// coordinates. Single precision, because that is what the BVH traverses; at
// 40 m from the origin a float resolves ~4 um, far below any sensor noise.

#include <Eigen/Core>
#include <cstdint>
#include <limits>

#include "fpx/geometry/triangle_mesh.hpp"

namespace fpx::render {

struct Ray {
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();      ///< [m], world frame
  Eigen::Vector3f direction = Eigen::Vector3f::UnitX();  ///< unit vector, world frame
  /// Farthest accepted hit [m]. The hit distance is in units of |direction|, so
  /// it is metres only for a unit direction (that is the contract).
  float t_max = std::numeric_limits<float>::infinity();
};

struct Hit {
  static constexpr std::uint32_t kNoTriangle = std::numeric_limits<std::uint32_t>::max();

  float distance = std::numeric_limits<float>::infinity();  ///< [m] along the ray; +inf: no hit
  std::uint32_t triangle =
      kNoTriangle;  ///< index into TriangleMesh::triangles; kNoTriangle: no hit
  geometry::TextureClass texture = geometry::TextureClass::kUntextured;  ///< of the hit triangle
  std::uint8_t surface = 0;  ///< TriangleMesh::SurfaceKind of the hit triangle

  bool valid() const { return triangle != kNoTriangle; }
};

/// A straight segment for visibility (occlusion) queries.
struct Segment {
  Eigen::Vector3f from = Eigen::Vector3f::Zero();  ///< [m], world frame
  Eigen::Vector3f to = Eigen::Vector3f::Zero();    ///< [m], world frame
};

}  // namespace fpx::render
