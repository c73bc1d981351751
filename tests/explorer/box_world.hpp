#pragma once
// Analytic test world: an axis-aligned room (free inside) with solid
// axis-aligned boxes in it. Gives the mesh to sample landmarks on and an exact
// LineOfSight (segment/slab tests), independent of render/.

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <span>
#include <vector>

#include "fpx/explorer/sim/landmarks_observation.hpp"
#include "fpx/geometry/triangle_mesh.hpp"

namespace fpx::test {

struct Box {
  Eigen::Vector3d lo;
  Eigen::Vector3d hi;
};

/// Adds the 6 faces of `box` as 12 triangles whose normals point outwards
/// (solid box) or inwards (room interior).
inline void add_box_faces(geometry::TriangleMesh& mesh, const Box& box, bool inward,
                          geometry::TextureClass walls, geometry::TextureClass floor_ceiling) {
  using geometry::TriangleMesh;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      std::array<Eigen::Vector3d, 4> q;
      for (int k = 0; k < 4; ++k) {
        Eigen::Vector3d p;
        p(axis) = side ? box.hi(axis) : box.lo(axis);
        p(u) = (k == 1 || k == 2) ? box.hi(u) : box.lo(u);
        p(v) = (k >= 2) ? box.hi(v) : box.lo(v);
        q[std::size_t(k)] = p;
      }
      Eigen::Vector3d want = Eigen::Vector3d::Zero();
      want(axis) = side ? 1.0 : -1.0;
      if (inward) want = -want;
      const bool flip = (q[1] - q[0]).cross(q[2] - q[0]).dot(want) < 0.0;
      std::array<std::size_t, 4> id;
      for (int k = 0; k < 4; ++k) id[std::size_t(k)] = mesh.add_vertex(q[std::size_t(k)]);
      const bool horizontal = axis == 2;
      const auto tex = horizontal ? floor_ceiling : walls;
      const auto kind = horizontal
                            ? (side == inward ? TriangleMesh::kFloor : TriangleMesh::kCeiling)
                            : (inward ? TriangleMesh::kWall : TriangleMesh::kObstacle);
      if (!flip) {
        mesh.add_triangle(id[0], id[1], id[2], tex, kind);
        mesh.add_triangle(id[0], id[2], id[3], tex, kind);
      } else {
        mesh.add_triangle(id[0], id[2], id[1], tex, kind);
        mesh.add_triangle(id[0], id[3], id[2], tex, kind);
      }
    }
}

/// Exact occlusion against solid boxes (the room walls bound the free space;
/// segments between interior points never cross them).
class BoxLineOfSight : public explorer::LineOfSight {
 public:
  explicit BoxLineOfSight(std::vector<Box> solids) : solids_(std::move(solids)) {}
  void visible(const Eigen::Vector3d& from, std::span<const Eigen::Vector3d> to,
               std::span<std::uint8_t> out) const override {
    for (std::size_t i = 0; i < to.size(); ++i) out[i] = blocked(from, to[i]) ? 0 : 1;
  }
  mutable std::size_t rays = 0;  ///< rays cast (cost counter for tests)

 private:
  bool blocked(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
    ++rays;
    const Eigen::Vector3d d = b - a;
    for (const Box& box : solids_) {
      // Slab test on t in [0, 1).
      double t0 = 0.0, t1 = 1.0;
      bool miss = false;
      for (int k = 0; k < 3 && !miss; ++k) {
        if (d(k) == 0.0) {
          miss = a(k) < box.lo(k) || a(k) > box.hi(k);
          continue;
        }
        double ta = (box.lo(k) - a(k)) / d(k), tb = (box.hi(k) - a(k)) / d(k);
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
        miss = t0 > t1;
      }
      if (!miss) return true;
    }
    return false;
  }
  std::vector<Box> solids_;
};

}  // namespace fpx::test
