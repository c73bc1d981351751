#pragma once
// Rigid-body pose SE(3): a unit quaternion for the rotation and a translation.
// Convention: a pose maps body coordinates to world coordinates,
//   p_world = R * p_body + t.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace fpx::geometry {

struct SE3 {
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();  ///< unit quaternion
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();         ///< [m]

  SE3() = default;
  /// Normalizes `q` (it must not be zero).
  SE3(const Eigen::Quaterniond& q, const Eigen::Vector3d& t);
  /// `r` must be a rotation matrix (orthonormal, det +1).
  SE3(const Eigen::Matrix3d& r, const Eigen::Vector3d& t);

  static SE3 identity() { return {}; }
  /// From a homogeneous 4x4 matrix. The 3x3 block is projected onto the nearest
  /// rotation (SVD), so slightly non-orthonormal input (text files) is accepted.
  static SE3 from_matrix(const Eigen::Matrix4d& m);

  Eigen::Matrix3d rotation_matrix() const { return rotation.toRotationMatrix(); }
  Eigen::Matrix4d matrix() const;

  /// Inverse pose: (R^T, -R^T t).
  SE3 inverse() const;
  /// Composition (this * other): (R1 R2, R1 t2 + t1).
  SE3 operator*(const SE3& other) const;
  /// Applies the pose to a point: R p + t.
  Eigen::Vector3d operator*(const Eigen::Vector3d& p) const;
};

/// Nearest rotation matrix to `m` in the Frobenius norm (U V^T with det fixed to +1).
Eigen::Matrix3d nearest_rotation(const Eigen::Matrix3d& m);

/// Angle of a rotation in [0, pi] [rad]. Uses atan2(|vee(R - R^T)| / 2, (tr R - 1) / 2)
/// so it keeps full precision near 0 and near pi, where acos alone would not.
double rotation_angle(const Eigen::Matrix3d& r);
/// Angle of the rotation of a (not necessarily normalized) quaternion in [0, pi]
/// [rad]: 2 atan2(|v|, |w|).
double rotation_angle(const Eigen::Quaterniond& q);

}  // namespace fpx::geometry
