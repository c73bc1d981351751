#pragma once
// The 2D sensor model of coverage computations: a range- and FOV-limited
// footprint mounted at a yaw offset on the carrier.

#include <numbers>

namespace fpx::coverage {

struct CoverageSensor {
  double range_m = 5.0;                     // max sensing range [m]
  double fov_rad = std::numbers::pi / 2.0;  // horizontal field of view [rad]; >= 2 pi: all around
  double mount_yaw_rad = 0.0;               // sensor axis relative to the carrier heading [rad]
  double max_chord_error_m = 0.01;  // arc approximation: max sagitta of the range arc chords [m]
};

/// Throws std::invalid_argument unless range, fov and chord error are > 0 and finite
/// (fov may exceed 2 pi; it is then all around).
void check_coverage_sensor(const CoverageSensor& sensor);

}  // namespace fpx::coverage
