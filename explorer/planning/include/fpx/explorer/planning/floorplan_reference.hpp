#pragma once
// The reference pose of the realistic drift-aware planners (dafp, dafp-tsp):
// the SLAM estimate corrected by floor-plan localization. Every 0.3 m or
// 30 deg of estimated motion, the current depth image (placed with the
// estimate) is matched against the plan's visible walls; an accepted match
// sets the planar correction C = T_W_B_fp T_O_B^-1 on the raw odometry pose
// T_O_B (continuous, unlike the SLAM estimate, which jumps at loop
// closures), carried forward on it until the next accepted update; before
// the first one, C is the SLAM correction. Agent knowledge only: the
// odometry, the estimate, the depth image and the plan.

#include <array>
#include <vector>

#include "fpx/explorer/planning/planner.hpp"
#include "fpx/floorplan/plan_localizer.hpp"
#include "fpx/render/depth_camera.hpp"

namespace fpx::explorer {

struct FloorPlanReferenceStats {
  std::size_t attempts = 0;                ///< localizations run [-]
  std::array<std::size_t, 6> by_status{};  ///< counts per floorplan::LocalizationStatus [-]
  std::size_t recoveries = 0;  ///< updates accepted from the SLAM estimate after a lost stretch [-]
};

class FloorPlanReference final : public ReferencePose {
 public:
  /// `lost_after_m`: travel without an accepted update after which a failed
  /// match is retried from the SLAM estimate [m].
  FloorPlanReference(const floorplan::Plan& plan, const floorplan::PlanLocalizerConfig& config = {},
                     const floorplan::LocalizationTrigger& trigger = {},
                     double lost_after_m = 10.0);

  /// One depth image of camera mount T_B_C, with the raw odometry pose T_O_B
  /// and the SLAM estimate T_W_B_est of the same instant.
  /// Returns whether a localization was accepted with this image.
  bool add_scan(const geometry::SE3& T_O_B, const geometry::SE3& T_W_B_est,
                const geometry::SE3& T_B_C, const render::DepthImage& image,
                const render::DepthCamera& camera);
  /// The floor-plan pose of an odometry pose (the current correction
  /// applied); the height is the estimate's `z_est`.
  Waypoint corrected(const geometry::SE3& T_O_B, double z_est) const;
  /// The full pose of the reference: x, y, yaw corrected; z, roll and pitch
  /// of the estimate (for trajectory files and evaluation).
  geometry::SE3 corrected_pose(const geometry::SE3& T_O_B, const geometry::SE3& T_W_B_est) const;
  /// Keeps the odometry pose (and estimate) `now()` corrects: the agent's current one.
  void set_pose(const geometry::SE3& T_O_B, const geometry::SE3& T_W_B_est) {
    T_O_B_ = T_O_B;
    z_est_ = T_W_B_est.translation.z();
  }

  Waypoint now() const override { return corrected(T_O_B_, z_est_); }
  bool is_oracle() const override { return false; }
  const FloorPlanReferenceStats& stats() const { return stats_; }

 private:
  floorplan::PlanLocalizer localizer_;
  floorplan::LocalizationTrigger trigger_;
  Eigen::Matrix3d C_ = Eigen::Matrix3d::Identity();  // planar correction (homogeneous)
  bool localized_ = false;                           // an update was accepted
  geometry::SE3 T_O_B_;
  double z_est_ = 0.0;
  std::vector<Eigen::Vector3f> points_;
  FloorPlanReferenceStats stats_;
  double lost_after_m_ = 10.0;
  double stale_m_ = 0.0;  // planar odometry travel since the last accepted update [m]
  geometry::SE3 last_T_O_B_;
  bool has_last_ = false;
};

}  // namespace fpx::explorer
