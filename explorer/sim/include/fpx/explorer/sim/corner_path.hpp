#pragma once
// A flight through a polyline of waypoints that does not stop at its corners:
// straight legs with linear segments and parabolic blends (LSPB, Craig,
// "Introduction to Robotics", ch. 7). Each corner is rounded by one piece of
// constant acceleration; the corner speed is the highest one whose blend
// stays within a_max, lets the yaw turn within yaw_rate_max and cuts the
// corner by at most `corner_deviation_max_m`. Between the blends each leg
// runs a trapezoid from one corner speed to the next. The path starts and
// ends at rest. Position and velocity are closed-form functions of time.

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "fpx/explorer/sim/motion.hpp"
#include "fpx/geometry/se3.hpp"

namespace fpx::explorer {

struct CornerPathConfig {
  /// The farthest the blend may pass from a corner: the chord cut of a blend
  /// of duration t_b and velocity change dv is |dv| t_b / 8 [m], > 0.
  double corner_deviation_max_m = 0.1;
  /// Corners turning by less than this are flown at full speed [rad], >= 0.
  double straight_angle_rad = 1e-6;
  /// A blind corner: the leg after it lies farther than this from the
  /// camera's yaw on the leg before, so no depth image has looked along it
  /// yet; it is flown at blind_corner_speed_mps at most, slow enough to stop
  /// within centimetres when the first image along it shows it blocked [rad].
  double look_half_angle_rad = 0.52;
  double blind_corner_speed_mps = 0.3;  ///< braking distance v^2 / (2 a): 4.5 cm at 1 m/s^2 [m/s]
};

class CornerPath {
 public:
  /// One piece of constant acceleration: p(tau) = p0 + v0 tau + acc tau^2 / 2,
  /// and the yaw the camera is commanded to, linear from yaw0 to yaw1.
  struct Piece {
    double t0 = 0.0;                                ///< start time since the path began [s]
    double duration = 0.0;                          ///< [s]
    Eigen::Vector3d p0 = Eigen::Vector3d::Zero();   ///< [m]
    Eigen::Vector3d v0 = Eigen::Vector3d::Zero();   ///< [m/s]
    Eigen::Vector3d acc = Eigen::Vector3d::Zero();  ///< [m/s^2]
    double yaw0 = 0.0;                              ///< commanded yaw at the start [rad]
    double yaw1 = 0.0;                              ///< ... at the end [rad]
    std::size_t leg = 0;  ///< the leg it flies (a blend: the leg it turns into) [-]
    bool blend = false;   ///< a corner's blend, not a straight part
  };

  /// From `start` through `waypoints` to rest at the last one. The camera's
  /// commanded yaw on each leg turns from the leg's heading towards the yaw of
  /// the waypoint it ends at, by at most `flight_cone_rad` (headings unwrapped
  /// from start.yaw). The path starts at rest, or moving at `start_speed_mps`
  /// along its first leg (a flight extended on the way: feasible() is false
  /// when that leg is too short to stop on). Waypoints closer than 1 mm to the
  /// previous one are dropped.
  CornerPath(const KinematicsConfig& limits, const CornerPathConfig& config, const Waypoint& start,
             const std::vector<Waypoint>& waypoints, double flight_cone_rad,
             double start_speed_mps = 0.0);

  /// The same path moved rigidly: p -> T p, velocities and yaws rotated.
  void transform(const geometry::SE3& T);

  /// False when the start speed cannot be brought to rest on the first leg.
  bool feasible() const { return feasible_; }
  /// Braking from p at velocity v in a straight line at a_max to rest, the
  /// yaw commanded to stay at `yaw` (one piece of leg 0).
  static CornerPath braking(const Eigen::Vector3d& p, const Eigen::Vector3d& v, double yaw,
                            double a_max);

  double duration() const { return duration_; }  ///< [s]
  bool empty() const { return pieces_.empty(); }
  const std::vector<Piece>& pieces() const { return pieces_; }
  /// The speed at each interior corner, in order [m/s].
  const std::vector<double>& corner_speeds() const { return corner_speeds_; }
  /// Where the path ends and the yaw commanded there.
  const Waypoint& end() const { return end_; }

  struct Sample {
    Eigen::Vector3d position;
    Eigen::Vector3d velocity;
    double commanded_yaw = 0.0;
  };
  /// The state at time t since the path began (clamped to [0, duration]).
  Sample at(double t) const;
  /// The piece flown at time t (the last one after the end); the path must not be empty.
  const Piece& piece_at(double t) const;
  std::size_t legs() const { return legs_; }  ///< [-]
  /// Where leg j ends [m].
  const Eigen::Vector3d& leg_end(std::size_t j) const { return points_[j + 1]; }

 private:
  CornerPath() = default;

  std::vector<Piece> pieces_;
  std::vector<double> corner_speeds_;
  std::size_t legs_ = 0;
  std::vector<Eigen::Vector3d> points_;  // the start and the legs' ends
  Waypoint end_;
  double duration_ = 0.0;
  bool feasible_ = true;
};

}  // namespace fpx::explorer
