#include "fpx/geometry/se3.hpp"

#include <Eigen/SVD>
#include <cmath>

namespace fpx::geometry {

SE3::SE3(const Eigen::Quaterniond& q, const Eigen::Vector3d& t)
    : rotation(q.normalized()), translation(t) {}

SE3::SE3(const Eigen::Matrix3d& r, const Eigen::Vector3d& t)
    : rotation(Eigen::Quaterniond(r).normalized()), translation(t) {}

SE3 SE3::from_matrix(const Eigen::Matrix4d& m) {
  return SE3(nearest_rotation(m.topLeftCorner<3, 3>()), m.topRightCorner<3, 1>());
}

Eigen::Matrix4d SE3::matrix() const {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = rotation_matrix();
  m.topRightCorner<3, 1>() = translation;
  return m;
}

SE3 SE3::inverse() const {
  const Eigen::Quaterniond q_inv = rotation.conjugate();
  return SE3(q_inv, -(q_inv * translation));
}

SE3 SE3::operator*(const SE3& other) const {
  return SE3(rotation * other.rotation, rotation * other.translation + translation);
}

Eigen::Vector3d SE3::operator*(const Eigen::Vector3d& p) const {
  return rotation * p + translation;
}

Eigen::Matrix3d nearest_rotation(const Eigen::Matrix3d& m) {
  // argmin_R |R - M|_F over SO(3) is U diag(1, 1, det(U V^T)) V^T for M = U S V^T.
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Vector3d d(1.0, 1.0, 1.0);
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0) d(2) = -1.0;
  return svd.matrixU() * d.asDiagonal() * svd.matrixV().transpose();
}

double rotation_angle(const Eigen::Matrix3d& r) {
  // |vee(R - R^T)| = 2 sin(theta), tr(R) = 1 + 2 cos(theta).
  const Eigen::Vector3d v(r(2, 1) - r(1, 2), r(0, 2) - r(2, 0), r(1, 0) - r(0, 1));
  return std::atan2(0.5 * v.norm(), 0.5 * (r.trace() - 1.0));
}

double rotation_angle(const Eigen::Quaterniond& q) {
  // q = (cos(theta/2), sin(theta/2) axis); |w| picks the shorter of q and -q.
  return 2.0 * std::atan2(q.vec().norm(), std::abs(q.w()));
}

}  // namespace fpx::geometry
