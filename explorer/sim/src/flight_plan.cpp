#include "fpx/explorer/sim/flight_plan.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "fpx/explorer/sim/pose_graph.hpp"
#include "fpx/geometry/input_error.hpp"
#include "fpx/geometry/trajectory_io.hpp"

namespace fpx::explorer {

namespace {

double wrap(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

std::vector<Waypoint> read_route_json(const std::string& path, const FlightPlanConfig& config) {
  std::ifstream in(path);
  if (!in) throw geometry::InputError(path, "cannot open");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw geometry::InputError(path, std::string("malformed JSON: ") + e.what());
  }
  if (!j.is_object() || !j.contains("path") || !j["path"].is_array())
    throw geometry::InputError(path, "no \"path\": [[x, y], ...] array (not a route.json)");
  std::vector<Eigen::Vector2d> points;
  for (const auto& p : j["path"]) {
    if (!p.is_array() || p.size() < 2 || !p[0].is_number() || !p[1].is_number())
      throw geometry::InputError(path, "path entries must be [x, y] numbers");
    const Eigen::Vector2d q(p[0].get<double>(), p[1].get<double>());
    if (!q.allFinite()) throw geometry::InputError(path, "path has a non-finite coordinate");
    points.push_back(q);
  }
  if (points.empty()) throw geometry::InputError(path, "path is empty");
  return waypoints_along(points, config.height_m);
}

std::vector<Waypoint> read_tum_plan(const std::string& path, const FlightPlanConfig& config) {
  const geometry::Trajectory t = geometry::read_tum(path);
  if (t.empty()) throw geometry::InputError(path, "no pose in the trajectory");
  std::vector<Eigen::Vector3d> positions;
  for (const auto& pose : t.poses) positions.push_back(pose.translation);
  const std::vector<std::size_t> kept = simplify_polyline(positions, config.simplify_tolerance_m);
  std::vector<bool> keep(t.size(), false);
  for (std::size_t i : kept) keep[i] = true;
  std::vector<Waypoint> out;
  double last_yaw = yaw_of(t.poses.front().rotation_matrix());
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double yaw = yaw_of(t.poses[i].rotation_matrix());
    if (!keep[i] && std::abs(wrap(yaw - last_yaw)) <= config.yaw_tolerance_rad) continue;
    out.push_back({t.poses[i].translation, yaw});
    last_yaw = yaw;
  }
  return out;
}

}  // namespace

std::vector<Waypoint> waypoints_along(const std::vector<Eigen::Vector2d>& path, double z) {
  std::vector<Waypoint> out;
  if (path.empty()) return out;
  double heading = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Eigen::Vector2d d = path[i] - path[0];
    if (d.norm() > 1e-9) {
      heading = std::atan2(d.y(), d.x());
      break;
    }
  }
  out.push_back({{path[0].x(), path[0].y(), z}, heading});
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Eigen::Vector2d d = path[i] - path[i - 1];
    if (d.norm() <= 1e-9) continue;
    const double h = std::atan2(d.y(), d.x());
    if (std::abs(wrap(h - heading)) > 1e-9) out.push_back({out.back().position, h});  // turn
    heading = h;
    out.push_back({{path[i].x(), path[i].y(), z}, h});
  }
  return out;
}

std::vector<std::size_t> simplify_polyline(const std::vector<Eigen::Vector3d>& points,
                                           double tolerance_m) {
  const std::size_t n = points.size();
  if (n <= 2) {
    std::vector<std::size_t> all(n);
    for (std::size_t i = 0; i < n; ++i) all[i] = i;
    return all;
  }
  std::vector<bool> keep(n, false);
  keep.front() = keep.back() = true;
  // Distance of p from the segment [a, b].
  auto distance = [](const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    const Eigen::Vector3d ab = b - a;
    const double l2 = ab.squaredNorm();
    const double t = l2 > 0.0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
    return (a + t * ab - p).norm();
  };
  std::vector<std::pair<std::size_t, std::size_t>> stack{{0, n - 1}};
  while (!stack.empty()) {
    const auto [first, last] = stack.back();
    stack.pop_back();
    double worst = -1.0;
    std::size_t at = first;
    for (std::size_t i = first + 1; i < last; ++i) {
      const double d = distance(points[i], points[first], points[last]);
      if (d > worst) {
        worst = d;
        at = i;
      }
    }
    if (worst > tolerance_m) {
      keep[at] = true;
      stack.push_back({first, at});
      stack.push_back({at, last});
    }
  }
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < n; ++i)
    if (keep[i]) out.push_back(i);
  return out;
}

std::vector<Waypoint> read_flight_plan(const std::string& path, const FlightPlanConfig& config) {
  const bool json = path.size() >= 5 && path.substr(path.size() - 5) == ".json";
  std::vector<Waypoint> out = json ? read_route_json(path, config) : read_tum_plan(path, config);
  if (out.empty()) throw geometry::InputError(path, "no waypoint to fly");
  return out;
}

}  // namespace fpx::explorer
