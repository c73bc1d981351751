#pragma once
// A given path to fly (`fpx simulate --trajectory`): a route.json from
// `fpx route` or a TUM trajectory, turned into kinematic waypoints.

#include <string>
#include <vector>

#include "fpx/explorer/sim/kinematics.hpp"

namespace fpx::explorer {

struct FlightPlanConfig {
  double height_m = 1.0;  ///< route.json (2D): flight height [m]
  /// TUM: poses closer than this to the simplified polyline are dropped
  /// (Ramer-Douglas-Peucker on the positions) [m].
  double simplify_tolerance_m = 0.05;
  /// TUM: a pose is kept anyway when its yaw differs from the last kept one by more [rad].
  double yaw_tolerance_rad = 0.2;
};

/// route.json ("path": [[x, y], ...]): at each vertex the MAV turns in place
/// towards the next vertex, then flies there facing forward. TUM (t x y z qx
/// qy qz qw): the poses' positions and yaw, simplified. Throws
/// geometry::InputError(path, ...) on unreadable or empty input.
std::vector<Waypoint> read_flight_plan(const std::string& path, const FlightPlanConfig& config);

/// The route-style waypoints of a 2D polyline at height `z` (as above).
std::vector<Waypoint> waypoints_along(const std::vector<Eigen::Vector2d>& path, double z);

/// Ramer-Douglas-Peucker indices kept (first and last always) [-].
std::vector<std::size_t> simplify_polyline(const std::vector<Eigen::Vector3d>& points,
                                           double tolerance_m);

}  // namespace fpx::explorer
