#pragma once
// Simulation fidelity: how honest the simulated world and sensors are, in one
// typed configuration with named profiles. `ideal` is the kind world (the
// world is the plan, depth is exact, places are matched by true landmark id,
// drift is white noise, the agent learns of a divergence at once);
// `realistic` (the default everywhere) and `harsh` take each of those away.
// The configuration is split onto the modules' own configs by apply_fidelity.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fpx/explorer/sim/simulation.hpp"
#include "fpx/explorer/sim/world.hpp"

namespace fpx::explorer {

enum class FidelityProfile : std::uint8_t { kIdeal, kRealistic, kHarsh };

struct DepthFidelity {
  /// Axial noise sigma = sigma_0 + per_m2 (z - z0)^2 + angle / sqrt(z) theta^2 / (pi/2 - theta)^2
  /// (render::DepthCameraConfig; Nguyen et al. 2012).
  double sigma_0_m = 0.0;                               ///< [m]
  double sigma_per_m2 = 0.0;                            ///< [1/m]
  double sigma_z0_m = 0.0;                              ///< [m]
  double sigma_angle_m = 0.0;                           ///< [m^1.5]
  double dropout_angle_start_rad = 1.5707963267948966;  ///< incidence where dropouts start [rad]
  double dropout_angle_full_rad = 1.5707963267948966;   ///< ... and where every pixel drops [rad]
  double dropout_range_start_m = 1e9;  ///< dropouts rise from here to the max range [m]
};

struct LandmarkFidelity {
  MeasurementNoise noise = MeasurementNoise::kIsotropic;
  StereoNoiseConfig stereo;  ///< with MeasurementNoise::kStereo
};

struct MatchingFidelity {
  LoopMatch match = LoopMatch::kLandmarkId;  ///< kWord turns the appearance words on
  AppearanceConfig appearance;               ///< vocabularies and the wallpaper (kWord)
  double view_bin_rad = 0.0;                 ///< descriptor invariance (ObservationConfig) [rad]
  double gate_sigmas = 0.0;                  ///< prior gate of loop closures, 0: off [-]
  double gate_min_m = 1.0;                   ///< [m]
};

struct DriftFidelity {
  double gyro_bias_sigma_rad_per_s = 0.0;        ///< initial residual yaw-rate bias std [rad/s]
  double gyro_bias_walk_rad_per_s_sqrt_s = 0.0;  ///< its random walk [rad/s/sqrt(s)]
  double scale_error_sigma = 0.0;                ///< per-run scale error std [-]
  double believed_noise_share = 1.0;  ///< share of the true std the estimator believes [-]
  /// A factor on the white VIO noise of DriftConfig (s_pd, s_pr, s_yd, s_yr);
  /// 0 with the bias and scale terms at 0: odometry without drift [-], [0, 10].
  double white_noise_scale = 1.0;
  /// A factor on the white noise's vertical share (DriftConfig::vertical_ratio):
  /// 0 is an estimator whose height does not drift, as with a fused barometer
  /// or downward rangefinder [-], [0, 10].
  double vertical_noise_scale = 1.0;
};

struct DivergenceFidelity {
  DivergenceDetector detector = DivergenceDetector::kTruth;
  double spurious_tracks_mean = 2.0;      ///< [-]
  std::size_t observed_min_tracked = 6;   ///< [-]
  double observed_min_duration_s = 12.0;  ///< [s]
  double innovation_alarm_m = 5.0;        ///< [m]
};

struct FidelityConfig {
  std::string profile = "ideal";       ///< the named profile it is (or a file started from)
  std::string source;                  ///< the YAML file it was read from, empty for a profile
  TrueWorld world = TrueWorld::kPlan;  ///< kEnvironment: the environment's `world:` section
  DepthFidelity depth;
  LandmarkFidelity landmarks;
  MatchingFidelity matching;
  DriftFidelity drift;
  DivergenceFidelity divergence;
  /// std::invalid_argument naming the first bad field.
  void validate() const;
};

/// The named profiles. ideal: as above; realistic: the world of the
/// environment, Kinect-like depth noise with dropouts, stereo landmark noise,
/// bag-of-words matching with a prior gate, gyro bias and scale error in the
/// range published VIO reports on EuRoC, an estimator believing 80 % of its
/// noise, divergence learnt from what the agent observes; harsh: more of each.
FidelityConfig fidelity_profile(FidelityProfile profile);
/// "ideal", "realistic", "harsh".
const char* to_string(FidelityProfile profile);
FidelityProfile default_profile();  ///< realistic

/// A profile name or a fidelity YAML (`profile: NAME` to start from, default
/// realistic, then any of the sections depth, landmarks, matching, drift,
/// divergence and the key world: plan|environment). Unknown keys or values
/// are geometry::InputError listing the valid ones.
FidelityConfig read_fidelity(const std::string& name_or_file);

/// Writes the fidelity onto the modules' configs.
void apply_fidelity(const FidelityConfig& fidelity, WorldConfig& world, SimulationConfig& sim);

/// The profile and every parameter, in YAML units (degrees where the YAML has
/// degrees), for summary.json, manifests and reports.
nlohmann::ordered_json fidelity_json(const FidelityConfig& fidelity);

}  // namespace fpx::explorer
