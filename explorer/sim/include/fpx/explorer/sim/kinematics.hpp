#pragma once
// MAV kinematics: follow a sequence of waypoints (x, y, z, yaw) with a
// rest-to-rest trapezoidal speed profile per straight segment, within v_max,
// a_max and a yaw-rate limit. The state is a closed-form function of the time
// since the segment started (no integration error), advanced in fixed ticks.

#include <Eigen/Core>
#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

#include "fpx/explorer/sim/corner_path.hpp"
#include "fpx/explorer/sim/motion.hpp"
#include "fpx/geometry/se3.hpp"

namespace fpx::explorer {

/// Closed-form rest-to-rest trapezoid (triangle when too short to reach v_max).
struct TrapezoidProfile {
  double length = 0.0;   ///< [m]
  double v_peak = 0.0;   ///< [m/s]
  double t_acc = 0.0;    ///< duration of the acceleration phase [s]
  double t_total = 0.0;  ///< [s]
  double a = 0.0;        ///< [m/s^2]

  static TrapezoidProfile make(double length, double v_max, double a_max);
  /// Distance travelled after time t [m] (clamped to [0, t_total]).
  double distance(double t) const;
  /// Speed at time t [m/s].
  double speed(double t) const;
};

/// Follows waypoints one straight segment at a time. Yaw is interpolated
/// linearly over the segment towards the waypoint's yaw (shortest way round);
/// the segment lasts max(translation time, |dyaw| / yaw_rate_max).
class WaypointFollower {
 public:
  WaypointFollower(const KinematicsConfig& config, const Waypoint& start);

  void push(const Waypoint& waypoint);
  void push(const std::vector<Waypoint>& waypoints);
  /// Flies through `waypoints` without stopping at their corners (CornerPath),
  /// the yaw following the commanded one within yaw_rate_max; only when idle.
  void fly_through(const std::vector<Waypoint>& waypoints, const CornerPathConfig& corners,
                   double flight_cone_rad);
  /// The leg of the fly-through path in flight, if one is [-].
  std::optional<std::size_t> path_leg() const;
  /// The distance left to the end of the leg whose straight part the MAV
  /// flies (the commanded path, not a measurement); none in a blend [m].
  std::optional<double> leg_remaining_m() const;
  /// leg_remaining_m() on the path's last leg only [m].
  std::optional<double> last_leg_remaining_m() const;

  /// Extends the path in flight on the straight part of its last leg: from
  /// the MAV's state through the path's end (now a corner) and `waypoints`.
  /// False (and nothing changes) when it is elsewhere or cannot stop in time.
  bool extend(const std::vector<Waypoint>& waypoints, const CornerPathConfig& corners,
              double flight_cone_rad);
  /// Moves the fly-through path in flight rigidly by T (a controller that
  /// flies it on a drifting estimate); the MAV moves with it.
  void move_path(const geometry::SE3& T);
  bool flying_path() const { return path_.has_value(); }
  /// Brakes a fly-through path at a_max in a straight line to rest.
  void brake();
  /// Drops the queued waypoints (the current segment is finished first).
  void clear_queue();
  /// True when no segment or path is active and none is queued.
  bool idle() const;
  /// Advances one tick and returns the new state.
  const MavState& step();
  const MavState& state() const { return state_; }
  const KinematicsConfig& config() const { return config_; }

 private:
  struct Segment {
    Waypoint from;
    Waypoint to;  // to.yaw unwrapped so that |to.yaw - from.yaw| <= pi
    Eigen::Vector3d direction = Eigen::Vector3d::Zero();
    TrapezoidProfile profile;
    double yaw_duration = 0.0;  // [s]
    double duration = 0.0;      // [s]
    double start_time = 0.0;    // [s] since the follower was created
  };
  bool start_next_segment(double start_time);
  void evaluate(double t);
  void step_path(double t);
  double path_time() const;  // [s] since the path began

  KinematicsConfig config_;
  MavState state_;
  Waypoint rest_;  // pose where the MAV rests when idle
  std::deque<Waypoint> queue_;
  Segment segment_;
  bool active_ = false;
  std::optional<CornerPath> path_;  // a fly-through path in flight
  double path_start_ = 0.0;         // [s] since the follower was created
};

/// The part of the motion T that moves `p` by at most `max_m`: with
/// s = max_m / |T p - p|, the rotation slerped by s about p and the
/// displacement of p scaled by s, T_s x = R_s (x - p) + p + s (T p - p).
/// None when T moves p by max_m or less (T applies whole) [m].
std::optional<geometry::SE3> limit_motion_at(const geometry::SE3& T, const Eigen::Vector3d& p,
                                             double max_m);

}  // namespace fpx::explorer
