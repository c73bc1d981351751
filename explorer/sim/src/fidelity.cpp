// The fidelity profiles, their validation, and how they map onto the
// modules' configs.

#include "fpx/explorer/sim/fidelity.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace fpx::explorer {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

FidelityConfig realistic() {
  FidelityConfig f;
  f.profile = "realistic";
  f.world = TrueWorld::kEnvironment;
  // Nguyen, Izadi, Lovell (2012), the Kinect's axial noise; dropouts at
  // grazing incidence and in the last metre of the range.
  f.depth = {0.0012, 0.0019, 0.4, 0.0001, 70.0 * kDeg, 85.0 * kDeg, 4.0};
  // EuRoC's stereo pair: f = 458 px, b = 0.11 m; sub-pixel disparity.
  f.landmarks.noise = MeasurementNoise::kStereo;
  f.landmarks.stereo = {458.0, 0.11, 0.5, 1.0};
  f.matching.match = LoopMatch::kWord;
  f.matching.appearance.enabled = true;
  f.matching.view_bin_rad = 40.0 * kDeg;
  f.matching.gate_sigmas = 3.0;
  f.matching.gate_min_m = 1.0;
  // Residual yaw-rate bias of an online-calibrated MEMS gyro, about 10 deg/h
  // (5 deg of yaw in 30 min without a loop), walking by 0.2 deg/h/sqrt(s)
  // (another 2.5 deg in 30 min: s_bw T^1.5 / sqrt(3)); 0.5 % scale error;
  // the estimator believes 80 % of its noise.
  f.drift = {.gyro_bias_sigma_rad_per_s = 5e-5,
             .gyro_bias_walk_rad_per_s_sqrt_s = 1e-6,
             .scale_error_sigma = 0.005,
             .believed_noise_share = 0.8};
  f.divergence.detector = DivergenceDetector::kObserved;
  return f;
}

FidelityConfig harsh() {
  FidelityConfig f = realistic();
  f.profile = "harsh";
  f.depth.sigma_0_m *= 2.0;
  f.depth.sigma_per_m2 *= 2.0;
  f.depth.sigma_angle_m *= 2.0;
  f.depth.dropout_angle_start_rad = 60.0 * kDeg;
  f.depth.dropout_angle_full_rad = 80.0 * kDeg;
  f.depth.dropout_range_start_m = 3.5;
  f.landmarks.stereo.disparity_sigma_px = 1.0;
  f.landmarks.stereo.pixel_sigma_px = 1.5;
  f.matching.appearance.vocabulary_textured = 2000;
  f.matching.appearance.vocabulary_sparse = 500;
  f.matching.appearance.wallpaper_density_per_m2 = 2.0;
  f.matching.view_bin_rad = 30.0 * kDeg;
  f.drift = {.gyro_bias_sigma_rad_per_s = 2e-4,
             .gyro_bias_walk_rad_per_s_sqrt_s = 5e-6,
             .scale_error_sigma = 0.01,
             .believed_noise_share = 0.6};
  f.divergence.spurious_tracks_mean = 4.0;
  f.divergence.observed_min_duration_s = 20.0;
  return f;
}

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("fidelity: ") + what);
}

}  // namespace

const char* to_string(FidelityProfile profile) {
  switch (profile) {
    case FidelityProfile::kIdeal:
      return "ideal";
    case FidelityProfile::kRealistic:
      return "realistic";
    case FidelityProfile::kHarsh:
      return "harsh";
  }
  return "unknown";
}

FidelityProfile default_profile() { return FidelityProfile::kRealistic; }

FidelityConfig fidelity_profile(FidelityProfile profile) {
  switch (profile) {
    case FidelityProfile::kIdeal:
      return FidelityConfig{};
    case FidelityProfile::kRealistic:
      return realistic();
    case FidelityProfile::kHarsh:
      return harsh();
  }
  throw std::invalid_argument("fidelity: unknown profile");
}

