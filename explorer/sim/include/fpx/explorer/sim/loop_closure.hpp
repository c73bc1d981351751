#pragma once
// Loop closure of the simulated SLAM: find an older, non-recent keyframe that
// shares enough landmark measurements with a new one (inverted index), and
// estimate their relative pose (geometry::ransac_rigid on the shared 3D-3D
// measurements).

#include <Eigen/Core>
#include <cstdint>
#include <numbers>
#include <optional>
#include <random>
#include <unordered_map>
#include <vector>

#include "fpx/explorer/sim/keyframes.hpp"
#include "fpx/geometry/ransac_rigid.hpp"
#include "fpx/geometry/se3.hpp"

namespace fpx::explorer {

/// What pairs measurements of two places.
enum class LoopMatch : std::uint8_t {
  /// The true landmark id (the `ideal` fidelity: every pair is right).
  kLandmarkId,
  /// The appearance word (bag of words): candidates by shared words,
  /// correspondences by words unique in both keyframes; look-alikes pair too.
  kWord,
};

struct LoopClosureConfig {
  LoopMatch match = LoopMatch::kLandmarkId;
  std::size_t min_shared_landmarks = 10;  ///< M: shared measurements to try a closure [-]
  std::uint32_t min_keyframe_gap = 20;    ///< candidate is at least this many keyframes older [-]
  double min_time_gap = 10.0;             ///< ... and at least this much older [s]
  std::uint32_t min_keyframes_between_closures = 10;  ///< throttle successive closures [-]
  geometry::RansacRigidConfig ransac;                 ///< relative pose of the shared measurements
  double edge_sigma_translation = 0.05;               ///< loop-edge std per axis [m]
  double edge_sigma_yaw = 0.01;                       ///< loop-edge yaw std [rad]
  /// Prior gate: the fitted relative translation must agree with the one of
  /// the current estimates within gate_sigmas * sigma_chain + gate_min_m,
  /// sigma_chain the believed horizontal std of the odometry chain between
  /// the two keyframes (its position and yaw variances, the latter times the
  /// lever arm); 0 sigmas: no gate [-].
  double gate_sigmas = 0.0;
  double gate_min_m = 1.0;  ///< [m]
  /// Evaluation only: an accepted closure is false (a wrong data
  /// association, another place) when fewer than this share of its RANSAC
  /// inliers pair the same true landmark [-].
  double false_inlier_share = 0.5;
};

/// The key a measurement is matched by.
inline std::uint32_t match_key(const LandmarkMeasurement& m, LoopMatch match) {
  return match == LoopMatch::kLandmarkId ? m.landmark_id : m.word;
}

/// Loop-closure bookkeeping of a run.
struct LoopClosureStats {
  std::size_t candidates = 0;      ///< keyframes that had a candidate [-]
  std::size_t accepted = 0;        ///< closures applied [-]
  std::size_t rejected = 0;        ///< candidates rejected (RANSAC, gate or solver) [-]
  std::size_t rejected_gate = 0;   ///< of which by the prior gate [-]
  std::size_t false_accepted = 0;  ///< accepted and wrong (evaluation only) [-]
};

/// Shared measurements of two keyframes: columns are measurements with the
/// same key (match_key) in a and in b; with words, keys that occur more than
/// once in either keyframe are ambiguous and left out.
/// `same_landmark` (optional, evaluation only): per column, whether the
/// pair is truly one landmark.
void shared_measurements(const Keyframe& a, const Keyframe& b, Eigen::Matrix3Xd& p_a,
                         Eigen::Matrix3Xd& p_b, LoopMatch match = LoopMatch::kLandmarkId,
                         std::vector<std::uint8_t>* same_landmark = nullptr);

/// The prior gate (LoopClosureConfig::gate_sigmas): the fitted relative pose
/// T_old_new of a closure against the one the estimates predict,
///   |t_predicted - t_fitted| <= gate_sigmas sqrt(chain_var_xy) + gate_min_m,
/// chain_var_xy the believed horizontal variance of the odometry chain
/// between them [m^2]. Always true without a gate. An agent that believes
/// itself lost (a large chain variance) lets look-alikes through.
bool passes_prior_gate(const geometry::SE3& T_old_new_predicted,
                       const geometry::SE3& T_old_new_fitted, double chain_var_xy,
                       const LoopClosureConfig& config);

/// Inverted index key (landmark id or word) -> keyframes that measured it.
class LoopCandidateIndex {
 public:
  explicit LoopCandidateIndex(LoopMatch match = LoopMatch::kLandmarkId) : match_(match) {}
  void add(const Keyframe& keyframe);
  /// The older keyframe sharing the most landmarks with `query` among those
  /// at least min_keyframe_gap keyframes and min_time_gap seconds older,
  /// provided it shares >= min_shared_landmarks (ties: the oldest).
  std::optional<std::uint32_t> best_candidate(const Keyframe& query,
                                              const std::vector<Keyframe>& keyframes,
                                              const LoopClosureConfig& config);

 private:
  const std::vector<std::uint32_t>* keyframes_of(std::uint32_t key) const;

  LoopMatch match_;
  std::vector<std::vector<std::uint32_t>> keyframes_of_landmark_;  // by id
  std::unordered_map<std::uint32_t, std::vector<std::uint32_t>> keyframes_of_word_;
  std::vector<std::uint32_t> counts_;   // scratch, one per keyframe
  std::vector<std::uint32_t> touched_;  // scratch
  std::vector<std::uint32_t> keys_;     // scratch
};

}  // namespace fpx::explorer
