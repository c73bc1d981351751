#pragma once
// Floor-plan localization from one depth image (docs/localization.md): the
// depth points, placed with the estimated pose, are kept
// in a wall band (not floor, ceiling or low clutter), projected to z = 0 and
// thinned; the target is the plan's walls (and the outlines of obstacles that
// reach into the band) visible from the predicted camera position inside the
// camera's field of view and range, computed exactly with a CGAL visibility
// polygon and sampled at the same spacing. PCL's GICP aligns the two, and the
// result is reduced to x, y, yaw. An update is accepted only when enough
// points match closely, the geometry constrains all three degrees of freedom
// (a corridor seen along its axis does not), and the correction is plausible;
// otherwise the odometry stands.

#include <Eigen/Core>
#include <memory>
#include <numbers>
#include <span>
#include <string>
#include <vector>

#include "fpx/floorplan/plan.hpp"

namespace fpx::floorplan {

/// A planar pose: position [m] and heading about z [rad].
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
};

struct PlanLocalizerConfig {
  double band_min_m = 0.6;                  ///< source points above this height are walls [m]
  double band_max_m = 2.4;                  ///< ... and below this one (not the ceiling) [m]
  double obstacle_min_height_m = 1.5;       ///< obstacles at least this tall are in the target [m]
  double spacing_m = 0.1;                   ///< source thinning and target sampling [m]
  double range_m = 5.0;                     ///< camera range for the target [m]
  double fov_rad = std::numbers::pi / 2.0;  ///< horizontal field of view for the target [rad]
  double fov_margin_rad =
      0.1;  ///< the target sector is this much wider each side (prediction error) [rad]
  double max_correspondence_m =
      2.0;                  ///< GICP correspondence distance, first round (later: a quarter) [m]
  int max_iterations = 25;  ///< GICP iterations per round [-]
  int refinements = 1;      ///< target recomputed from the corrected pose and GICP rerun [-]
  std::size_t min_points = 15;       ///< fewer source or target points (or inliers): no update [-]
  double inlier_distance_m = 0.08;   ///< a source point matches within this of the walls [m]
  double min_inlier_fraction = 0.6;  ///< accept only above this matched fraction [-]
  double max_rmse_m = 0.04;  ///< accept only below this RMS distance of the matched points [m]
  /// Degeneracy: the smallest eigenvalue of the (x, y, yaw) information of
  /// the point-to-wall residuals, per point, must reach this (yaw scaled by
  /// 1 m): ~0 along a corridor's axis.
  double min_information = 0.01;
  double max_correction_m = 1.5;         ///< larger corrections are implausible [m]
  double max_correction_yaw_rad = 0.35;  ///< [rad]
};

enum class LocalizationStatus {
  kAccepted,
  kNoWallsInView,  ///< no plan wall within the camera's view and range
  kTooFewPoints,   ///< too few source points in the wall band, or target points
  kDegenerate,     ///< the walls in view do not constrain x, y and yaw
  kPoorFit,        ///< too few inliers or too large residuals after alignment
  kImplausible,    ///< the correction is larger than the odometry can be off
};
std::string to_string(LocalizationStatus status);

struct LocalizationUpdate {
  LocalizationStatus status = LocalizationStatus::kNoWallsInView;
  Pose2 T_W_B;                ///< corrected body pose (the estimate when not accepted)
  double correction_m = 0.0;  ///< |corrected - estimated| position [m]
  double correction_yaw_rad = 0.0;
  double rmse_m = 0.0;  ///< RMS wall distance of the inliers after alignment [m]
  double inlier_fraction = 0.0;
  double min_information = 0.0;  ///< see PlanLocalizerConfig::min_information
  std::size_t source_points = 0;
  std::size_t target_points = 0;
  bool accepted() const { return status == LocalizationStatus::kAccepted; }
};

class PlanLocalizer {
 public:
  /// Builds the visibility structure once. Obstacles at least
  /// obstacle_min_height_m tall become holes of the localization region when
  /// they lie inside the free space; throws std::invalid_argument for a plan
  /// the visibility computer rejects.
  explicit PlanLocalizer(const Plan& plan, const PlanLocalizerConfig& config = {});
  ~PlanLocalizer();
  PlanLocalizer(PlanLocalizer&&) noexcept;
  PlanLocalizer& operator=(PlanLocalizer&&) noexcept;

  /// One update: `points_W` are depth points placed with the estimated camera
  /// pose (world frame of the estimate, z up from the floor); `T_W_B_est` the
  /// estimated body pose and `T_W_C_est` the camera's (position and heading).
  LocalizationUpdate localize(std::span<const Eigen::Vector3f> points_W, const Pose2& T_W_B_est,
                              const Pose2& T_W_C_est) const;

  /// The two clouds (2D, world), for inspection and tests.
  std::vector<Eigen::Vector2d> source_cloud(std::span<const Eigen::Vector3f> points_W) const;
  /// Target points and the unit normals of the walls they lie on.
  struct Target {
    std::vector<Eigen::Vector2d> points;
    std::vector<Eigen::Vector2d> normals;
  };
  Target target_cloud(const Pose2& T_W_C) const;
  const PlanLocalizerConfig& config() const { return config_; }

 private:
  struct Impl;
  PlanLocalizerConfig config_;
  std::unique_ptr<Impl> impl_;
};

/// Triggers an update every `distance_m` of travel or `yaw_rad` of turning
/// since the last update (of the estimate).
struct LocalizationTrigger {
  double distance_m = 0.3;                  ///< [m]
  double yaw_rad = std::numbers::pi / 6.0;  ///< [rad]
  bool due(const Pose2& T_W_B_est);
  void reset(const Pose2& T_W_B_est);

 private:
  bool armed_ = false;
  Pose2 last_;
};

}  // namespace fpx::floorplan