void FidelityConfig::validate() const {
  const DepthFidelity& d = depth;
  require(
      d.sigma_0_m >= 0.0 && d.sigma_per_m2 >= 0.0 && d.sigma_z0_m >= 0.0 && d.sigma_angle_m >= 0.0,
      "depth: noise terms must be >= 0");
  require(d.dropout_angle_start_rad >= 0.0 &&
              d.dropout_angle_full_rad >= d.dropout_angle_start_rad &&
              d.dropout_angle_full_rad <= 90.0 * kDeg + 1e-9,
          "depth: need 0 <= dropout_angle_start_deg <= dropout_angle_full_deg <= 90");
  require(d.dropout_range_start_m > 0.0, "depth: dropout_range_start_m must be > 0");
  const StereoNoiseConfig& s = landmarks.stereo;
  require(s.focal_px > 0.0 && s.baseline_m > 0.0, "landmarks: focal_px and baseline_m must be > 0");
  require(s.disparity_sigma_px >= 0.0 && s.pixel_sigma_px >= 0.0,
          "landmarks: disparity_sigma_px and pixel_sigma_px must be >= 0");
  matching.appearance.validate();
  require(matching.match == LoopMatch::kLandmarkId || matching.appearance.enabled,
          "matching: word matching needs the appearance words");
  require(matching.view_bin_rad >= 0.0 && matching.view_bin_rad <= std::numbers::pi,
          "matching: view_bin_deg must be in [0, 180]");
  require(matching.gate_sigmas >= 0.0 && matching.gate_min_m >= 0.0,
          "matching: gate_sigmas and gate_min_m must be >= 0");
  require(drift.gyro_bias_sigma_rad_per_s >= 0.0 && drift.gyro_bias_walk_rad_per_s_sqrt_s >= 0.0 &&
              drift.scale_error_sigma >= 0.0 && drift.scale_error_sigma < 0.2,
          "drift: bias terms must be >= 0 and scale_error_sigma in [0, 0.2)");
  require(drift.believed_noise_share > 0.0 && drift.believed_noise_share <= 10.0,
          "drift: believed_noise_share must be in (0, 10]");
  require(drift.white_noise_scale >= 0.0 && drift.white_noise_scale <= 10.0,
          "drift: white_noise_scale must be in [0, 10]");
  require(drift.vertical_noise_scale >= 0.0 && drift.vertical_noise_scale <= 10.0,
          "drift: vertical_noise_scale must be in [0, 10]");
  require(divergence.spurious_tracks_mean >= 0.0 && divergence.spurious_tracks_mean <= 50.0,
          "divergence: spurious_tracks_mean must be in [0, 50]");
  require(divergence.observed_min_duration_s >= 0.0 && divergence.innovation_alarm_m > 0.0,
          "divergence: observed_min_duration_s must be >= 0 and innovation_alarm_m > 0");
}

void apply_fidelity(const FidelityConfig& f, WorldConfig& world, SimulationConfig& sim) {
  f.validate();
  world.truth = f.world;
  world.appearance = f.matching.appearance;
  world.appearance.enabled = f.matching.match == LoopMatch::kWord;

  render::DepthCameraConfig& cam = sim.mapping.camera;
  cam.noise_stddev_m = f.depth.sigma_0_m;
  cam.noise_stddev_per_m2 = f.depth.sigma_per_m2;
  cam.noise_z0_m = f.depth.sigma_z0_m;
  cam.noise_angle_m = f.depth.sigma_angle_m;
  cam.dropout_angle_start_rad = f.depth.dropout_angle_start_rad;
  cam.dropout_angle_full_rad = f.depth.dropout_angle_full_rad;
  cam.dropout_range_start_m = f.depth.dropout_range_start_m;

  OdometryConfig& o = sim.odometry;
  o.keyframes.noise = f.landmarks.noise;
  o.keyframes.stereo = f.landmarks.stereo;
  o.observation.view_bin_rad = f.matching.view_bin_rad;
  o.loop_closure.match = f.matching.match;
  o.loop_closure.gate_sigmas = f.matching.gate_sigmas;
  o.loop_closure.gate_min_m = f.matching.gate_min_m;
  o.drift.gyro_bias_sigma_rad_per_s = f.drift.gyro_bias_sigma_rad_per_s;
  o.drift.gyro_bias_walk_rad_per_s_sqrt_s = f.drift.gyro_bias_walk_rad_per_s_sqrt_s;
  o.drift.scale_error_sigma = f.drift.scale_error_sigma;
  o.drift.believed_noise_share = f.drift.believed_noise_share;
  // Scales the caller's white noise (DriftConfig's defaults unless set).
  o.drift.sigma_position_per_sqrt_m *= f.drift.white_noise_scale;
  o.drift.sigma_position_per_sqrt_rad *= f.drift.white_noise_scale;
  o.drift.sigma_yaw_per_sqrt_m *= f.drift.white_noise_scale;
  o.drift.sigma_yaw_per_sqrt_rad *= f.drift.white_noise_scale;
  o.drift.vertical_ratio *= f.drift.vertical_noise_scale;
  o.divergence.detector = f.divergence.detector;
  o.divergence.spurious_tracks_mean = f.divergence.spurious_tracks_mean;
  o.divergence.observed_min_tracked = f.divergence.observed_min_tracked;
  o.divergence.observed_min_duration_s = f.divergence.observed_min_duration_s;
  o.divergence.innovation_alarm_m = f.divergence.innovation_alarm_m;
}

