#include "fpx/explorer/sim/kinematics.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace fpx::explorer {
namespace {

geometry::SE3 pose_of(const Eigen::Vector3d& p, double yaw) {
  return geometry::SE3(Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())), p);
}

}  // namespace

TrapezoidProfile TrapezoidProfile::make(double length, double v_max, double a_max) {
  TrapezoidProfile p;
  p.length = length;
  p.a = a_max;
  if (length <= 0.0) return p;
  // Accelerating to v_max and back needs v_max^2 / a_max of length; shorter
  // segments get a triangle with v_peak = sqrt(a L).
  if (length >= v_max * v_max / a_max) {
    p.v_peak = v_max;
    p.t_acc = v_max / a_max;
    p.t_total = 2.0 * p.t_acc + (length - v_max * v_max / a_max) / v_max;
  } else {
    p.v_peak = std::sqrt(a_max * length);
    p.t_acc = p.v_peak / a_max;
    p.t_total = 2.0 * p.t_acc;
  }
  return p;
}

double TrapezoidProfile::distance(double t) const {
  if (t <= 0.0) return 0.0;
  if (t >= t_total) return length;
  if (t < t_acc) return 0.5 * a * t * t;
  const double t_dec = t_total - t_acc;  // start of deceleration
  if (t <= t_dec) return 0.5 * a * t_acc * t_acc + v_peak * (t - t_acc);
  const double r = t_total - t;  // symmetric with the acceleration phase
  return length - 0.5 * a * r * r;
}

double TrapezoidProfile::speed(double t) const {
  if (t <= 0.0 || t >= t_total) return 0.0;
  if (t < t_acc) return a * t;
  if (t <= t_total - t_acc) return v_peak;
  return a * (t_total - t);
}

void KinematicsConfig::validate() const {
  for (const double v : {v_max, a_max, yaw_rate_max, dt})
    if (!(v > 0.0 && std::isfinite(v)))
      throw std::invalid_argument(
          "KinematicsConfig: v_max, a_max, yaw_rate_max and dt must be finite numbers > 0");
}

WaypointFollower::WaypointFollower(const KinematicsConfig& config, const Waypoint& start)
    : config_(config), rest_(start) {
  config.validate();
  state_.T_W_B = pose_of(start.position, start.yaw);
  state_.yaw = start.yaw;
}

void WaypointFollower::push(const Waypoint& waypoint) { queue_.push_back(waypoint); }

void WaypointFollower::push(const std::vector<Waypoint>& waypoints) {
  queue_.insert(queue_.end(), waypoints.begin(), waypoints.end());
}

void WaypointFollower::fly_through(const std::vector<Waypoint>& waypoints,
                                   const CornerPathConfig& corners, double flight_cone_rad) {
  if (!idle()) throw std::logic_error("WaypointFollower::fly_through: the MAV is not idle");
  CornerPath path(config_, corners, rest_, waypoints, flight_cone_rad);
  path_start_ = static_cast<double>(state_.tick) * config_.dt;
  path_ = std::move(path);
}

double WaypointFollower::path_time() const {
  return static_cast<double>(state_.tick) * config_.dt - path_start_;
}

std::optional<std::size_t> WaypointFollower::path_leg() const {
  if (!path_ || path_->empty()) return std::nullopt;
  return path_->piece_at(path_time()).leg;
}

std::optional<double> WaypointFollower::leg_remaining_m() const {
  if (!path_ || path_->empty() || path_time() >= path_->duration()) return std::nullopt;
  const CornerPath::Piece& piece = path_->piece_at(path_time());
  if (piece.blend) return std::nullopt;
  return (path_->leg_end(piece.leg) - state_.T_W_B.translation).norm();
}

std::optional<double> WaypointFollower::last_leg_remaining_m() const {
  const std::optional<std::size_t> leg = path_leg();
  if (!leg || *leg + 1 != path_->legs()) return std::nullopt;
  return leg_remaining_m();
}

bool WaypointFollower::extend(const std::vector<Waypoint>& waypoints,
                              const CornerPathConfig& corners, double flight_cone_rad) {
  if (!last_leg_remaining_m()) return false;
  std::vector<Waypoint> through{path_->end()};
  through.insert(through.end(), waypoints.begin(), waypoints.end());
  CornerPath path(config_, corners, {state_.T_W_B.translation, state_.yaw}, through,
                  flight_cone_rad, state_.velocity.norm());
  if (!path.feasible()) return false;
  path_ = std::move(path);
  path_start_ = static_cast<double>(state_.tick) * config_.dt;
  return true;
}

