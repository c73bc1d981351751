#pragma once
// Which world landmarks the camera sees at a true body pose: frustum and
// range, grazing angle, a distance/angle-dependent detection probability and
// occlusion through a LineOfSight oracle (Embree in the full simulator, an
// analytic world in tests). Simulator side: it reads ground truth.

#include <Eigen/Core>
#include <cstdint>
#include <numbers>
#include <random>
#include <span>
#include <vector>

#include "fpx/explorer/sim/landmarks.hpp"
#include "fpx/geometry/se3.hpp"

namespace fpx::explorer {

/// Occlusion oracle. out[i] = 1 when the open segment from `from` to `to[i]`
/// hits no surface, else 0 (`out.size() == to.size()`). Implementations should
/// stop the ray slightly short of `to[i]`; callers already lift landmark
/// targets off their surface by ObservationConfig::surface_offset.
struct LineOfSight {
  virtual ~LineOfSight() = default;
  virtual void visible(const Eigen::Vector3d& from, std::span<const Eigen::Vector3d> to,
                       std::span<std::uint8_t> out) const = 0;
};

/// Optical frame of the camera in the body frame: z forward (= body x),
/// x right (= body -y), y down (= body -z).
geometry::SE3 default_camera_in_body();

struct CameraConfig {
  double horizontal_fov = 90.0 * std::numbers::pi / 180.0;  ///< full horizontal field of view [rad]
  double vertical_fov = 73.7 * std::numbers::pi / 180.0;    ///< full vertical field of view [rad]
  double min_range = 0.1;                                   ///< [m]
  double max_range = 5.0;                                   ///< [m]
  geometry::SE3 T_B_C = default_camera_in_body();           ///< camera pose in the body frame
};

struct ObservationConfig {
  CameraConfig camera;
  /// Largest angle between the surface normal and the direction to the camera [rad].
  double max_grazing_angle = 75.0 * std::numbers::pi / 180.0;
  /// Detection probability p = p_max (1 - c_d d / max_range) (1 - c_a alpha / max_grazing_angle).
  double detection_probability_max = 0.95;  ///< p_max [-]
  double detection_distance_falloff = 0.5;  ///< c_d [-], in [0, 1]
  double detection_angle_falloff = 0.5;     ///< c_a [-], in [0, 1]
  /// At most this many detected candidates go to the occlusion test per step
  /// (a seeded random subset beyond it) [-].
  std::size_t max_observations = 150;
  /// Occlusion targets are lifted this far along the landmark normal [m].
  double surface_offset = 0.01;
  /// Descriptor invariance: views of a landmark whose viewing angles
  /// (viewing_angle) fall in the same bin of this width see the same word,
  /// others unrelated words; 0: the word does not depend on the view [rad].
  double view_bin_rad = 0.0;
};

/// A landmark seen at one step (exact geometry; noise is added by keyframes).
struct ObservedLandmark {
  std::uint32_t id = 0;                           ///< landmark id [-]
  Eigen::Vector3d p_B = Eigen::Vector3d::Zero();  ///< true position in the body frame [m]
  double distance = 0.0;                          ///< camera-to-landmark distance [m]
  std::uint32_t word = 0;  ///< the appearance word seen from here (observed_word) [-]
};

class LandmarkObserver {
 public:
  /// `grid` and `los` must outlive the observer.
  LandmarkObserver(const ObservationConfig& config, const LandmarkGrid& grid,
                   const LineOfSight& los);
  /// Replaces `out` with the landmarks observed from the true pose `T_W_B`,
  /// sorted by id. Draws from `rng` (one uniform per frustum candidate, plus
  /// the subset choice when over the cap).
  void observe(const geometry::SE3& T_W_B, std::mt19937_64& rng,
               std::vector<ObservedLandmark>& out);
  const ObservationConfig& config() const { return config_; }

 private:
  ObservationConfig config_;
  const LandmarkGrid* grid_;
  const LineOfSight* los_;
  double tan_half_h_, tan_half_v_, cos_max_grazing_;
  // Scratch buffers reused across steps (no allocation in steady state).
  std::vector<std::uint32_t> cells_;
  std::vector<ObservedLandmark> candidates_;
  std::vector<Eigen::Vector3d> targets_;
  std::vector<std::uint8_t> visible_;
};

}  // namespace fpx::explorer
