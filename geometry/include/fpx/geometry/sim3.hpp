#pragma once
// Similarity transform Sim(3): x -> s R x + t, used to align an estimated
// trajectory onto ground truth (the scale is 1 for a rigid alignment).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "fpx/geometry/se3.hpp"

namespace fpx::geometry {

struct Sim3 {
  double scale = 1.0;                                            ///< dimensionless, > 0
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();  ///< unit quaternion
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();         ///< [m]

  Sim3() = default;
  Sim3(double s, const Eigen::Quaterniond& q, const Eigen::Vector3d& t);
  Sim3(double s, const Eigen::Matrix3d& r, const Eigen::Vector3d& t);
  /// A rigid transform as a similarity with scale 1.
  explicit Sim3(const SE3& pose);

  static Sim3 identity() { return {}; }

  Eigen::Matrix3d rotation_matrix() const { return rotation.toRotationMatrix(); }
  /// Homogeneous 4x4 [[s R, t], [0, 1]].
  Eigen::Matrix4d matrix() const;

  /// Inverse: (1/s, R^T, -(1/s) R^T t).
  Sim3 inverse() const;
  /// Composition (this * other): (s1 s2, R1 R2, s1 R1 t2 + t1).
  Sim3 operator*(const Sim3& other) const;
  /// Applies the transform to a point: s R p + t.
  Eigen::Vector3d operator*(const Eigen::Vector3d& p) const;
  /// Transforms a pose: rotation R R_p, position s R t_p + t (the scale moves
  /// the position only; the result stays a rigid pose).
  SE3 operator*(const SE3& pose) const;
};

}  // namespace fpx::geometry
