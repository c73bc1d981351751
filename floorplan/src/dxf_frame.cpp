#include "dxf_frame.hpp"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <cmath>

namespace fpx::floorplan::dxf {

double Transform::max_scale() const {
  return Eigen::JacobiSVD<Eigen::Matrix2d>(linear).singularValues()(0);
}

Eigen::Vector3d extrusion(const Entity& e) {
  Eigen::Vector3d n(e.number(210, 0.0), e.number(220, 0.0), e.number(230, 1.0));
  if (!(n.norm() > 0.0) || !std::isfinite(n.norm())) return Eigen::Vector3d::UnitZ();
  return n.normalized();
}

std::optional<Transform> object_frame(const Entity& e, double elevation) {
  const Eigen::Vector3d n = extrusion(e);
  if (std::abs(n.z()) < 1e-3) return std::nullopt;
  if (n == Eigen::Vector3d::UnitZ() && elevation == 0.0) return Transform{};
  const double limit = 1.0 / 64.0;
  Eigen::Vector3d ax = (std::abs(n.x()) < limit && std::abs(n.y()) < limit)
                           ? Eigen::Vector3d::UnitY().cross(n)
                           : Eigen::Vector3d::UnitZ().cross(n);
  ax.normalize();
  const Eigen::Vector3d ay = n.cross(ax).normalized();
  Transform t;
  t.linear.col(0) = ax.head<2>();
  t.linear.col(1) = ay.head<2>();
  t.offset = elevation * n.head<2>();
  return t;
}

}  // namespace fpx::floorplan::dxf
