#pragma once
// 4-DoF pose graph (x, y, z, yaw): roll and pitch are observable from gravity
// in a VIO, so only position and yaw drift and only they are optimized.
// Optimized with Ceres (kept out of this header).

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "fpx/geometry/se3.hpp"

namespace fpx::explorer {

struct Pose4 {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< [m]
  double yaw = 0.0;                                    ///< [rad]
};

/// Relative 4-DoF constraint from node i to node j:
///   t_ij = Rz(yaw_i)^T (p_j - p_i),  yaw_ij = yaw_j - yaw_i (wrapped).
struct PoseGraphEdge {
  std::uint32_t i = 0;                                          ///< from node [-]
  std::uint32_t j = 0;                                          ///< to node [-]
  Eigen::Vector3d t_ij = Eigen::Vector3d::Zero();               ///< [m], in node i's yaw frame
  double yaw_ij = 0.0;                                          ///< [rad]
  Eigen::Vector3d sigma_translation = Eigen::Vector3d::Ones();  ///< per-axis std [m], > 0
  double sigma_yaw = 1.0;                                       ///< [rad], > 0
  bool robust = false;  ///< Huber loss (loop edges) instead of plain squares
};

struct PoseGraphConfig {
  int max_iterations = 15;           ///< Levenberg-Marquardt iterations [-]
  double huber_threshold = 3.0;      ///< Huber loss scale on whitened residuals [-]
  double function_tolerance = 1e-6;  ///< relative cost decrease to stop [-]
  /// Online use: at most this many of the newest keyframes are optimized at a
  /// loop closure (older ones and the matched keyframe stay fixed) [-].
  std::uint32_t max_window = 400;
};

struct PoseGraphResult {
  double initial_cost = 0.0;  ///< 0.5 * sum of squared whitened residuals [-]
  double final_cost = 0.0;    ///< [-]
  int iterations = 0;         ///< [-]
  bool usable = false;        ///< Ceres reported a usable solution
};

/// Yaw of a rotation, ZYX convention: atan2(R10, R00) [rad].
double yaw_of(const Eigen::Matrix3d& r);
/// Pose4 of an SE3 pose (its position and ZYX yaw).
Pose4 to_pose4(const geometry::SE3& pose);
/// The 4-DoF edge between two poses (exactly consistent with them).
PoseGraphEdge relative_edge(std::uint32_t i, std::uint32_t j, const Pose4& a, const Pose4& b);
/// Rotates `pose` about world z so that its yaw becomes `p.yaw` and moves it
/// to `p.position` (roll and pitch kept).
geometry::SE3 apply_pose4(const geometry::SE3& pose, const Pose4& p);

/// Optimizes `poses` in place (warm start from their values). Nodes with an
/// index below `first_free` are held constant (at least node 0: the gauge);
/// edges between two constant nodes are skipped. Single-threaded, so
/// deterministic.
PoseGraphResult optimize_pose_graph(std::vector<Pose4>& poses,
                                    const std::vector<PoseGraphEdge>& edges,
                                    const PoseGraphConfig& config, std::uint32_t first_free = 1);

}  // namespace fpx::explorer
