#pragma once
// Robust rigid fit of corresponding 3D points: RANSAC over minimal 3-point
// Umeyama fits, then a refit on the inliers. Used by the simulated SLAM's loop
// closures and by the re-localization metric (query keyframe -> map).

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

#include "fpx/geometry/se3.hpp"

namespace fpx::geometry {

struct RansacRigidConfig {
  int iterations = 100;           ///< minimal 3-point samples [-]
  double inlier_threshold = 0.3;  ///< |p_a - T_ab p_b| for an inlier [m]
  std::size_t min_inliers = 8;    ///< [-]
  double min_inlier_ratio = 0.5;  ///< inliers / correspondences [-]
};

struct RigidFit {
  bool ok = false;                        ///< min_inliers and min_inlier_ratio met
  SE3 T_a_b;                              ///< maps points of frame b into frame a
  std::size_t inliers = 0;                ///< [-]
  double inlier_rmse = 0.0;               ///< [m]
  std::vector<std::uint8_t> inlier_mask;  ///< one per correspondence
};

/// `iterations` random 3-point rigid fits of p_a ~ T p_b; keeps the one with
/// the most inliers (ties keep the first), refits on its inliers and recounts.
/// Columns of `p_a` and `p_b` correspond. Deterministic given `rng` (portable
/// draws, not std::uniform_int_distribution).
RigidFit ransac_rigid(const Eigen::Matrix3Xd& p_a, const Eigen::Matrix3Xd& p_b,
                      const RansacRigidConfig& config, std::mt19937_64& rng);

}  // namespace fpx::geometry
