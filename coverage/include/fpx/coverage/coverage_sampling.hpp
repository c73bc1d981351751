#pragma once
// Sensor poses along a trajectory: interpolated so that consecutive samples
// are at most a distance step or an angle step apart, whichever comes first.

#include <numbers>
#include <vector>

#include "fpx/coverage/coverage_trajectory.hpp"

namespace fpx::coverage {

struct SamplingConfig {
  double step_m = 0.25;                               // max travel between samples [m]
  double step_rad = 10.0 * std::numbers::pi / 180.0;  // max heading change between samples [rad]
};

/// A carrier pose where the sensor is evaluated.
struct PoseSample {
  double t_s = 0.0;                     // time, linearly interpolated [s]
  double distance_m = 0.0;              // path length travelled up to here [m]
  geometry::Point2 position{0.0, 0.0};  // [m]
  double yaw_rad = 0.0;                 // carrier heading (without the mount offset) [rad]
};

/// Every trajectory pose is a sample; between poses i and i+1 the segment is
/// cut into k = max(ceil(d / step_m), ceil(|dyaw| / step_rad), 1) equal parts
/// (position and time linear, yaw along the shorter turn). Throws
/// std::invalid_argument on non-positive steps.
std::vector<PoseSample> sample_trajectory(const Trajectory& trajectory,
                                          const SamplingConfig& config);

}  // namespace fpx::coverage
