#pragma once
// The agent's own picture of its SLAM uncertainty, for the uncertainty-aware
// planner (uap). Everything it reads is agent knowledge: the pose graph's
// edges with the noise the estimator believes, the keyframes' estimated
// positions, the landmarks of its map and how many landmarks its VIO tracks.
//
// Uncertainty is a scalar u^2 = sigma_x^2 + sigma_y^2 + L^2 sigma_yaw^2 [m^2]
// (a yaw error sigma_yaw displaces what the agent maps at the lever arm L by
// L sigma_yaw). Along a chain of edges the variances add; a loop edge offers
// a second path. A keyframe's u^2 is that of its most certain path from the
// gauge (Dijkstra over the graph): the linear-Gaussian marginal is at most
// this (two independent paths combine to less), so it errs on the cautious
// side, as the shortest-path bound of Valencia et al. (2012) does.

#include <Eigen/Core>
#include <cstdint>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "fpx/explorer/sim/kinematics.hpp"
#include "fpx/explorer/sim/pose_graph.hpp"

namespace fpx::explorer {

/// A landmark in the agent's SLAM map: its position measured in the newest
/// keyframe that saw it, placed with that keyframe's estimated pose.
struct MappedLandmark {
  std::uint32_t id = 0;                           ///< the VIO's feature track [-]
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< estimated frame [m]
  std::size_t keyframes = 0;                      ///< keyframes that measured it [-]
  std::uint32_t first_keyframe = 0;               ///< the oldest keyframe that measured it [-]
  std::uint32_t last_keyframe = 0;                ///< the newest keyframe that measured it [-]
};

/// What the planner reads of the agent's SLAM state.
struct SlamSnapshot {
  std::vector<Eigen::Vector3d> keyframe_positions;  ///< estimated, by keyframe id [m]
  std::vector<double> keyframe_times;               ///< by keyframe id [s]
  /// Odometry, loop and floor-plan edges, with the stds the estimator believes.
  std::vector<PoseGraphEdge> edges;
  std::vector<MappedLandmark> landmarks;  ///< sorted by id
};

/// The planner's model of its VIO (OdometryConfig's DriftConfig, as the
/// estimator believes it: explore() sets it from the simulation config):
/// per step of distance d and rotation theta, with n landmarks tracked and
/// f = 1 + k / max(1, n),
///   sigma_xy^2 = (s_pd^2 d + s_pr^2 theta) f^2,  sigma_yaw^2 = (s_yd^2 d + s_yr^2 theta) f^2.
struct DriftModel {
  double sigma_position_per_sqrt_m = 0.01;     ///< s_pd [m/sqrt(m)]
  double sigma_position_per_sqrt_rad = 0.005;  ///< s_pr [m/sqrt(rad)]
  double sigma_yaw_per_sqrt_m = 0.002;         ///< s_yd [rad/sqrt(m)]
  double sigma_yaw_per_sqrt_rad = 0.002;       ///< s_yr [rad/sqrt(rad)]
  double few_landmarks_gain = 20.0;            ///< k [-]
};

/// uap's settings (preset keys `uncertainty_<field>` without the unit suffix
/// spelled out where it is part of the name).
struct UncertaintyConfig {
  double yaw_lever_m = 3.0;       ///< L [m]
  double landmark_range_m = 4.0;  ///< landmarks within this of a pose are tracked there [m]
  double cell_m = 1.0;            ///< landmark grid cell [m]
  /// A place within this of a keyframe has a known texture (its mapped
  /// landmarks predict the tracking); elsewhere the run's mean tracking [m].
  double seen_radius_m = 2.0;
  /// The drift cost's unit: the u^2 of one second of flight at v_max with this
  /// many landmarks tracked costs one second [-].
  double reference_landmarks = 30.0;
  double loop_range_m = 3.0;  ///< old landmarks within this of a view could close a loop there [m]
  /// A landmark is old when last measured this long before the newest
  /// keyframe (a turn in place makes a keyframe every 15 deg, so a keyframe
  /// gap alone counted what the agent saw seconds ago) [s].
  double loop_min_age_s = 60.0;
  /// Closures are worth a move only above this uncertainty; below it the
  /// agent closes loops in passing [m].
  double revisit_min_sigma_m = 0.3;
  /// A closure is taken as certain with this many old landmarks in view
  /// (LoopClosureConfig::min_shared_landmarks) [-].
  double loop_landmarks = 10.0;
  double loop_sigma_m = 0.05;        ///< a loop edge's std per axis [m]
  double loop_sigma_yaw_rad = 0.01;  ///< a loop edge's yaw std [rad]
  /// mu: the gain [m^3] worth one metre of std removed by a closure [m^2].
  double revisit_weight_m2 = 0.5;
  double active_sigma_m = 0.5;            ///< above this u the planner closes loops actively [m]
  double active_exploration_share = 0.1;  ///< the exploration gain's weight then [-]
  int refresh_keyframes = 5;  ///< the map's grids are rebuilt after this many keyframes [-]
  /// Old landmarks within this of a place already tried for a closure (since
  /// the last closure) are passed over [m].
  double tried_radius_m = 3.0;
};

/// A view's worth for closing a loop: the std it is expected to remove,
///   du = p_close (u_now - u_post),
/// not the entropy reduction 0.5 ln(u_now^2 / u_post^2): that is scale-free,
/// so a closure at 5 cm of uncertainty would be worth as much as one at 5 m,
/// and an agent near its start closed loops all run long (uap maze seeds
/// 101-104: 2 % explored, 300 closures).
struct Revisit {
  double removed_m = 0.0;  ///< du [m]
  double yaw_rad = 0.0;    ///< facing the old landmarks [rad]
};

class UncertaintyModel {
 public:
  UncertaintyModel(const UncertaintyConfig& config, const DriftModel& drift);

