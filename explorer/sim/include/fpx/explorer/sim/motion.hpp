#pragma once
// The MAV's motion limits, the waypoints it is commanded to and its true
// state: the vocabulary of the followers (kinematics.hpp, corner_path.hpp).

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "fpx/geometry/se3.hpp"

namespace fpx::explorer {

/// An angle difference wrapped to (-pi, pi] [rad].
inline double wrap_angle(double a) {
  a = std::remainder(a, 2.0 * std::numbers::pi);
  return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}

struct KinematicsConfig {
  double v_max = 1.0;          ///< maximum speed along a segment [m/s], > 0
  double a_max = 1.0;          ///< maximum acceleration / deceleration [m/s^2], > 0
  double yaw_rate_max = 1.57;  ///< maximum yaw rate [rad/s], > 0
  double dt = 0.05;            ///< fixed simulation step [s], > 0
  /// Throws std::invalid_argument unless every field is finite and > 0.
  void validate() const;
};

struct Waypoint {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< [m], world frame
  double yaw = 0.0;                                    ///< heading about world z [rad]
};

/// True MAV state at one tick (simulator side: this is ground truth).
struct MavState {
  std::int64_t tick = 0;                               ///< [-]
  geometry::SE3 T_W_B;                                 ///< true body pose (body x forward)
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  ///< [m/s], world frame
  double yaw = 0.0;                                    ///< [rad], unwrapped
  double yaw_rate = 0.0;                               ///< [rad/s]
};

}  // namespace fpx::explorer
