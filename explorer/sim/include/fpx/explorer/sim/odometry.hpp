#pragma once
// The odometry/SLAM model that stands in for ROVIOLI + maplab (README.md has
// the equations): a drifting VIO chain whose per-step noise grows with motion
// and with few tracked landmarks, divergence when landmarks stay too few,
// keyframes with noisy landmark measurements, loop closures by RANSAC 3D-3D
// alignment and a 4-DoF pose graph that corrects the current estimate.
//
// The simulator feeds it true poses; what it returns as the estimate is agent
// knowledge. Keyframe::truth is the only ground truth it hands out.

#include <cstdint>
#include <random>
#include <vector>

#include "fpx/explorer/sim/keyframes.hpp"
#include "fpx/explorer/sim/landmarks.hpp"
#include "fpx/explorer/sim/landmarks_observation.hpp"
#include "fpx/explorer/sim/loop_closure.hpp"
#include "fpx/explorer/sim/pose_graph.hpp"
#include "fpx/geometry/se3.hpp"

namespace fpx::explorer {

/// Random-walk drift: per step, with distance d [m] and rotation angle theta
/// [rad] of the true increment and f = 1 + k / max(1, n_tracked),
///   sigma_xy^2 = (s_pd^2 d + s_pr^2 theta) f^2,  sigma_z = vertical_ratio sigma_xy,
///   sigma_yaw^2 = (s_yd^2 d + s_yr^2 theta) f^2.
/// Variance proportional to motion keeps the drift independent of dt.
struct DriftConfig {
  double sigma_position_per_sqrt_m = 0.01;     ///< s_pd [m/sqrt(m)]
  double sigma_position_per_sqrt_rad = 0.005;  ///< s_pr [m/sqrt(rad)]
  double sigma_yaw_per_sqrt_m = 0.002;         ///< s_yd [rad/sqrt(m)]
  double sigma_yaw_per_sqrt_rad = 0.002;       ///< s_yr [rad/sqrt(rad)]
  double vertical_ratio = 0.5;                 ///< sigma_z / sigma_xy [-]
  double few_landmarks_gain = 20.0;            ///< k [-]
  /// Biased drift on top of the white noise above. The residual gyro bias
  /// b (yaw rate) starts at N(0, b0^2) and walks, b <- b + s_bw sqrt(dt) n;
  /// the yaw drifts by b dt every tick, hovering or not.
  double gyro_bias_sigma_rad_per_s = 0.0;        ///< b0 [rad/s]
  double gyro_bias_walk_rad_per_s_sqrt_s = 0.0;  ///< s_bw [rad/s/sqrt(s)]
  /// One scale error per run: every translation increment is multiplied by
  /// 1 + N(0, s^2) (monocular-inertial scale, a stereo pair's calibration) [-].
  double scale_error_sigma = 0.0;
  /// The pose graph is told this share of the true white-noise std (an
  /// over-confident estimator < 1); the bias and the scale error are not
  /// modelled at all [-].
  double believed_noise_share = 1.0;
};

/// Divergence: fewer than min_tracked landmarks for longer than min_duration
/// flags the estimator diverged (permanently). From then on the noise above is
/// multiplied by noise_factor and a time random walk is added:
///   sigma_xy^2 += s_pt^2 dt,  sigma_yaw^2 += s_yt^2 dt.
/// How the agent learns that its estimator diverged.
enum class DivergenceDetector : std::uint8_t {
  /// The simulator's own rule tells it at once (the `ideal` fidelity).
  kTruth,
  /// From what it observes (DivergenceConfig::observed_*): its feature count,
  /// spurious tracks included, staying low, or a loop closure whose
  /// correction (innovation) is too large to be drift. It learns late, may
  /// miss a divergence and may raise a false alarm.
  kObserved,
};

struct DivergenceConfig {
  std::size_t min_tracked = 5;             ///< N [-]
  double min_duration = 8.0;               ///< T [s]
  double noise_factor = 10.0;              ///< [-]
  double sigma_position_per_sqrt_s = 0.2;  ///< s_pt [m/sqrt(s)]
  double sigma_yaw_per_sqrt_s = 0.03;      ///< s_yt [rad/sqrt(s)]
  DivergenceDetector detector = DivergenceDetector::kTruth;
  /// kObserved: the VIO's own count n + Poisson(spurious) below
  /// observed_min_tracked for longer than observed_min_duration_s, or a loop
  /// correction beyond innovation_alarm_m, flags it (for the rest of the run).
  double spurious_tracks_mean = 2.0;      ///< mean spurious tracks per frame [-]
  std::size_t observed_min_tracked = 6;   ///< [-]
  double observed_min_duration_s = 12.0;  ///< [s]
  double innovation_alarm_m = 5.0;        ///< [m]
};

/// Floor-plan-aided SLAM (optional): accepted floor-plan localizations enter
/// the pose graph as absolute (x, y, yaw) constraints on the newest keyframe,
/// expressed as edges from the fixed gauge node 0 (so no unary factor is needed).
struct FloorPlanFixConfig {
  bool enabled = false;         ///< off: the plan only feeds the dafp cost
  double sigma_xy_m = 0.05;     ///< std of a fix per horizontal axis [m]
  double sigma_yaw_rad = 0.01;  ///< std of a fix's yaw [rad]
  double sigma_z_m = 1000.0;    ///< the plan says nothing of the height [m]
  std::uint32_t min_keyframes_between =
      5;  ///< one fix (and optimization) per this many keyframes [-]
};

struct OdometryConfig {
  double dt = 0.05;  ///< simulation step [s]; must equal the kinematics step
  ObservationConfig observation;
  DriftConfig drift;
  DivergenceConfig divergence;
  KeyframeConfig keyframes;
  LoopClosureConfig loop_closure;
  PoseGraphConfig pose_graph;
  bool enable_loop_closure = true;  ///< false: pure VIO (no pose graph)
  FloorPlanFixConfig floorplan_fix;
  /// Floors on the odometry-edge stds in the pose graph.
  double min_edge_sigma_translation = 1e-3;  ///< [m]
  double min_edge_sigma_yaw = 1e-4;          ///< [rad]
};

/// One generator per random subsystem, so changing one does not shift the others.
struct OdometryRngs {
  std::mt19937_64 observation;   ///< detection draws, observation subsets
  std::mt19937_64 drift;         ///< VIO increment noise
  std::mt19937_64 measurement;   ///< keyframe landmark measurement noise
  std::mt19937_64 loop_closure;  ///< RANSAC samples
  std::mt19937_64 bias;          ///< gyro bias and scale error
  std::mt19937_64 divergence;    ///< spurious tracks of the observed divergence detector
  /// Six generators seeded from `seed` through splitmix64 (in this order, so
  /// the first four are the same as with four).
  static OdometryRngs from_seed(std::uint64_t seed);
};

struct OdometryEvent {
  /// kDivergence: the true divergence (evaluation); kDivergenceDetected:
  /// when the agent learnt of one (DivergenceDetector).
  enum class Kind : std::uint8_t { kLoopClosure = 0, kDivergence = 1, kDivergenceDetected = 2 };
  Kind kind = Kind::kLoopClosure;
  std::int64_t tick = 0;                ///< [-]
  double time = 0.0;                    ///< [s]
  std::uint32_t keyframe = 0;           ///< new keyframe (loop) / last keyframe (divergence)
  std::uint32_t matched_keyframe = 0;   ///< older keyframe of a loop closure
  std::uint32_t shared_landmarks = 0;   ///< [-]
  std::uint32_t inliers = 0;            ///< [-]
  double correction_translation = 0.0;  ///< |change of the current position estimate| [m]
  double correction_yaw = 0.0;          ///< |change of the current yaw estimate| [rad]
  /// A loop closure whose relative pose is off the truth (evaluation only).
  bool false_match = false;
};

struct OdometryStep {
  geometry::SE3 T_W_B_est;    ///< current SLAM estimate (agent knowledge)
  std::size_t n_tracked = 0;  ///< landmarks observed at this step [-]
  bool keyframe_created = false;
  bool loop_closed = false;
  bool diverged = false;  ///< the estimator has diverged (now or before)
};

class OdometrySimulator {
 public:
  /// `grid` and `los` must outlive the simulator. The estimate starts at the
  /// true pose `T_W_B_start` (tick `start_tick`), which also makes keyframe 0.
  OdometrySimulator(const OdometryConfig& config, const LandmarkGrid& grid, const LineOfSight& los,
                    OdometryRngs rngs, const geometry::SE3& T_W_B_start,
                    std::int64_t start_tick = 0);

