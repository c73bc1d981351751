#pragma once
// Loop closure of the simulated SLAM: find an older, non-recent keyframe that
// shares enough landmark measurements with a new one (inverted index), and
// estimate their relative pose (geometry::ransac_rigid on the shared 3D-3D
// measurements).

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "fpx/explorer/keyframes.hpp"
#include "fpx/geometry/ransac_rigid.hpp"
#include "fpx/geometry/se3.hpp"

namespace fpx::explorer {

struct LoopClosureConfig {
  std::size_t min_shared_landmarks = 10;  ///< M: shared measurements to try a closure [-]
  std::uint32_t min_keyframe_gap = 20;    ///< candidate is at least this many keyframes older [-]
  double min_time_gap = 10.0;             ///< ... and at least this much older [s]
  std::uint32_t min_keyframes_between_closures = 10;  ///< throttle successive closures [-]
  geometry::RansacRigidConfig ransac;                 ///< relative pose of the shared measurements
  double edge_sigma_translation = 0.05;               ///< loop-edge std per axis [m]
  double edge_sigma_yaw = 0.01;                       ///< loop-edge yaw std [rad]
};

/// Shared measurements of two keyframes (both lists sorted by landmark id):
/// columns are the same landmark seen from a and from b.
void shared_measurements(const Keyframe& a, const Keyframe& b, Eigen::Matrix3Xd& p_a,
                         Eigen::Matrix3Xd& p_b);

/// Inverted index landmark id -> keyframes that measured it.
class LoopCandidateIndex {
 public:
  void add(const Keyframe& keyframe);
  /// The older keyframe sharing the most landmarks with `query` among those
  /// at least min_keyframe_gap keyframes and min_time_gap seconds older,
  /// provided it shares >= min_shared_landmarks (ties: the oldest).
  std::optional<std::uint32_t> best_candidate(const Keyframe& query,
                                              const std::vector<Keyframe>& keyframes,
                                              const LoopClosureConfig& config);

 private:
  std::vector<std::vector<std::uint32_t>> keyframes_of_landmark_;
  std::vector<std::uint32_t> counts_;   // scratch, one per keyframe
  std::vector<std::uint32_t> touched_;  // scratch
};

}  // namespace fpx::explorer
