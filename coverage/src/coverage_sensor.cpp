#include "fpx/coverage/coverage_sensor.hpp"

#include <cmath>
#include <stdexcept>

namespace fpx::coverage {

void check_coverage_sensor(const CoverageSensor& sensor) {
  if (!(sensor.range_m > 0.0) || !std::isfinite(sensor.range_m))
    throw std::invalid_argument("sensor range must be a finite number > 0");
  if (!(sensor.fov_rad > 0.0) || !std::isfinite(sensor.fov_rad))
    throw std::invalid_argument("sensor field of view must be > 0");
  if (!std::isfinite(sensor.mount_yaw_rad))
    throw std::invalid_argument("sensor mount yaw must be finite");
  if (!(sensor.max_chord_error_m > 0.0))
    throw std::invalid_argument("sensor chord error must be > 0");
}

}  // namespace fpx::coverage
