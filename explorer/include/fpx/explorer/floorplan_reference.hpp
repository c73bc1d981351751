#pragma once
// The reference pose of the realistic drift-aware planners (dafp, dafp-tsp):
// the SLAM estimate corrected by floor-plan localization. Every 0.3 m or
// 30 deg of estimated motion, the current depth image (placed with the
// estimate) is matched against the plan's visible walls; an accepted match
// sets the planar correction C = T_W_B_fp T_W_B_est^-1, which is carried
// forward on the estimate until the next accepted update. Agent knowledge
// only: the estimate, the depth image and the plan.

#include <array>
#include <vector>

#include "fpx/explorer/planner.hpp"
#include "fpx/floorplan/plan_localizer.hpp"
#include "fpx/render/depth_camera.hpp"

namespace fpx::explorer {

struct FloorPlanReferenceStats {
  std::size_t attempts = 0;                ///< localizations run [-]
  std::array<std::size_t, 6> by_status{};  ///< counts per floorplan::LocalizationStatus [-]
};

class FloorPlanReference final : public ReferencePose {
 public:
  FloorPlanReference(const floorplan::Plan& plan, const floorplan::PlanLocalizerConfig& config = {},
                     const floorplan::LocalizationTrigger& trigger = {});

  /// One depth image with the estimated camera pose, and the estimated body
  /// pose of the same instant.
  void add_scan(const geometry::SE3& T_W_C_est, const geometry::SE3& T_W_B_est,
                const render::DepthImage& image, const render::DepthCamera& camera);
  /// The corrected pose of a body estimate (the current correction applied).
  Waypoint corrected(const geometry::SE3& T_W_B_est) const;
  /// Keeps the estimate `now()` corrects (the agent's current one).
  void set_estimate(const geometry::SE3& T_W_B_est) { T_W_B_est_ = T_W_B_est; }

  Waypoint now() const override { return corrected(T_W_B_est_); }
  bool is_oracle() const override { return false; }
  const FloorPlanReferenceStats& stats() const { return stats_; }

 private:
  floorplan::PlanLocalizer localizer_;
  floorplan::LocalizationTrigger trigger_;
  Eigen::Matrix3d C_ = Eigen::Matrix3d::Identity();  // planar correction (homogeneous)
  geometry::SE3 T_W_B_est_;
  std::vector<Eigen::Vector3f> points_;
  FloorPlanReferenceStats stats_;
};

}  // namespace fpx::explorer
