#include "fpx/explorer/sim/odometry.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <utility>

#include "fpx/geometry/portable_random.hpp"

namespace fpx::explorer {
namespace {

Eigen::Matrix3d rot_z(double yaw) {
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

}  // namespace

OdometryRngs OdometryRngs::from_seed(std::uint64_t seed) {
  std::uint64_t s = seed;
  OdometryRngs r;
  r.observation.seed(geometry::splitmix64(s));
  r.drift.seed(geometry::splitmix64(s));
  r.measurement.seed(geometry::splitmix64(s));
  r.loop_closure.seed(geometry::splitmix64(s));
  r.bias.seed(geometry::splitmix64(s));
  r.divergence.seed(geometry::splitmix64(s));
  return r;
}

OdometrySimulator::OdometrySimulator(const OdometryConfig& config, const LandmarkGrid& grid,
                                     const LineOfSight& los, OdometryRngs rngs,
                                     const geometry::SE3& T_W_B_start, std::int64_t start_tick)
    : config_(config),
      observer_(config.observation, grid, los),
      rngs_(std::move(rngs)),
      T_O_B_(T_W_B_start),
      last_true_(T_W_B_start),
      candidates_(config.loop_closure.match) {
  const DriftConfig& dr = config_.drift;
  // Their own stream: the white-noise draws stay the same with or without them.
  bias_ = dr.gyro_bias_sigma_rad_per_s * geometry::normal01(rngs_.bias);
  scale_ = 1.0 + dr.scale_error_sigma * geometry::normal01(rngs_.bias);
  observer_.observe(T_W_B_start, rngs_.observation, observed_);
  tracked_believed_ = observed_.size();
  add_keyframe(start_tick, T_W_B_start);
}

namespace {

// Poisson(mean) by Knuth's product of uniforms (small means only).
std::size_t poisson(double mean, std::mt19937_64& rng) {
  if (!(mean > 0.0)) return 0;
  const double limit = std::exp(-mean);
  std::size_t k = 0;
  for (double p = geometry::uniform01(rng); p > limit; p *= geometry::uniform01(rng)) ++k;
  return k;
}

}  // namespace

void OdometrySimulator::update_divergence(std::int64_t tick, std::size_t n) {
  const DivergenceConfig& dc = config_.divergence;
  low_landmark_time_ = n < dc.min_tracked ? low_landmark_time_ + config_.dt : 0.0;
  if (!diverged_ && low_landmark_time_ > dc.min_duration) {
    diverged_ = true;
    push_event(OdometryEvent::Kind::kDivergence, tick);
  }
  if (dc.detector == DivergenceDetector::kTruth) {
    tracked_believed_ = n;
    detected_ = diverged_;
    return;
  }
  // What the VIO counts of itself: its true tracks plus spurious ones.
  tracked_believed_ = n + poisson(dc.spurious_tracks_mean, rngs_.divergence);
  low_observed_time_ =
      tracked_believed_ < dc.observed_min_tracked ? low_observed_time_ + config_.dt : 0.0;
  if (low_observed_time_ > dc.observed_min_duration_s) detect(tick);
}

void OdometrySimulator::detect(std::int64_t tick) {
  if (detected_) return;
  detected_ = true;
  push_event(OdometryEvent::Kind::kDivergenceDetected, tick);
}

void OdometrySimulator::push_event(OdometryEvent::Kind kind, std::int64_t tick) {
  OdometryEvent e;
  e.kind = kind;
  e.tick = tick;
  e.time = static_cast<double>(tick) * config_.dt;
  e.keyframe = keyframes_.back().id;
  events_.push_back(e);
}

OdometryStep OdometrySimulator::step(std::int64_t tick, const geometry::SE3& T_W_B_true) {
  OdometryStep out;
  // True increment between ticks, in the previous body frame.
  const geometry::SE3 delta = last_true_.inverse() * T_W_B_true;
  last_true_ = T_W_B_true;
  const double d = delta.translation.norm();
  const double theta = geometry::rotation_angle(delta.rotation);

  observer_.observe(T_W_B_true, rngs_.observation, observed_);
  const std::size_t n = observed_.size();
  out.n_tracked = n;

  const DivergenceConfig& dc = config_.divergence;
  update_divergence(tick, n);

  // Noise variances of this increment (DriftConfig / DivergenceConfig).
  const DriftConfig& dr = config_.drift;
  const double f = 1.0 + dr.few_landmarks_gain / std::max(1.0, static_cast<double>(n));
  double var_xy = (dr.sigma_position_per_sqrt_m * dr.sigma_position_per_sqrt_m * d +
                   dr.sigma_position_per_sqrt_rad * dr.sigma_position_per_sqrt_rad * theta) *
                  f * f;
  double var_yaw = (dr.sigma_yaw_per_sqrt_m * dr.sigma_yaw_per_sqrt_m * d +
                    dr.sigma_yaw_per_sqrt_rad * dr.sigma_yaw_per_sqrt_rad * theta) *
                   f * f;
  if (diverged_) {
    const double g = dc.noise_factor * dc.noise_factor;
    var_xy = var_xy * g + dc.sigma_position_per_sqrt_s * dc.sigma_position_per_sqrt_s * config_.dt;
    var_yaw = var_yaw * g + dc.sigma_yaw_per_sqrt_s * dc.sigma_yaw_per_sqrt_s * config_.dt;
  }
  const double var_z = var_xy * dr.vertical_ratio * dr.vertical_ratio;
  var_xy_ += var_xy;
  var_z_ += var_z;
  var_yaw_ += var_yaw;

  // Propagate the VIO chain with the exact increment, then perturb it on the
  // left by a yaw rotation about the body position and a translation in the
  // yaw-aligned frame, so roll and pitch stay exact.
  geometry::SE3 delta_vio = delta;
  delta_vio.translation *= scale_;
  T_O_B_ = T_O_B_ * delta_vio;
  const double sxy = std::sqrt(var_xy), sz = std::sqrt(var_z), syaw = std::sqrt(var_yaw);
  double n_yaw = syaw * geometry::normal01(rngs_.drift);
  if (dr.gyro_bias_walk_rad_per_s_sqrt_s > 0.0)
    bias_ +=
        dr.gyro_bias_walk_rad_per_s_sqrt_s * std::sqrt(config_.dt) * geometry::normal01(rngs_.bias);
  n_yaw += bias_ * config_.dt;
  // One draw per statement: the order of a call's arguments is unspecified (clang
  // and GCC differ). z, y, x is the order GCC gave the former constructor call.
  const double n_z = sz * geometry::normal01(rngs_.drift);
  const double n_y = sxy * geometry::normal01(rngs_.drift);
  const double n_x = sxy * geometry::normal01(rngs_.drift);
  const Eigen::Vector3d n_p(n_x, n_y, n_z);
  const Eigen::Matrix3d R_yaw = rot_z(yaw_of(T_O_B_.rotation_matrix()));
  T_O_B_ = geometry::SE3(Eigen::Quaterniond(rot_z(n_yaw)) * T_O_B_.rotation,
                         T_O_B_.translation + R_yaw * n_p);

  if (keyframe_due(keyframes_.back().T_O_B, T_O_B_, config_.keyframes)) {
    add_keyframe(tick, T_W_B_true);
    out.keyframe_created = true;
    if (config_.enable_loop_closure) out.loop_closed = try_loop_closure(tick);
  }
  out.T_W_B_est = estimate();
  out.diverged = diverged_;
  return out;
}

void OdometrySimulator::add_keyframe(std::int64_t tick, const geometry::SE3& T_W_B_true) {
  Keyframe kf;
  kf.id = static_cast<std::uint32_t>(keyframes_.size());
  kf.tick = tick;
  kf.time = static_cast<double>(tick) * config_.dt;
  kf.T_O_B = T_O_B_;
  kf.T_W_B = estimate();
  kf.measurements = measure_landmarks(observed_, config_.keyframes,
                                      config_.observation.camera.T_B_C, rngs_.measurement);
  kf.truth.T_W_B = T_W_B_true;
  if (!keyframes_.empty()) {
    PoseGraphEdge e =
        relative_edge(kf.id - 1, kf.id, to_pose4(keyframes_.back().T_O_B), to_pose4(kf.T_O_B));
    // What the estimator believes of its noise (DriftConfig::believed_noise_share).
    const double share = config_.drift.believed_noise_share;
    const double sxy = std::max(config_.min_edge_sigma_translation, share * std::sqrt(var_xy_));
    const double sz = std::max(config_.min_edge_sigma_translation, share * std::sqrt(var_z_));
    e.sigma_translation = Eigen::Vector3d(sxy, sxy, sz);
    e.sigma_yaw = std::max(config_.min_edge_sigma_yaw, share * std::sqrt(var_yaw_));
    odometry_edges_.push_back(e);
  }
  var_xy_ = var_z_ = var_yaw_ = 0.0;
  candidates_.add(kf);
  keyframes_.push_back(std::move(kf));
}

bool OdometrySimulator::try_loop_closure(std::int64_t tick) {
  const LoopClosureConfig& lc = config_.loop_closure;
  const Keyframe& query = keyframes_.back();
  if (last_closure_keyframe_ >= 0 &&
      query.id < std::uint32_t(last_closure_keyframe_) + lc.min_keyframes_between_closures)
    return false;
  const auto match = candidates_.best_candidate(query, keyframes_, lc);
  if (!match) return false;
  ++loop_stats_.candidates;
  const Keyframe& old = keyframes_[*match];
  Eigen::Matrix3Xd p_old, p_new;
  std::vector<std::uint8_t> same_landmark;  // evaluation only
  shared_measurements(old, query, p_old, p_new, lc.match, &same_landmark);
  const geometry::RigidFit rel =
      geometry::ransac_rigid(p_old, p_new, lc.ransac, rngs_.loop_closure);
  if (!rel.ok) {
    ++loop_stats_.rejected;
    return false;
  }
  if (!passes_gate(old, query, rel.T_a_b)) {
    ++loop_stats_.rejected;
    ++loop_stats_.rejected_gate;
    return false;
  }

  // 4-DoF edge old -> new. With R = R_W_old (roll/pitch exact in the raw
  // odometry, its yaw cancels): t = Rz(yaw(R))^T R t_old_new,
  // yaw_ij = yaw(R R_old_new) - yaw(R).
  const Eigen::Matrix3d R_old = old.T_O_B.rotation_matrix();
  const double yaw_old = yaw_of(R_old);
  PoseGraphEdge loop;
  loop.i = old.id;
  loop.j = query.id;
  loop.t_ij = rot_z(yaw_old).transpose() * (R_old * rel.T_a_b.translation);
  loop.yaw_ij = yaw_of(R_old * rel.T_a_b.rotation_matrix()) - yaw_old;
  loop.yaw_ij = std::remainder(loop.yaw_ij, 2.0 * std::numbers::pi);
  loop.sigma_translation = Eigen::Vector3d::Constant(lc.edge_sigma_translation);
  loop.sigma_yaw = lc.edge_sigma_yaw;
  loop.robust = true;
  loop_edges_.push_back(loop);

  // Optimize the newest keyframes after the matched one (at most max_window),
  // warm-started from the current estimates; older ones stay fixed.
  const geometry::SE3 before = estimate();
  if (!optimize_and_apply(old.id + 1)) {
    loop_edges_.pop_back();
    ++loop_stats_.rejected;
    return false;
  }
  const geometry::SE3 after = estimate();
  last_closure_keyframe_ = query.id;
  ++loop_stats_.accepted;
  const bool false_match = is_false_match(rel, same_landmark);
  if (false_match) ++loop_stats_.false_accepted;

  OdometryEvent e;
  e.kind = OdometryEvent::Kind::kLoopClosure;
  e.tick = tick;
  e.time = static_cast<double>(tick) * config_.dt;
  e.keyframe = query.id;
  e.matched_keyframe = old.id;
  e.shared_landmarks = static_cast<std::uint32_t>(p_old.cols());
  e.inliers = static_cast<std::uint32_t>(rel.inliers);
  e.correction_translation = (after.translation - before.translation).norm();
  e.correction_yaw = geometry::rotation_angle(before.rotation.inverse() * after.rotation);
  e.false_match = false_match;
  events_.push_back(e);
  // An innovation too large to be drift tells the observing agent that its
  // estimate had been lost (right or wrong: a false closure raises it too).
  if (config_.divergence.detector == DivergenceDetector::kObserved &&
      e.correction_translation > config_.divergence.innovation_alarm_m)
    detect(tick);
  return true;
}

bool OdometrySimulator::passes_gate(const Keyframe& old, const Keyframe& query,
                                    const geometry::SE3& T_old_new) const {
  if (!(config_.loop_closure.gate_sigmas > 0.0)) return true;
  // The estimates' own relative pose, in the old keyframe's frame, and the
  // variance the estimator believes it has: per odometry edge k its
  // horizontal variance plus its yaw variance times the lever arm to the new
  // keyframe, var = sum_k sigma_xy,k^2 + sigma_yaw,k^2 |p_new - p_k|^2.
  const geometry::SE3 predicted = old.T_W_B.inverse() * query.T_W_B;
  double var = 0.0;
  for (std::uint32_t k = old.id + 1; k <= query.id; ++k) {
    const PoseGraphEdge& e = odometry_edges_[k - 1];
    const double arm2 =
        (query.T_W_B.translation - keyframes_[k - 1].T_W_B.translation).head<2>().squaredNorm();
    var += e.sigma_translation.x() * e.sigma_translation.x() + e.sigma_yaw * e.sigma_yaw * arm2;
  }
  return passes_prior_gate(predicted, T_old_new, var, config_.loop_closure);
}

bool OdometrySimulator::is_false_match(const geometry::RigidFit& fit,
                                       const std::vector<std::uint8_t>& same_landmark) const {
  // Evaluation only: how many inliers are truly one landmark.
  std::size_t right = 0;
  for (std::size_t k = 0; k < same_landmark.size(); ++k)
    right += fit.inlier_mask[k] && same_landmark[k];
  return double(right) < config_.loop_closure.false_inlier_share * double(fit.inliers);
}

std::uint32_t OdometrySimulator::first_movable_keyframe() const {
  const auto n_kf = static_cast<std::uint32_t>(keyframes_.size());
  return n_kf > config_.pose_graph.max_window ? n_kf - config_.pose_graph.max_window : 0;
}

bool OdometrySimulator::optimize_and_apply(std::uint32_t first_free) {
  std::vector<Pose4> poses;
  poses.reserve(keyframes_.size());
  for (const Keyframe& kf : keyframes_) poses.push_back(to_pose4(kf.T_W_B));
  std::vector<PoseGraphEdge> edges = odometry_edges_;
  edges.insert(edges.end(), loop_edges_.begin(), loop_edges_.end());
  edges.insert(edges.end(), fix_edges_.begin(), fix_edges_.end());
  const PoseGraphResult res = optimize_pose_graph(poses, edges, config_.pose_graph,
                                                  std::max(first_free, first_movable_keyframe()));
  if (!res.usable) return false;
  for (std::size_t k = 0; k < keyframes_.size(); ++k)
    keyframes_[k].T_W_B = apply_pose4(keyframes_[k].T_W_B, poses[k]);
  // The current estimate follows the last keyframe's correction.
  T_corr_ = keyframes_.back().T_W_B * keyframes_.back().T_O_B.inverse();
  return true;
}

bool OdometrySimulator::add_floorplan_fix(const Pose4& fix) {
  const FloorPlanFixConfig& c = config_.floorplan_fix;
  if (!c.enabled || detected_ || keyframes_.size() < 2) return false;
  const Keyframe& newest = keyframes_.back();
  if (last_fix_keyframe_ >= 0 &&
      newest.id < std::uint32_t(last_fix_keyframe_) + c.min_keyframes_between)
    return false;
  // The fix of the body now, carried back to the newest keyframe along the
  // odometry: T_W_Bk = T_W_B(now) T_O_B(now)^-1 T_O_Bk.
  Pose4 now = fix;
  now.position.z() = estimate().translation.z();
  const geometry::SE3 T_W_B_fix = apply_pose4(estimate(), now);
  const geometry::SE3 T_W_Bk = T_W_B_fix * T_O_B_.inverse() * newest.T_O_B;
  PoseGraphEdge e =
      relative_edge(0, newest.id, to_pose4(keyframes_.front().T_W_B), to_pose4(T_W_Bk));
  e.sigma_translation = Eigen::Vector3d(c.sigma_xy_m, c.sigma_xy_m, c.sigma_z_m);
  e.sigma_yaw = c.sigma_yaw_rad;
  e.robust = true;  // a wrong accepted match must not drag the whole graph
  fix_edges_.push_back(e);
  last_fix_keyframe_ = newest.id;
  if (optimize_and_apply(1)) return true;
  fix_edges_.pop_back();
  return false;
}

}  // namespace fpx::explorer
