#pragma once
// Keyframes of the simulated SLAM: the agent's pose estimates with noisy
// landmark measurements, plus the true pose in a separate field that only the
// simulator's evaluation may read. These are the run-log records (README.md).

#include <Eigen/Core>
#include <cstdint>
#include <numbers>
#include <random>
#include <span>
#include <vector>

#include "fpx/explorer/landmarks_observation.hpp"
#include "fpx/geometry/se3.hpp"

namespace fpx::explorer {

struct KeyframeConfig {
  double min_translation = 0.5;                           ///< new keyframe after this motion [m]
  double min_rotation = 15.0 * std::numbers::pi / 180.0;  ///< ... or this rotation angle [rad]
  /// Measurement noise per axis sigma = sigma_0 + sigma_per_m * distance.
  double measurement_sigma_0 = 0.02;      ///< [m]
  double measurement_sigma_per_m = 0.01;  ///< [m/m]
  /// A measurement is an outlier (wrong match) with this probability; its
  /// position is then off by an isotropic Gaussian of outlier_sigma.
  double outlier_probability = 0.02;  ///< [-]
  double outlier_sigma = 1.0;         ///< [m]
};

/// A noisy landmark measurement in a keyframe (agent knowledge). The id is
/// the data association (ground truth ids stand in for descriptor matching;
/// outliers model wrong matches).
struct LandmarkMeasurement {
  std::uint32_t landmark_id = 0;                  ///< [-]
  Eigen::Vector3d p_B = Eigen::Vector3d::Zero();  ///< measured position in the body frame [m]
  double sigma = 0.0;                             ///< nominal per-axis std of p_B [m]
};

/// Ground truth attached to a keyframe. Evaluation only: nothing the agent
/// runs may read it.
struct KeyframeTruth {
  geometry::SE3 T_W_B;  ///< true body pose
};

struct Keyframe {
  std::uint32_t id = 0;   ///< index in the keyframe list [-]
  std::int64_t tick = 0;  ///< simulation tick [-]
  double time = 0.0;      ///< simulated time [s]
  geometry::SE3 T_O_B;    ///< raw odometry pose (VIO frame O, never corrected)
  geometry::SE3 T_W_B;    ///< current SLAM estimate (after pose-graph corrections)
  std::vector<LandmarkMeasurement> measurements;  ///< sorted by landmark id
  KeyframeTruth truth;                            ///< evaluation only
};

/// True when `current` moved at least min_translation or rotated at least
/// min_rotation relative to `last`.
bool keyframe_due(const geometry::SE3& last, const geometry::SE3& current,
                  const KeyframeConfig& config);

/// Noisy measurements of the observed landmarks: p_B + sigma(d) n, n ~ N(0, I),
/// or an outlier offset. Draws from `rng`.
std::vector<LandmarkMeasurement> measure_landmarks(std::span<const ObservedLandmark> observed,
                                                   const KeyframeConfig& config,
                                                   std::mt19937_64& rng);

}  // namespace fpx::explorer
