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

#include "fpx/explorer/sim/landmarks_observation.hpp"
#include "fpx/geometry/se3.hpp"

namespace fpx::explorer {

/// How a landmark measurement's noise is shaped.
enum class MeasurementNoise : std::uint8_t {
  /// Isotropic, sigma = measurement_sigma_0 + measurement_sigma_per_m d per axis.
  kIsotropic,
  /// A stereo camera's: lateral sigma = z sigma_px / f, depth sigma =
  /// z^2 sigma_d / (f b) along the optical axis (the depth error of a
  /// disparity d = f b / z with std sigma_d), so far points are poor in depth.
  kStereo,
};

struct StereoNoiseConfig {
  double focal_px = 458.0;          ///< f [px] (EuRoC's cam0)
  double baseline_m = 0.11;         ///< b [m] (EuRoC's stereo pair)
  double disparity_sigma_px = 0.5;  ///< sigma_d [px]
  double pixel_sigma_px = 1.0;      ///< sigma_px: keypoint position [px]
};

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
  MeasurementNoise noise = MeasurementNoise::kIsotropic;
  StereoNoiseConfig stereo;  ///< with MeasurementNoise::kStereo
};

/// A noisy landmark measurement in a keyframe. The landmark id is the VIO's
/// own feature track (tracking within a flight is by the id); matching across
/// places reads it only in the `identity` fidelity (LoopClosureConfig::match),
/// otherwise only the appearance word.
struct LandmarkMeasurement {
  std::uint32_t landmark_id = 0;                  ///< [-]
  Eigen::Vector3d p_B = Eigen::Vector3d::Zero();  ///< measured position in the body frame [m]
  double sigma = 0.0;                             ///< nominal per-axis std of p_B [m]
  std::uint32_t word = 0;  ///< the appearance word seen (ObservedLandmark::word) [-]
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

/// Noisy measurements of the observed landmarks: p_B + sigma(d) n, n ~ N(0, I)
/// (isotropic) or p_B + R_B_C diag(s_lat, s_lat, s_z) n (stereo), or an
/// outlier offset. `T_B_C` is the camera in the body frame. Draws from `rng`
/// (one uniform and three normals per landmark, whatever the model).
std::vector<LandmarkMeasurement> measure_landmarks(std::span<const ObservedLandmark> observed,
                                                   const KeyframeConfig& config,
                                                   const geometry::SE3& T_B_C,
                                                   std::mt19937_64& rng);

/// Per-axis stds in the camera frame of a stereo measurement at z-depth z:
/// (z sigma_px / f, z sigma_px / f, z^2 sigma_d / (f b)) [m].
Eigen::Vector3d stereo_sigmas(double z, const StereoNoiseConfig& config);

}  // namespace fpx::explorer
