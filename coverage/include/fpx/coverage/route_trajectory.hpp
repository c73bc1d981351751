#pragma once
// A route as a timed trajectory (TUM format: t x y z qx qy qz qw).

#include <numbers>
#include <string>
#include <vector>

#include "fpx/coverage/route.hpp"

namespace fpx::coverage {

struct TrajectoryConfig {
  double speed_mps = 1.0;    ///< constant translation speed [m/s]
  double height_m = 1.0;     ///< flight height z [m]
  double time_step_s = 0.1;  ///< pose spacing in time [s]
  /// In-place turning rate at route corners and viewpoint headings [rad/s];
  /// 0 turns instantly (the yaw jumps between two poses).
  double yaw_rate_radps = std::numbers::pi / 2.0;
};

struct TimedPose {
  double t = 0.0;                     ///< [s]
  Eigen::Vector3d position{0, 0, 0};  ///< [m]
  double yaw_rad = 0.0;               ///< CCW from +x [rad]
};

/// Moves along route.path at speed_mps with the yaw along the direction of
/// motion, turning in place at corners; when route.turn_at_viewpoints, it also
/// turns to each viewpoint's heading at its path vertex. Poses every time_step_s
/// plus one at every vertex and turn end. Throws std::invalid_argument on a
/// non-positive speed or time step.
std::vector<TimedPose> route_trajectory(const RouteResult& route, const TrajectoryConfig& config);

/// TUM text: one "t x y z qx qy qz qw" line per pose (yaw-only quaternion
/// qz = sin(yaw/2), qw = cos(yaw/2)), preceded by a '#' header line.
std::string to_tum(const std::vector<TimedPose>& poses);

}  // namespace fpx::coverage
