#include "fpx/explorer/planning/floorplan_reference.hpp"

#include <cmath>

#include "fpx/explorer/sim/pose_graph.hpp"

namespace fpx::explorer {

namespace {

Eigen::Matrix3d homogeneous(double x, double y, double yaw) {
  Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
  M.block<2, 2>(0, 0) = Eigen::Rotation2Dd(yaw).toRotationMatrix();
  M(0, 2) = x;
  M(1, 2) = y;
  return M;
}

Eigen::Matrix3d planar(const geometry::SE3& T) {
  return homogeneous(T.translation.x(), T.translation.y(), yaw_of(T.rotation_matrix()));
}

floorplan::Pose2 pose_of(const Eigen::Matrix3d& M) {
  return {M(0, 2), M(1, 2), std::atan2(M(1, 0), M(0, 0))};
}

}  // namespace

FloorPlanReference::FloorPlanReference(const floorplan::Plan& plan,
                                       const floorplan::PlanLocalizerConfig& config,
                                       const floorplan::LocalizationTrigger& trigger,
                                       double lost_after_m)
    : localizer_(plan, config), trigger_(trigger), lost_after_m_(lost_after_m) {}

bool FloorPlanReference::add_scan(const geometry::SE3& T_O_B, const geometry::SE3& T_W_B_est,
                                  const geometry::SE3& T_B_C, const render::DepthImage& image,
                                  const render::DepthCamera& camera) {
  set_pose(T_O_B, T_W_B_est);
  if (has_last_) stale_m_ += (T_O_B.translation - last_T_O_B_.translation).head<2>().norm();
  last_T_O_B_ = T_O_B;
  has_last_ = true;
  // Before the first accepted update the SLAM estimate is the best guess.
  if (!localized_) C_ = planar(T_W_B_est) * planar(T_O_B).inverse();
  const floorplan::Pose2 odometry = pose_of(planar(T_O_B));
  if (!trigger_.due(odometry)) return false;
  trigger_.reset(odometry);
  // The depth points placed with the predicted pose B (roll and pitch from
  // the estimate, which the VIO observes; the wall band needs the height),
  // and the match against the plan.
  const auto attempt = [&](const Eigen::Matrix3d& B) {
    geometry::SE3 T_P_B = T_W_B_est;
    T_P_B.translation.head<2>() = B.block<2, 1>(0, 2);
    T_P_B.rotation =
        Eigen::AngleAxisd(std::atan2(B(1, 0), B(0, 0)) - yaw_of(T_W_B_est.rotation_matrix()),
                          Eigen::Vector3d::UnitZ()) *
        T_W_B_est.rotation;
    const geometry::SE3 T_P_C = T_P_B * T_B_C;
    points_.clear();
    const Eigen::Matrix3f R = T_P_C.rotation_matrix().cast<float>();
    const Eigen::Vector3f t = T_P_C.translation.cast<float>();
    for (int v = 0; v < image.height; ++v)
      for (int u = 0; u < image.width; ++u)
        if (const float z = image.at(u, v); z > 0.0f)
          points_.push_back(R * (z * camera.pixel_direction(u, v)) + t);
    // The camera's heading: its optical axis (z) projected on the floor.
    const Eigen::Vector3d axis = T_P_C.rotation_matrix().col(2);
    const floorplan::Pose2 predicted_camera{T_P_C.translation.x(), T_P_C.translation.y(),
                                            std::atan2(axis.y(), axis.x())};
    const floorplan::LocalizationUpdate u =
        localizer_.localize(points_, pose_of(B), predicted_camera);
    ++stats_.attempts;
    ++stats_.by_status[static_cast<std::size_t>(u.status)];
    return u;
  };
  // First from the correction carried on the odometry. When no match was
  // accepted for lost_after_m of travel, the carried correction may have
  // gone wrong (a yaw error grows into metres: warehouse, dafp, seed 5 ended
  // 13 m off): then also from the SLAM estimate, whose error is bounded by
  // its loop closures.
  floorplan::LocalizationUpdate u = attempt(C_ * planar(T_O_B));
  if (!u.accepted() && localized_ && stale_m_ > lost_after_m_) {
    u = attempt(planar(T_W_B_est));
    if (u.accepted()) ++stats_.recoveries;
  }
  if (!u.accepted()) return false;
  C_ = homogeneous(u.T_W_B.x, u.T_W_B.y, u.T_W_B.yaw) * planar(T_O_B).inverse();
  localized_ = true;
  stale_m_ = 0.0;
  return true;
}

Waypoint FloorPlanReference::corrected(const geometry::SE3& T_O_B, double z_est) const {
  const Eigen::Matrix3d M = C_ * planar(T_O_B);
  return {Eigen::Vector3d(M(0, 2), M(1, 2), z_est), std::atan2(M(1, 0), M(0, 0))};
}

geometry::SE3 FloorPlanReference::corrected_pose(const geometry::SE3& T_O_B,
                                                 const geometry::SE3& T_W_B_est) const {
  const Waypoint fp = corrected(T_O_B, T_W_B_est.translation.z());
  geometry::SE3 T = T_W_B_est;
  T.translation.head<2>() = fp.position.head<2>();
  T.rotation =
      Eigen::AngleAxisd(fp.yaw - yaw_of(T_W_B_est.rotation_matrix()), Eigen::Vector3d::UnitZ()) *
      T_W_B_est.rotation;
  return T;
}

}  // namespace fpx::explorer
