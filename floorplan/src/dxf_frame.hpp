#pragma once
// Private to the DXF reader: affine maps from drawing, block and object
// coordinates to metres, and the object coordinate system of planar entities.

#include <Eigen/Core>
#include <optional>

#include "dxf_model.hpp"
#include "fpx/geometry/polygon.hpp"

namespace fpx::floorplan::dxf {

/// p -> linear * p + offset: drawing (or block, or object) coordinates to metres.
struct Transform {
  Eigen::Matrix2d linear = Eigen::Matrix2d::Identity();
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();

  geometry::Point2 apply(const geometry::Point2& p) const { return linear * p + offset; }
  /// this o inner: first `inner`, then this.
  Transform then(const Transform& inner) const {
    return {linear * inner.linear, linear * inner.offset + offset};
  }
  /// Largest stretch of a unit vector (largest singular value of `linear`).
  double max_scale() const;
};

/// The object coordinate system of a planar entity with extrusion direction N
/// (groups 210/220/230), by the DXF arbitrary-axis algorithm:
///   Ax = (|Nx| < 1/64 and |Ny| < 1/64) ? Wy x N : Wz x N,   Ay = N x Ax,
///   world = x Ax + y Ay + elevation N, projected to XY.
/// Returns nullopt when the entity's plane is (nearly) perpendicular to the floor.
std::optional<Transform> object_frame(const Entity& e, double elevation);

/// The extrusion direction N of an entity (groups 210/220/230, default +Z), unit length.
Eigen::Vector3d extrusion(const Entity& e);

}  // namespace fpx::floorplan::dxf