void WaypointFollower::move_path(const geometry::SE3& T) {
  if (path_) path_->transform(T);
}

void WaypointFollower::brake() {
  if (!path_) return;
  path_ = CornerPath::braking(state_.T_W_B.translation, state_.velocity, state_.yaw, config_.a_max);
  path_start_ = static_cast<double>(state_.tick) * config_.dt;
}

void WaypointFollower::clear_queue() { queue_.clear(); }

bool WaypointFollower::idle() const { return !active_ && !path_ && queue_.empty(); }

void WaypointFollower::step_path(double t) {
  const double tau = t - path_start_;
  const CornerPath::Sample s = path_->at(tau);
  // The yaw turns towards the commanded one at yaw_rate_max at most.
  const double step = config_.yaw_rate_max * config_.dt;
  const double turn = std::clamp(s.commanded_yaw - state_.yaw, -step, step);
  const double yaw =
      std::abs(s.commanded_yaw - state_.yaw) <= step ? s.commanded_yaw : state_.yaw + turn;
  state_.yaw_rate = (yaw - state_.yaw) / config_.dt;
  state_.yaw = yaw;
  state_.T_W_B = pose_of(s.position, yaw);
  state_.velocity = s.velocity;
  if (tau >= path_->duration() && yaw == s.commanded_yaw) {
    rest_ = {s.position, yaw};
    path_.reset();
  }
}

bool WaypointFollower::start_next_segment(double start_time) {
  if (queue_.empty()) return false;
  Segment s;
  s.from = rest_;
  s.to = queue_.front();
  queue_.pop_front();
  s.to.yaw = s.from.yaw + wrap_angle(s.to.yaw - s.from.yaw);
  const Eigen::Vector3d d = s.to.position - s.from.position;
  const double length = d.norm();
  if (length > 0.0) s.direction = d / length;
  s.profile = TrapezoidProfile::make(length, config_.v_max, config_.a_max);
  s.yaw_duration = std::abs(s.to.yaw - s.from.yaw) / config_.yaw_rate_max;
  s.duration = std::max(s.profile.t_total, s.yaw_duration);
  s.start_time = start_time;
  segment_ = s;
  active_ = true;
  return true;
}

void WaypointFollower::evaluate(double t) {
  const Segment& s = segment_;
  const double tau = std::clamp(t - s.start_time, 0.0, s.duration);
  const Eigen::Vector3d p = s.from.position + s.direction * s.profile.distance(tau);
  // Yaw moves at the constant rate dyaw / duration, <= yaw_rate_max.
  const double dyaw = s.to.yaw - s.from.yaw;
  const double yaw = s.duration > 0.0 ? s.from.yaw + dyaw * (tau / s.duration) : s.to.yaw;
  state_.T_W_B = pose_of(p, yaw);
  state_.yaw = yaw;
  state_.velocity = s.direction * s.profile.speed(tau);
  state_.yaw_rate = (s.duration > 0.0 && tau < s.duration) ? dyaw / s.duration : 0.0;
}

const MavState& WaypointFollower::step() {
  ++state_.tick;
  const double t = static_cast<double>(state_.tick) * config_.dt;
  if (path_) {
    step_path(t);
    return state_;
  }
  if (!active_ && !start_next_segment(t - config_.dt)) {
    state_.velocity.setZero();
    state_.yaw_rate = 0.0;
    return state_;
  }
  // Finish segments that end before t; the next starts exactly where the last
  // ended in time, so no time is lost at the joins.
  while (t >= segment_.start_time + segment_.duration) {
    const double end = segment_.start_time + segment_.duration;
    rest_ = segment_.to;
    active_ = false;
    if (!start_next_segment(end)) {
      state_.T_W_B = pose_of(rest_.position, rest_.yaw);
      state_.yaw = rest_.yaw;
      state_.velocity.setZero();
      state_.yaw_rate = 0.0;
      return state_;
    }
  }
  evaluate(t);
  return state_;
}

std::optional<geometry::SE3> limit_motion_at(const geometry::SE3& T, const Eigen::Vector3d& p,
                                             double max_m) {
  const Eigen::Vector3d displacement = T * p - p;
  const double d = displacement.norm();
  if (d <= max_m) return std::nullopt;
  const double s = max_m / d;
  const Eigen::Quaterniond R_s = Eigen::Quaterniond::Identity().slerp(s, T.rotation);
  return geometry::SE3(R_s, p - R_s * p + s * displacement);
}

}  // namespace fpx::explorer
