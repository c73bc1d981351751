#include "fpx/explorer/sim/corner_path.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace fpx::explorer {
namespace {

// One corner of the polyline: the legs' directions meet at angle theta and
// the heading turns by dyaw there.
struct Corner {
  double theta = 0.0;  // [rad]
  double dyaw = 0.0;   // |heading change| [rad]
};

// A blend at speed v changes the velocity by dv = 2 v sin(theta / 2) with
// constant acceleration over t_b = max(dv / a_max, dyaw / yaw_rate_max), so
// that the yaw can turn with it; it starts and ends v t_b / 2 from the corner.
struct BlendModel {
  const KinematicsConfig& limits;
  double blend_time(const Corner& c, double v) const {
    return std::max(2.0 * v * std::sin(0.5 * c.theta) / limits.a_max, c.dyaw / limits.yaw_rate_max);
  }
  double half_length(const Corner& c, double v) const { return 0.5 * v * blend_time(c, v); }
  // The highest corner speed cutting the corner by at most d: the cut
  // dv t_b / 8 grows with dv; dv = sqrt(8 a d) if then dv / a >= dyaw / w,
  // else dv = 8 d w / dyaw.
  double speed_cap(const Corner& c, double d, double straight_angle) const {
    if (c.theta <= straight_angle) return limits.v_max;
    double dv = std::sqrt(8.0 * limits.a_max * d);
    if (dv / limits.a_max < c.dyaw / limits.yaw_rate_max)
      dv = 8.0 * d * limits.yaw_rate_max / c.dyaw;
    return std::min(limits.v_max, dv / (2.0 * std::sin(0.5 * c.theta)));
  }
};

// A leg of length L between corner speeds va, vb fits when the blends leave
// L' >= 0 and the speed change fits in it: |vb^2 - va^2| <= 2 a L'.
bool leg_fits(double length, double half_a, double half_b, double va, double vb, double a_max) {
  const double rest = length - half_a - half_b;
  return rest >= -1e-12 && std::abs(vb * vb - va * va) <= 2.0 * a_max * rest + 1e-12;
}

}  // namespace

CornerPath::CornerPath(const KinematicsConfig& limits, const CornerPathConfig& config,
                       const Waypoint& start, const std::vector<Waypoint>& waypoints,
                       double flight_cone_rad, double start_speed_mps) {
  if (!(config.corner_deviation_max_m > 0.0) || !(config.straight_angle_rad >= 0.0) ||
      !(config.look_half_angle_rad >= 0.0) || !(config.blind_corner_speed_mps >= 0.0))
    throw std::invalid_argument(
        "CornerPathConfig: corner_deviation_max_m must be > 0; straight_angle_rad, "
        "look_half_angle_rad and blind_corner_speed_mps >= 0");
  std::vector<Eigen::Vector3d> points{start.position};
  std::vector<double> end_yaw;  // of the waypoint each leg ends at [rad]
  for (const Waypoint& w : waypoints) {
    if ((w.position - points.back()).norm() >= 1e-3) {
      points.push_back(w.position);
      end_yaw.push_back(w.yaw);
    } else if (!end_yaw.empty()) {
      end_yaw.back() = w.yaw;
    }
  }
  end_ = {points.back(), waypoints.empty() ? start.yaw : waypoints.back().yaw};
  const std::size_t legs = points.size() - 1;
  legs_ = legs;
  points_ = points;
  if (legs == 0) {
    feasible_ = start_speed_mps == 0.0;
    return;
  }

  // Leg directions and headings (unwrapped from the start yaw; a vertical
  // leg keeps the heading before it).
  std::vector<Eigen::Vector3d> u(legs);
  std::vector<double> length(legs), heading(legs);
  double previous = start.yaw;
  for (std::size_t j = 0; j < legs; ++j) {
    const Eigen::Vector3d d = points[j + 1] - points[j];
    length[j] = d.norm();
    u[j] = d / length[j];
    const Eigen::Vector2d h = d.head<2>();
    heading[j] =
        h.norm() > 1e-9 ? previous + wrap_angle(std::atan2(h.y(), h.x()) - previous) : previous;
    previous = heading[j];
  }
  // The camera on each leg: from its heading towards its end's yaw within the cone.
  std::vector<double> yaw(legs);
  for (std::size_t j = 0; j < legs; ++j)
    yaw[j] = heading[j] +
             std::clamp(wrap_angle(end_yaw[j] - heading[j]), -flight_cone_rad, flight_cone_rad);
  end_.yaw = yaw.back();

  // Corner speeds: capped by the cut, then lowered until every leg fits.
  const BlendModel blend{limits};
  std::vector<Corner> corner(legs + 1);  // 0 and legs: the rests at the ends
  std::vector<double> v(legs + 1, 0.0);
  v[0] = start_speed_mps;
  // Moving at the start: the first leg must be long enough to stop on.
  if (start_speed_mps * start_speed_mps > 2.0 * limits.a_max * length[0] + 1e-9) {
    feasible_ = false;
    return;
  }
  for (std::size_t i = 1; i < legs; ++i) {
    corner[i] = {std::acos(std::clamp(u[i - 1].dot(u[i]), -1.0, 1.0)),
                 std::abs(yaw[i] - yaw[i - 1])};
    v[i] = blend.speed_cap(corner[i], config.corner_deviation_max_m, config.straight_angle_rad);
    if (std::abs(heading[i] - yaw[i - 1]) > config.look_half_angle_rad)
      v[i] = std::min(v[i], config.blind_corner_speed_mps);  // a blind corner
  }
  const auto half = [&](std::size_t i) { return blend.half_length(corner[i], v[i]); };
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t j = 0; j < legs; ++j)
      while (!leg_fits(length[j], half(j), half(j + 1), v[j], v[j + 1], limits.a_max)) {
        // Slow the faster end (the path's ends are given); the first leg
        // fits with a rest at its end (checked above).
        const std::size_t k = (j == 0 || (j + 1 < legs && v[j + 1] > v[j])) ? j + 1 : j;
        if (v[k] == 0.0) break;  // the start speed within rounding of the limit
        v[k] = v[k] * 0.95 < 1e-3 ? 0.0 : v[k] * 0.95;
        changed = true;
      }
  }
  corner_speeds_.assign(v.begin() + 1, v.end() - 1);

  double t = 0.0;
  std::size_t leg = 0;
  const auto add = [&](double duration, const Eigen::Vector3d& p0, const Eigen::Vector3d& v0,
                       const Eigen::Vector3d& acc, double yaw0, double yaw1, bool blend) {
    if (duration <= 0.0) return;
    pieces_.push_back({t, duration, p0, v0, acc, yaw0, yaw1, leg, blend});
    t += duration;
  };
  const double a = limits.a_max;
  for (std::size_t j = 0; j < legs; ++j) {
    leg = j;
    // The straight part: va -> v_peak -> vb, v_peak^2 = min(v_max^2, a L' + (va^2 + vb^2) / 2).
    const double va = v[j], vb = v[j + 1];
    const double h0 = half(j), h1 = half(j + 1);
    const double rest = std::max(0.0, length[j] - h0 - h1);
    const double peak =
        std::max({va, vb, std::min(limits.v_max, std::sqrt(a * rest + 0.5 * (va * va + vb * vb)))});
    const double d_up = (peak * peak - va * va) / (2.0 * a);
    const double d_down = (peak * peak - vb * vb) / (2.0 * a);
    const double d_cruise = std::max(0.0, rest - d_up - d_down);
    const Eigen::Vector3d p_up = points[j] + u[j] * h0;
    add((peak - va) / a, p_up, u[j] * va, u[j] * a, yaw[j], yaw[j], false);
    const Eigen::Vector3d p_cruise = p_up + u[j] * d_up;
    add(d_cruise / peak, p_cruise, u[j] * peak, Eigen::Vector3d::Zero(), yaw[j], yaw[j], false);
    add((peak - vb) / a, p_cruise + u[j] * d_cruise, u[j] * peak, -u[j] * a, yaw[j], yaw[j], false);
    if (j + 1 == legs) break;
    // The blend round corner j + 1: velocity vb u_j -> vb u_{j+1}.
    const double tb = blend.blend_time(corner[j + 1], vb);
    leg = j + 1;
    add(tb, points[j + 1] - u[j] * h1, u[j] * vb, vb * (u[j + 1] - u[j]) / std::max(tb, 1e-12),
        yaw[j], yaw[j + 1], true);
  }
  duration_ = t;
}