nlohmann::ordered_json fidelity_json(const FidelityConfig& f) {
  const auto& d = f.depth;
  const auto& s = f.landmarks.stereo;
  const auto& m = f.matching;
  const auto& a = m.appearance;
  nlohmann::ordered_json j;
  j["profile"] = f.profile;
  if (!f.source.empty()) j["source"] = f.source;
  j["world"] = f.world == TrueWorld::kPlan ? "plan" : "environment";
  j["depth"] = {{"sigma_0_m", d.sigma_0_m},
                {"sigma_per_m2", d.sigma_per_m2},
                {"sigma_z0_m", d.sigma_z0_m},
                {"sigma_angle_m", d.sigma_angle_m},
                {"dropout_angle_start_deg", d.dropout_angle_start_rad / kDeg},
                {"dropout_angle_full_deg", d.dropout_angle_full_rad / kDeg},
                {"dropout_range_start_m", d.dropout_range_start_m}};
  j["landmarks"] = {
      {"noise", f.landmarks.noise == MeasurementNoise::kStereo ? "stereo" : "isotropic"},
      {"focal_px", s.focal_px},
      {"baseline_m", s.baseline_m},
      {"disparity_sigma_px", s.disparity_sigma_px},
      {"pixel_sigma_px", s.pixel_sigma_px}};
  j["matching"] = {{"match", m.match == LoopMatch::kWord ? "words" : "landmark_id"},
                   {"vocabulary_textured", a.vocabulary_textured},
                   {"vocabulary_sparse", a.vocabulary_sparse},
                   {"wallpaper_density_per_m2", a.wallpaper_density_per_m2},
                   {"pattern_period_m", a.pattern_period_m},
                   {"pattern_cell_m", a.pattern_cell_m},
                   {"view_bin_deg", m.view_bin_rad / kDeg},
                   {"gate_sigmas", m.gate_sigmas},
                   {"gate_min_m", m.gate_min_m}};
  j["drift"] = {
      {"gyro_bias_deg_per_h", f.drift.gyro_bias_sigma_rad_per_s / kDeg * 3600.0},
      {"gyro_bias_walk_deg_per_h_sqrt_s", f.drift.gyro_bias_walk_rad_per_s_sqrt_s / kDeg * 3600.0},
      {"scale_error_sigma", f.drift.scale_error_sigma},
      {"believed_noise_share", f.drift.believed_noise_share},
      {"white_noise_scale", f.drift.white_noise_scale},
      {"vertical_noise_scale", f.drift.vertical_noise_scale}};
  j["divergence"] = {
      {"detector", f.divergence.detector == DivergenceDetector::kTruth ? "truth" : "observed"},
      {"spurious_tracks_mean", f.divergence.spurious_tracks_mean},
      {"observed_min_tracked", f.divergence.observed_min_tracked},
      {"observed_min_duration_s", f.divergence.observed_min_duration_s},
      {"innovation_alarm_m", f.divergence.innovation_alarm_m}};
  return j;
}

}  // namespace fpx::explorer
