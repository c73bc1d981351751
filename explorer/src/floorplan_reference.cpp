#include "fpx/explorer/floorplan_reference.hpp"

#include <cmath>

#include "fpx/explorer/pose_graph.hpp"

namespace fpx::explorer {

namespace {

floorplan::Pose2 planar(const geometry::SE3& T) {
  return {T.translation.x(), T.translation.y(), yaw_of(T.rotation_matrix())};
}

Eigen::Matrix3d homogeneous(const floorplan::Pose2& p) {
  Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
  M.block<2, 2>(0, 0) = Eigen::Rotation2Dd(p.yaw).toRotationMatrix();
  M(0, 2) = p.x;
  M(1, 2) = p.y;
  return M;
}

}  // namespace

FloorPlanReference::FloorPlanReference(const floorplan::Plan& plan,
                                       const floorplan::PlanLocalizerConfig& config,
                                       const floorplan::LocalizationTrigger& trigger)
    : localizer_(plan, config), trigger_(trigger) {}

void FloorPlanReference::add_scan(const geometry::SE3& T_W_C_est, const geometry::SE3& T_W_B_est,
                                  const render::DepthImage& image,
                                  const render::DepthCamera& camera) {
  T_W_B_est_ = T_W_B_est;
  const floorplan::Pose2 body = planar(T_W_B_est);
  if (!trigger_.due(body)) return;
  trigger_.reset(body);
  // Depth points placed with the estimated camera pose.
  points_.clear();
  const Eigen::Matrix3f R = T_W_C_est.rotation_matrix().cast<float>();
  const Eigen::Vector3f t = T_W_C_est.translation.cast<float>();
  for (int v = 0; v < image.height; ++v)
    for (int u = 0; u < image.width; ++u)
      if (const float z = image.at(u, v); z > 0.0f)
        points_.push_back(R * (z * camera.pixel_direction(u, v)) + t);
  // The localizer starts from the corrected prediction (the last correction
  // carried forward), so its correction is relative to that.
  const Eigen::Matrix3d B = C_ * homogeneous(body);
  const Eigen::Matrix3d Cam = C_ * homogeneous(planar(T_W_C_est));
  std::vector<Eigen::Vector3f> predicted(points_.size());
  for (std::size_t k = 0; k < points_.size(); ++k) {
    const Eigen::Vector3d q = C_ * Eigen::Vector3d(points_[k].x(), points_[k].y(), 1.0);
    predicted[k] =
        Eigen::Vector3f(static_cast<float>(q.x()), static_cast<float>(q.y()), points_[k].z());
  }
  auto pose_of = [](const Eigen::Matrix3d& M) {
    return floorplan::Pose2{M(0, 2), M(1, 2), std::atan2(M(1, 0), M(0, 0))};
  };
  // The camera's heading: its optical axis (z) projected on the floor.
  const Eigen::Vector3d axis = T_W_C_est.rotation_matrix().col(2);
  floorplan::Pose2 predicted_camera = pose_of(Cam);
  predicted_camera.yaw = std::atan2(axis.y(), axis.x()) + std::atan2(C_(1, 0), C_(0, 0));
  const floorplan::LocalizationUpdate u =
      localizer_.localize(predicted, pose_of(B), predicted_camera);
  ++stats_.attempts;
  ++stats_.by_status[static_cast<std::size_t>(u.status)];
  if (u.accepted()) C_ = homogeneous(u.T_W_B) * homogeneous(body).inverse();
}

Waypoint FloorPlanReference::corrected(const geometry::SE3& T_W_B_est) const {
  const Eigen::Matrix3d M = C_ * homogeneous(planar(T_W_B_est));
  return {Eigen::Vector3d(M(0, 2), M(1, 2), T_W_B_est.translation.z()),
          std::atan2(M(1, 0), M(0, 0))};
}

}  // namespace fpx::explorer
