#include "fpx/coverage/coverage_trajectory.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>

#include "fpx/geometry/input_error.hpp"
#include "fpx/geometry/path_checks.hpp"

namespace fpx::coverage {

namespace {

using geometry::InputError;

std::ifstream open_or_throw(const std::string& path) {
  if (!geometry::is_file(path)) throw InputError(path, "no such trajectory file");
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot open the trajectory file");
  return in;
}

// Shortest signed angle from a to b, in (-pi, pi].
double angle_difference(double a, double b) {
  return std::remainder(b - a, 2.0 * std::numbers::pi);
}

}  // namespace

double quaternion_yaw(double qx, double qy, double qz, double qw) {
  return std::atan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz));
}

Trajectory read_tum_trajectory(const std::string& path) {
  std::ifstream in = open_or_throw(path);
  Trajectory trajectory;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    for (char& c : line)
      if (c == ',' || c == '\t' || c == '\r') c = ' ';
    if (line.find_first_not_of(' ') == std::string::npos) continue;
    std::istringstream fields(line);
    double v[8];
    int count = 0;
    std::string token;
    const std::string where = "line " + std::to_string(number) + ": ";
    while (fields >> token) {
      if (count == 8)
        throw InputError(path, where + "more than 8 numbers (TUM is t x y z qx qy qz qw)");
      std::size_t used = 0;
      try {
        v[count] = std::stod(token, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != token.size() || !std::isfinite(v[count]))
        throw InputError(path, where + "'" + token + "' is not a finite number");
      ++count;
    }
    if (count != 8)
      throw InputError(
          path, where + "expected 8 numbers (t x y z qx qy qz qw), found " + std::to_string(count));
    const double norm = std::sqrt(v[4] * v[4] + v[5] * v[5] + v[6] * v[6] + v[7] * v[7]);
    if (!(norm > 1e-9)) throw InputError(path, where + "zero quaternion");
    if (!trajectory.poses.empty() && !(v[0] > trajectory.poses.back().t_s))
      throw InputError(path, where + "time stamps must increase");
    trajectory.poses.push_back({v[0], {v[1], v[2]}, quaternion_yaw(v[4], v[5], v[6], v[7])});
  }
  if (trajectory.poses.empty()) throw InputError(path, "no pose in the trajectory file");
  return trajectory;
}

Trajectory route_to_trajectory(const std::vector<geometry::Point2>& path,
                               const RouteTiming& timing) {
  if (!(timing.speed_mps > 0.0) || !(timing.yaw_rate_radps > 0.0))
    throw std::invalid_argument("route timing: speed and yaw rate must be > 0");
  std::vector<geometry::Point2> points;
  for (const auto& p : path)
    if (points.empty() || (p - points.back()).norm() > 1e-12) points.push_back(p);
  Trajectory trajectory;
  if (points.empty()) return trajectory;
  if (points.size() == 1) {
    trajectory.poses.push_back({0.0, points[0], 0.0});
    return trajectory;
  }
  auto heading = [&](std::size_t i) {
    const geometry::Point2 d = points[i + 1] - points[i];
    return std::atan2(d.y(), d.x());
  };
  double t = 0.0;
  double yaw = heading(0);
  trajectory.poses.push_back({t, points[0], yaw});
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const double next = heading(i);
    if (i > 0) {
      // Turn in place at the corner, then drive the segment.
      const double turn = angle_difference(yaw, next);
      if (std::abs(turn) > 1e-12) {
        t += std::abs(turn) / timing.yaw_rate_radps;
        trajectory.poses.push_back({t, points[i], yaw + turn});
      }
    }
    yaw = next;
    t += (points[i + 1] - points[i]).norm() / timing.speed_mps;
    trajectory.poses.push_back({t, points[i + 1], yaw});
  }
  return trajectory;
}

Trajectory read_route_trajectory(const std::string& path, const RouteTiming& timing) {
  std::ifstream in = open_or_throw(path);
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path, std::string("not valid JSON: ") + e.what());
  }
  if (!doc.is_object() || !doc.contains("path"))
    throw InputError(path, "a route file needs a \"path\": [[x, y], ...]");
  const nlohmann::json& list = doc["path"];
  if (!list.is_array() || list.empty())
    throw InputError(path, "\"path\" must be a non-empty array of [x, y]");
  std::vector<geometry::Point2> points;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const nlohmann::json& p = list[i];
    if (!p.is_array() || p.size() < 2 || !p[0].is_number() || !p[1].is_number())
      throw InputError(path, "\"path\"[" + std::to_string(i) + "] is not [x, y]");
    const double x = p[0].get<double>(), y = p[1].get<double>();
    if (!std::isfinite(x) || !std::isfinite(y))
      throw InputError(path, "\"path\"[" + std::to_string(i) + "] is not finite");
    points.emplace_back(x, y);
  }
  return route_to_trajectory(points, timing);
}

Trajectory read_coverage_trajectory(const std::string& path, const RouteTiming& timing) {
  if (std::filesystem::path(path).extension() == ".json")
    return read_route_trajectory(path, timing);
  return read_tum_trajectory(path);
}

}  // namespace fpx::coverage