  /// Advances one tick to the true pose `T_W_B_true`.
  OdometryStep step(std::int64_t tick, const geometry::SE3& T_W_B_true);
  /// Floor-plan-aided SLAM: `fix` is the body's planar pose (x, y, yaw; its
  /// z is ignored) from the floor plan, now. Moved onto the newest keyframe
  /// along the odometry, it becomes an absolute constraint and the pose graph
  /// is optimized (at most once per min_keyframes_between keyframes; a
  /// keyframe takes one fix). Returns whether the estimate was updated.
  bool add_floorplan_fix(const Pose4& fix);
  std::size_t floorplan_fixes() const { return fix_edges_.size(); }

  geometry::SE3 estimate() const { return T_corr_ * T_O_B_; }
  /// The raw VIO pose T_O_B (odometry frame, before loop-closure corrections).
  const geometry::SE3& odometry_pose() const { return T_O_B_; }
  /// The pose graph's correction T_W_O (estimate = correction * odometry pose).
  const geometry::SE3& correction() const { return T_corr_; }
  const std::vector<Keyframe>& keyframes() const { return keyframes_; }
  /// The oldest keyframe an optimization may still move: the pose graph
  /// optimizes only the newest PoseGraphConfig::max_window keyframes, so
  /// older ones keep their estimates for good [-].
  std::uint32_t first_movable_keyframe() const;
  const std::vector<OdometryEvent>& events() const { return events_; }
  const std::vector<PoseGraphEdge>& loop_edges() const { return loop_edges_; }
  /// Odometry edges k-1 -> k with the stds the estimator believes.
  const std::vector<PoseGraphEdge>& odometry_edges() const { return odometry_edges_; }
  /// Floor-plan fixes: edges from the gauge node 0.
  const std::vector<PoseGraphEdge>& fix_edges() const { return fix_edges_; }
  /// Landmarks observed at the last step (exact, simulator side).
  const std::vector<ObservedLandmark>& last_observations() const { return observed_; }
  /// How many landmarks the VIO tracked at the last step: a count the
  /// estimator knows of itself (agent knowledge, unlike the observations).
  std::size_t tracked_landmarks() const { return tracked_believed_; }
  /// The true divergence (simulator and evaluation).
  bool diverged() const { return diverged_; }
  /// What the agent believes (DivergenceDetector): agent knowledge.
  bool divergence_detected() const { return detected_; }
  const LoopClosureStats& loop_closure_stats() const { return loop_stats_; }
  /// The per-run scale factor of the translation increments [-].
  double scale_factor() const { return scale_; }
  const OdometryConfig& config() const { return config_; }