  /// Rebuilds the keyframe variances and the landmark grids from `slam`.
  void update(const SlamSnapshot& slam);
  /// Learns how many landmarks the VIO tracks at `p` (tracked now) against
  /// the mapped ones around it: the prediction's view share and the prior of
  /// unmapped places.
  void observe_tracking(const Eigen::Vector3d& p, std::size_t tracked);

  /// u^2 of the newest keyframe [m^2].
  double variance_now() const;
  const std::vector<double>& keyframe_variances() const { return variances_; }
  /// Landmarks predicted tracked at `p` [-].
  double predicted_landmarks(const Eigen::Vector3d& p) const;
  /// u^2 the move from -> to adds, turning by `turn_rad` on the way [m^2].
  double edge_variance(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                       double turn_rad) const;
  /// u^2 of one second of well-tracked flight at `v_max` (the cost's unit) [m^2].
  double reference_variance_per_s(double v_max) const;
  /// Closing a loop from `p`: old, well-observed landmarks within
  /// loop_range_m (none near a `tried` place), anchored at the most certain
  /// keyframe that saw them (u_m), against the newest keyframe (u_now):
  /// u_post^2 = u_m^2 + r^2 u_loop^2 / (r^2 + u_loop^2), r^2 = u_now^2 - u_m^2.
  Revisit revisit(const Eigen::Vector3d& p, const std::vector<Eigen::Vector2d>& tried) const;
  const UncertaintyConfig& config() const { return config_; }
  std::size_t keyframes() const { return variances_.size(); }

 private:
  struct Cell {
    std::size_t landmarks = 0;      // all mapped landmarks [-]
    std::size_t old_landmarks = 0;  // old, seen by two keyframes or more [-]
    double old_min_variance = 0.0;  // the most certain keyframe of the old ones [m^2]
    Eigen::Vector2d old_sum = Eigen::Vector2d::Zero();  // for their centroid [m]
  };
  std::int64_t key(double x, double y) const;
  void variances_from(const SlamSnapshot& slam);
  // Mapped landmarks within `radius` of p, from the grid.
  double landmarks_within(const Eigen::Vector3d& p, double radius) const;
  bool seen(const Eigen::Vector3d& p) const;
  // f = 1 + k / max(1, n).
  double tracking_factor(double n) const;
  // The share of the mapped landmarks around a pose the VIO tracks there.
  double view_share() const;

  UncertaintyConfig config_;
  DriftModel drift_;
  double variance_per_m_ = 0.0;    // (s_pd^2 + L^2 s_yd^2) [m^2/m]
  double variance_per_rad_ = 0.0;  // (s_pr^2 + L^2 s_yr^2) [m^2/rad]
  std::vector<double> variances_;  // u^2 per keyframe [m^2]
  std::unordered_map<std::int64_t, Cell> cells_;
  std::unordered_set<std::int64_t> seen_;
  double view_share_sum_ = 0.0;  // sum of tracked / mapped-around over the observations
  std::size_t view_share_count_ = 0;
  double tracked_sum_ = 0.0;  // sum of the tracked counts
  std::size_t tracked_count_ = 0;
};

/// Throws std::invalid_argument naming the preset key of a bad field.
void validate(const UncertaintyConfig& c);

}  // namespace fpx::explorer
