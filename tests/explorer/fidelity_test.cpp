// The sensor and drift models of the fidelity profiles against their
// equations (statistics over many draws), the observed divergence detector,
// the fidelity YAML adapter, and `ideal` leaving today's simulation as it was.

#include "fpx/explorer/sim/fidelity.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "box_world.hpp"
#include "fpx/explorer/sim/kinematics.hpp"
#include "fpx/explorer/sim/odometry.hpp"
#include "fpx/geometry/input_error.hpp"

namespace fpx::explorer {
namespace {

using geometry::TextureClass;

struct Room {
  geometry::TriangleMesh mesh;
  std::vector<test::Box> solids;
};

Room room(TextureClass walls) {
  Room r;
  test::add_box_faces(r.mesh, {{0, 0, 0}, {10, 10, 3}}, true, walls, walls);
  return r;
}

struct Stats {
  double sum = 0.0, sum2 = 0.0;
  std::size_t n = 0;
  void add(double x) {
    sum += x;
    sum2 += x * x;
    ++n;
  }
  double mean() const { return sum / double(n); }
  double stddev() const { return std::sqrt(sum2 / double(n) - mean() * mean()); }
};

TEST(LandmarkNoise, StereoNoiseHasItsStdAlongEachCameraAxis) {
  KeyframeConfig config;
  config.noise = MeasurementNoise::kStereo;
  config.outlier_probability = 0.0;
  const geometry::SE3 T_B_C = default_camera_in_body();
  const Eigen::Vector3d p_B(3.0, 0.5, -0.2);  // z = 3 m ahead of the camera
  const std::vector<ObservedLandmark> observed(20000, ObservedLandmark{7, p_B, p_B.norm(), 0});
  std::mt19937_64 rng(5);
  const auto measured = measure_landmarks(observed, config, T_B_C, rng);
  std::array<Stats, 3> axis;
  for (const LandmarkMeasurement& m : measured) {
    const Eigen::Vector3d e_C = T_B_C.rotation_matrix().transpose() * (m.p_B - p_B);
    for (int k = 0; k < 3; ++k) axis[std::size_t(k)].add(e_C(k));
  }
  const double z = 3.0, f = 458.0, b = 0.11;
  const Eigen::Vector3d expected(z * 1.0 / f, z * 1.0 / f, z * z * 0.5 / (f * b));
  for (int k = 0; k < 3; ++k) {
    // 20 000 draws: the std's standard error is 0.5 %.
    EXPECT_NEAR(axis[std::size_t(k)].stddev(), expected(k), 0.03 * expected(k)) << "axis " << k;
    EXPECT_NEAR(axis[std::size_t(k)].mean(), 0.0, 0.03 * expected(k)) << "axis " << k;
  }
  EXPECT_NEAR(expected(2), 0.0893, 1e-4);  // far points are poor in depth
  EXPECT_NEAR(measured.front().sigma, expected.norm() / std::sqrt(3.0), 1e-12);
}

// Hovers for `seconds` in a textured room and returns the yaw error.
double hover_yaw_error(const OdometryConfig& cfg, std::uint64_t seed, double seconds) {
  const Room r = room(TextureClass::kTextured);
  std::mt19937_64 lm_rng(1);
  const LandmarkGrid grid(sample_landmarks(r.mesh, {}, lm_rng));
  const test::BoxLineOfSight los(r.solids);
  const geometry::SE3 T_W_B(Eigen::Quaterniond::Identity(), Eigen::Vector3d(2, 5, 1.5));
  OdometrySimulator odo(cfg, grid, los, OdometryRngs::from_seed(seed), T_W_B);
  const auto ticks = static_cast<std::int64_t>(std::llround(seconds / cfg.dt));
  for (std::int64_t t = 1; t <= ticks; ++t) odo.step(t, T_W_B);
  return yaw_of(odo.estimate().rotation_matrix());
}

TEST(BiasedDrift, GyroBiasDriftsTheYawWhileHovering) {
  OdometryConfig cfg;
  cfg.enable_loop_closure = false;
  EXPECT_EQ(hover_yaw_error(cfg, 1, 20.0), 0.0);  // white drift: hovering drifts nothing
  cfg.drift.gyro_bias_sigma_rad_per_s = 1e-3;
  Stats constant;
  for (std::uint64_t s = 1; s <= 300; ++s) constant.add(hover_yaw_error(cfg, s, 20.0));
  // yaw(T) = b0 T, b0 ~ N(0, 1e-3^2): std 0.02 rad after 20 s (300 draws: 4 % error).
  EXPECT_NEAR(constant.stddev(), 0.02, 0.2 * 0.02);
  cfg.drift.gyro_bias_sigma_rad_per_s = 0.0;
  cfg.drift.gyro_bias_walk_rad_per_s_sqrt_s = 1e-3;
  Stats walk;
  for (std::uint64_t s = 1; s <= 300; ++s) walk.add(hover_yaw_error(cfg, s, 20.0));
  // Integrated random walk: var(yaw(T)) = s_bw^2 T^3 / 3.
  EXPECT_NEAR(walk.stddev(), 1e-3 * std::sqrt(8000.0 / 3.0), 0.2 * 1e-3 * std::sqrt(8000.0 / 3.0));
}

TEST(BiasedDrift, ScaleErrorScalesEveryTranslation) {
  OdometryConfig cfg;
  cfg.enable_loop_closure = false;
  cfg.drift.sigma_position_per_sqrt_m = cfg.drift.sigma_position_per_sqrt_rad = 0.0;
  cfg.drift.sigma_yaw_per_sqrt_m = cfg.drift.sigma_yaw_per_sqrt_rad = 0.0;
  cfg.drift.scale_error_sigma = 0.01;
  const Room r = room(TextureClass::kTextured);
  std::mt19937_64 lm_rng(1);
  const LandmarkGrid grid(sample_landmarks(r.mesh, {}, lm_rng));
  const test::BoxLineOfSight los(r.solids);
  Stats scale;
  for (std::uint64_t s = 1; s <= 400; ++s) {
    const Waypoint start{{1, 5, 1.5}, 0.0};
    WaypointFollower follower({}, start);
    follower.push({{9, 5, 1.5}, 0.0});
    OdometrySimulator odo(cfg, grid, los, OdometryRngs::from_seed(s), follower.state().T_W_B);
    if (s <= 3) {
      while (!follower.idle()) {
        const MavState& m = follower.step();
        odo.step(m.tick, m.T_W_B);
      }
      // 8 m flown, 8 s measured: the odometry's distance is the scale times the truth.
      const double flown = (odo.odometry_pose().translation - start.position).norm();
      EXPECT_NEAR(flown, 8.0 * odo.scale_factor(), 1e-9);
    }
    scale.add(odo.scale_factor() - 1.0);
  }
  EXPECT_NEAR(scale.stddev(), 0.01, 0.0015);
  EXPECT_NEAR(scale.mean(), 0.0, 0.0015);
}

TEST(BiasedDrift, TheEstimatorBelievesItsShareOfTheNoise) {
  const Room r = room(TextureClass::kTextured);
  std::mt19937_64 lm_rng(1);
  const LandmarkGrid grid(sample_landmarks(r.mesh, {}, lm_rng));
  const test::BoxLineOfSight los(r.solids);
  auto edges = [&](double share) {
    OdometryConfig cfg;
    cfg.enable_loop_closure = false;
    cfg.drift.believed_noise_share = share;
    WaypointFollower follower({}, {{1, 5, 1.5}, 0.0});
    follower.push({{9, 5, 1.5}, 0.0});
    OdometrySimulator odo(cfg, grid, los, OdometryRngs::from_seed(3), follower.state().T_W_B);
    while (!follower.idle()) {
      const MavState& m = follower.step();
      odo.step(m.tick, m.T_W_B);
    }
    return odo.odometry_edges();
  };
  const auto full = edges(1.0), half = edges(0.5);
  ASSERT_EQ(full.size(), half.size());
  ASSERT_GE(full.size(), 10u);
  for (std::size_t k = 0; k < full.size(); ++k) {
    if (full[k].sigma_translation.x() > 2e-3) {
      EXPECT_NEAR(half[k].sigma_translation.x(), 0.5 * full[k].sigma_translation.x(), 1e-12);
    }
  }
}

TEST(ObservedDivergence, TheAgentLearnsLateOrNotAtAll) {
  const Room r = room(TextureClass::kUntextured);  // no landmarks: the VIO diverges
  const LandmarkGrid grid(std::vector<Landmark>{});
  const test::BoxLineOfSight los(r.solids);
  auto detected_at = [&](DivergenceDetector detector, double spurious) {
    OdometryConfig cfg;
    cfg.divergence.detector = detector;
    cfg.divergence.spurious_tracks_mean = spurious;
    const geometry::SE3 T(Eigen::Quaterniond::Identity(), Eigen::Vector3d(5, 5, 1.5));
    OdometrySimulator odo(cfg, grid, los, OdometryRngs::from_seed(1), T);
    double truth = -1.0, detected = -1.0;
    for (std::int64_t t = 1; t <= 800; ++t) {  // 40 s
      odo.step(t, T);
      const double time = double(t) * cfg.dt;
      if (odo.diverged() && truth < 0.0) truth = time;
      if (odo.divergence_detected() && detected < 0.0) detected = time;
    }
    EXPECT_NEAR(truth, 8.0, 0.06);  // the simulator's rule: fewer than 5 for over 8 s
    return detected;
  };
  EXPECT_NEAR(detected_at(DivergenceDetector::kTruth, 0.0), 8.0, 0.06);
  // Its own count stays below 6 for over 12 s: learnt 4 s after the truth.
  EXPECT_NEAR(detected_at(DivergenceDetector::kObserved, 0.0), 12.0, 0.06);
  // Spurious tracks (mean 10) keep its count up: a divergence it never sees.
  EXPECT_EQ(detected_at(DivergenceDetector::kObserved, 10.0), -1.0);
}

std::string write_temp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path.string();
}

std::string error_of(const std::string& path) {
  try {
    read_fidelity(path);
  } catch (const geometry::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(FidelityYaml, ProfilesOverridesAndUnknownKeys) {
  EXPECT_EQ(fidelity_json(read_fidelity("ideal")), fidelity_json(FidelityConfig{}));
  EXPECT_EQ(read_fidelity("realistic").world, TrueWorld::kEnvironment);
  const std::string over = write_temp("fpx_fidelity_over.yaml",
                                      "profile: harsh\ndrift: {scale_error_sigma: 0.02}\n"
                                      "matching: {view_bin_deg: 45}\nworld: plan\n");
  const FidelityConfig f = read_fidelity(over);
  EXPECT_EQ(f.profile, "harsh");
  EXPECT_DOUBLE_EQ(f.drift.scale_error_sigma, 0.02);
  EXPECT_NEAR(f.matching.view_bin_rad, 45.0 * std::numbers::pi / 180.0, 1e-12);
  EXPECT_EQ(f.world, TrueWorld::kPlan);
  EXPECT_DOUBLE_EQ(f.drift.believed_noise_share, 0.6);  // the rest is harsh's

  EXPECT_NE(error_of(write_temp("fpx_fidelity_bad1.yaml", "drift: {scale: 1}\n"))
                .find("drift: unknown key 'scale' (valid: believed_noise_share, "
                      "gyro_bias_deg_per_h, gyro_bias_walk_deg_per_h_sqrt_s, scale_error_sigma, "
                      "vertical_noise_scale, white_noise_scale)"),
            std::string::npos);
  EXPECT_NE(
      error_of(write_temp("fpx_fidelity_bad2.yaml", "sensor: {}\n")).find("unknown key 'sensor'"),
      std::string::npos);
  EXPECT_NE(error_of(write_temp("fpx_fidelity_bad3.yaml", "profile: kind\n"))
                .find("unknown value 'kind' (valid: harsh, ideal, realistic)"),
            std::string::npos);
  EXPECT_NE(error_of(write_temp("fpx_fidelity_bad4.yaml", "landmarks: {noise: laser}\n"))
                .find("'noise': unknown value 'laser'"),
            std::string::npos);
  EXPECT_NE(error_of(write_temp("fpx_fidelity_bad5.yaml", "depth: {dropout_angle_full_deg: 95}\n"))
                .find("dropout_angle"),
            std::string::npos);
  EXPECT_NE(error_of("no-such-profile").find("not a fidelity profile"), std::string::npos);
}

TEST(FidelityYaml, WhatASummaryRecordsReadsBackAsTheSameFidelity) {
  for (const FidelityProfile p :
       {FidelityProfile::kIdeal, FidelityProfile::kRealistic, FidelityProfile::kHarsh}) {
    const nlohmann::ordered_json written = fidelity_json(fidelity_profile(p));
    // JSON is YAML: the summary's record is a fidelity file.
    const std::string path =
        write_temp(std::string("fpx_fidelity_") + to_string(p) + ".yaml", written.dump(2));
    nlohmann::ordered_json read = fidelity_json(read_fidelity(path));
    read.erase("source");
    EXPECT_EQ(read, written) << to_string(p);
  }
}

// One loop of the textured room (four corners, a turn at each) flown with
// `cfg`: the true and the estimated position at every tick.
struct LoopFlight {
  std::vector<Eigen::Vector3d> truth, estimate;
};
LoopFlight fly_room_loop(const OdometryConfig& cfg) {
  const Room r = room(TextureClass::kTextured);
  std::mt19937_64 lm_rng(1);
  const LandmarkGrid grid(sample_landmarks(r.mesh, {}, lm_rng));
  const test::BoxLineOfSight los(r.solids);
  WaypointFollower follower({}, {{1, 1, 1.5}, 0.0});
  for (const Waypoint& w : {Waypoint{{9, 1, 1.5}, 1.0}, Waypoint{{9, 9, 1.5}, 2.5},
                            Waypoint{{1, 9, 1.5}, -2.0}, Waypoint{{1, 1, 1.5}, 0.0}})
    follower.push(w);
  OdometrySimulator odo(cfg, grid, los, OdometryRngs::from_seed(9), follower.state().T_W_B);
  LoopFlight out;
  while (!follower.idle()) {
    const MavState& m = follower.step();
    out.truth.push_back(m.T_W_B.translation);
    out.estimate.push_back(odo.step(m.tick, m.T_W_B).T_W_B_est.translation);
  }
  return out;
}

TEST(Fidelity, IdealLeavesTodaysSimulationAsItWas) {
  WorldConfig world;
  SimulationConfig sim;
  apply_fidelity(fidelity_profile(FidelityProfile::kIdeal), world, sim);
  EXPECT_EQ(world.truth, TrueWorld::kPlan);
  EXPECT_FALSE(world.appearance.enabled);
  EXPECT_FALSE(render::DepthCamera(sim.mapping.camera).noisy());
  // The same flight with the ideal-applied and the untouched odometry config:
  // the same estimates, bit for bit.
  EXPECT_EQ(fly_room_loop(sim.odometry).estimate, fly_room_loop(OdometryConfig{}).estimate);
}

// white_noise_scale multiplies the white noise: 0 with the bias and scale
// terms at 0 flies a loop of the textured room without drift (the estimate is
// the truth); 2 doubles each std.
TEST(Fidelity, WhiteNoiseScaleZeroIsOdometryWithoutDrift) {
  FidelityConfig f = fidelity_profile(FidelityProfile::kRealistic);
  f.drift = {.believed_noise_share = 0.8, .white_noise_scale = 0.0};
  WorldConfig world;
  SimulationConfig sim;
  apply_fidelity(f, world, sim);
  const LoopFlight flight = fly_room_loop(sim.odometry);
  ASSERT_FALSE(flight.truth.empty());
  double largest_error_m = 0.0;
  for (std::size_t k = 0; k < flight.truth.size(); ++k)
    largest_error_m = std::max(largest_error_m, (flight.estimate[k] - flight.truth[k]).norm());
  EXPECT_LT(largest_error_m, 1e-9);

  f.drift.white_noise_scale = 2.0;
  SimulationConfig doubled;
  apply_fidelity(f, world, doubled);
  const DriftConfig d0;
  EXPECT_DOUBLE_EQ(doubled.odometry.drift.sigma_position_per_sqrt_m,
                   2.0 * d0.sigma_position_per_sqrt_m);
  EXPECT_DOUBLE_EQ(doubled.odometry.drift.sigma_yaw_per_sqrt_rad, 2.0 * d0.sigma_yaw_per_sqrt_rad);
  f.drift.white_noise_scale = -1.0;
  EXPECT_THROW(f.validate(), std::invalid_argument);
}

// vertical_noise_scale 0: the same loop drifts horizontally as before (the
// draws are the same) while the estimate's height stays the true height.
TEST(Fidelity, VerticalNoiseScaleZeroKeepsTheHeightAndTheHorizontalDrift) {
  FidelityConfig f = fidelity_profile(FidelityProfile::kRealistic);
  f.drift = {.believed_noise_share = 0.8, .vertical_noise_scale = 0.0};
  WorldConfig world;
  SimulationConfig flat, drifting;
  apply_fidelity(f, world, flat);
  f.drift.vertical_noise_scale = 1.0;
  apply_fidelity(f, world, drifting);
  EXPECT_DOUBLE_EQ(flat.odometry.drift.vertical_ratio, 0.0);
  EXPECT_DOUBLE_EQ(drifting.odometry.drift.vertical_ratio, DriftConfig{}.vertical_ratio);
  const LoopFlight a = fly_room_loop(flat.odometry);
  const LoopFlight b = fly_room_loop(drifting.odometry);
  ASSERT_EQ(a.truth.size(), b.truth.size());
  double largest_z_m = 0.0, largest_z_drifting_m = 0.0, largest_xy_m = 0.0;
  for (std::size_t k = 0; k < a.truth.size(); ++k) {
    largest_z_m = std::max(largest_z_m, std::abs(a.estimate[k].z() - a.truth[k].z()));
    largest_z_drifting_m =
        std::max(largest_z_drifting_m, std::abs(b.estimate[k].z() - b.truth[k].z()));
    largest_xy_m = std::max(largest_xy_m, (a.estimate[k] - a.truth[k]).head<2>().norm());
    EXPECT_NEAR((a.estimate[k] - b.estimate[k]).head<2>().norm(), 0.0, 1e-12) << k;
  }
  EXPECT_LT(largest_z_m, 1e-12);
  EXPECT_GT(largest_z_drifting_m, 1e-3);
  EXPECT_GT(largest_xy_m, 1e-3);
  f.drift.vertical_noise_scale = 11.0;
  EXPECT_THROW(f.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace fpx::explorer