 private:
  void add_keyframe(std::int64_t tick, const geometry::SE3& T_W_B_true);
  void update_divergence(std::int64_t tick, std::size_t n_true);
  void detect(std::int64_t tick);
  // A divergence event at `tick` on the newest keyframe.
  void push_event(OdometryEvent::Kind kind, std::int64_t tick);
  // The prior gate of a loop fit T_old_new (LoopClosureConfig::gate_sigmas).
  bool passes_gate(const Keyframe& old, const Keyframe& query,
                   const geometry::SE3& T_old_new) const;
  bool is_false_match(const geometry::RigidFit& fit,
                      const std::vector<std::uint8_t>& same_landmark) const;
  bool try_loop_closure(std::int64_t tick);
  // Optimizes the keyframes from `first_free` on with every edge; on success
  // moves them and the current estimate. False: Ceres found no usable solution.
  bool optimize_and_apply(std::uint32_t first_free);

  OdometryConfig config_;
  LandmarkObserver observer_;
  OdometryRngs rngs_;
  geometry::SE3 T_O_B_;   // raw VIO pose
  geometry::SE3 T_corr_;  // 4-DoF correction from the pose graph: T_W_B_est = T_corr T_O_B
  geometry::SE3 last_true_;
  std::vector<ObservedLandmark> observed_;
  double low_landmark_time_ = 0.0;  // [s]
  bool diverged_ = false;
  double low_observed_time_ = 0.0;  // [s], the detector's own
  bool detected_ = false;
  std::size_t tracked_believed_ = 0;
  double bias_ = 0.0;   // residual yaw-rate bias [rad/s]
  double scale_ = 1.0;  // translation scale factor [-]
  LoopClosureStats loop_stats_;
  // Accumulated variances since the last keyframe (odometry-edge sigmas).
  double var_xy_ = 0.0, var_z_ = 0.0, var_yaw_ = 0.0;
  std::vector<Keyframe> keyframes_;
  std::vector<PoseGraphEdge> odometry_edges_;
  std::vector<PoseGraphEdge> loop_edges_;
  std::vector<PoseGraphEdge> fix_edges_;  // floor-plan fixes (edges from node 0)
  std::int64_t last_fix_keyframe_ = -1;
  LoopCandidateIndex candidates_;
  std::int64_t last_closure_keyframe_ = -1;
  std::vector<OdometryEvent> events_;
};

}  // namespace fpx::explorer
