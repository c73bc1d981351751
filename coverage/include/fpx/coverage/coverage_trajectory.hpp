#pragma once
// Planar trajectories for coverage: what a sensor carrier did in the plan.
// Read from a TUM file ("t x y z qx qy qz qw", yaw from the quaternion) or a
// route.json ("path": [[x, y], ...], no time, no yaw: timed at a nominal speed,
// heading along the direction of motion, turning in place at the corners).

#include <string>
#include <vector>

#include "fpx/geometry/polygon.hpp"

namespace fpx::coverage {

/// One planar pose at a time.
struct TimedPose2 {
  double t_s = 0.0;                     // time stamp [s]
  geometry::Point2 position{0.0, 0.0};  // plan coordinates [m]
  double yaw_rad = 0.0;                 // heading of the carrier, CCW from +x [rad]
};

struct Trajectory {
  std::vector<TimedPose2> poses;  // in time order
};

/// How an untimed route is turned into a trajectory.
struct RouteTiming {
  double speed_mps = 1.0;          // travel speed along the path [m/s]
  double yaw_rate_radps = 1.5708;  // turn rate in place at corners [rad/s]
};

/// Yaw of a unit quaternion (x, y, z, w) about +z: atan2(2 (w z + x y), 1 - 2 (y^2 + z^2)).
double quaternion_yaw(double qx, double qy, double qz, double qw);

/// Reads a TUM trajectory. Missing file, malformed line, non-increasing time or
/// no pose at all: InputError(path, "line N: ...").
Trajectory read_tum_trajectory(const std::string& path);

/// Turns a polyline into a trajectory: poses at the vertices (consecutive
/// duplicates dropped), heading along each segment, an extra pose at each
/// corner where the heading switches (the turn takes |dyaw| / yaw_rate).
/// A single point gives one pose with yaw 0.
Trajectory route_to_trajectory(const std::vector<geometry::Point2>& path,
                               const RouteTiming& timing);

/// Reads route.json's "path" and times it with route_to_trajectory.
/// Missing file, bad JSON, missing/empty/malformed "path": InputError(path, ...).
Trajectory read_route_trajectory(const std::string& path, const RouteTiming& timing);

/// A ".json" file is a route, anything else a TUM file.
Trajectory read_coverage_trajectory(const std::string& path, const RouteTiming& timing);

}  // namespace fpx::coverage
