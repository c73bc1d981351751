#pragma once
// Planar (x, y, yaw) errors of an estimate against the truth at the same
// stamps: what a floor-plan localizer can correct. No alignment: both are in
// the world frame of the plan.

#include "fpx/evaluation/metrics/statistics.hpp"
#include "fpx/geometry/trajectory.hpp"

namespace fpx::evaluation {

struct PlanarError {
  ErrorStatistics translation;  ///< |xy_est - xy_true| [m]
  ErrorStatistics yaw_deg;      ///< |yaw_est - yaw_true| wrapped to [0, 180] [deg]
};

/// Pose k of `estimate` is compared with pose k of `truth`; throws
/// std::invalid_argument when the sizes differ or they are empty.
PlanarError planar_error(const geometry::Trajectory& truth, const geometry::Trajectory& estimate);

}  // namespace fpx::evaluation
