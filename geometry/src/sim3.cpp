#include "fpx/geometry/sim3.hpp"

namespace fpx::geometry {

Sim3::Sim3(double s, const Eigen::Quaterniond& q, const Eigen::Vector3d& t)
    : scale(s), rotation(q.normalized()), translation(t) {}

Sim3::Sim3(double s, const Eigen::Matrix3d& r, const Eigen::Vector3d& t)
    : scale(s), rotation(Eigen::Quaterniond(r).normalized()), translation(t) {}

Sim3::Sim3(const SE3& pose) : scale(1.0), rotation(pose.rotation), translation(pose.translation) {}

Eigen::Matrix4d Sim3::matrix() const {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = scale * rotation_matrix();
  m.topRightCorner<3, 1>() = translation;
  return m;
}

Sim3 Sim3::inverse() const {
  const Eigen::Quaterniond q_inv = rotation.conjugate();
  const double s_inv = 1.0 / scale;
  return Sim3(s_inv, q_inv, -s_inv * (q_inv * translation));
}

Sim3 Sim3::operator*(const Sim3& other) const {
  return Sim3(scale * other.scale, rotation * other.rotation,
              scale * (rotation * other.translation) + translation);
}

Eigen::Vector3d Sim3::operator*(const Eigen::Vector3d& p) const {
  return scale * (rotation * p) + translation;
}

SE3 Sim3::operator*(const SE3& pose) const {
  return SE3(rotation * pose.rotation, (*this) * pose.translation);
}

}  // namespace fpx::geometry