CornerPath CornerPath::braking(const Eigen::Vector3d& p, const Eigen::Vector3d& v, double yaw,
                               double a_max) {
  CornerPath path;
  const double speed = v.norm();
  // x(tau) = p + v tau - a v^ tau^2 / 2 until tau = |v| / a, |v|^2 / (2 a) on.
  path.legs_ = 1;
  path.end_ = {speed > 0.0 ? Eigen::Vector3d(p + (0.5 * speed / a_max) * v) : p, yaw};
  path.points_ = {p, path.end_.position};
  if (speed > 0.0) {
    path.pieces_.push_back({0.0, speed / a_max, p, v, -(a_max / speed) * v, yaw, yaw, 0, false});
    path.duration_ = speed / a_max;
  }
  return path;
}

void CornerPath::transform(const geometry::SE3& T) {
  const Eigen::Matrix3d R = T.rotation_matrix();
  const double dyaw = std::atan2(R(1, 0), R(0, 0));
  for (Piece& p : pieces_) {
    p.p0 = T * p.p0;
    p.v0 = R * p.v0;
    p.acc = R * p.acc;
    p.yaw0 += dyaw;
    p.yaw1 += dyaw;
  }
  for (Eigen::Vector3d& p : points_) p = T * p;
  end_ = {T * end_.position, end_.yaw + dyaw};
}

const CornerPath::Piece& CornerPath::piece_at(double t) const {
  // The last piece starting at or before t.
  auto it = std::upper_bound(pieces_.begin(), pieces_.end(), t,
                             [](double time, const Piece& p) { return time < p.t0; });
  return it == pieces_.begin() ? pieces_.front() : *std::prev(it);
}

CornerPath::Sample CornerPath::at(double t) const {
  if (pieces_.empty()) return {end_.position, Eigen::Vector3d::Zero(), end_.yaw};
  if (t >= duration_) return {end_.position, Eigen::Vector3d::Zero(), pieces_.back().yaw1};
  const Piece& p = piece_at(t);
  const double tau = std::clamp(t - p.t0, 0.0, p.duration);
  return {p.p0 + p.v0 * tau + 0.5 * p.acc * tau * tau, p.v0 + p.acc * tau,
          p.yaw0 + (p.yaw1 - p.yaw0) * (tau / p.duration)};
}

}  // namespace fpx::explorer
