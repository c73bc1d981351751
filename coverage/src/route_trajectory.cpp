#include "fpx/coverage/route_trajectory.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace fpx::coverage {

namespace {

double wrap(double a) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  a = std::fmod(a + std::numbers::pi, kTwoPi);
  if (a <= 0.0) a += kTwoPi;
  return a - std::numbers::pi;
}

class Builder {
 public:
  Builder(const TrajectoryConfig& c, std::vector<TimedPose>& out) : c_(c), out_(out) {}

  void emit(const geometry::Point2& p, double yaw) {
    out_.push_back({t_, {p.x(), p.y(), c_.height_m}, wrap(yaw)});
  }
  /// Turns in place at p from the current yaw to `target` the short way.
  void turn(const geometry::Point2& p, double target) {
    const double delta = wrap(target - yaw_);
    if (std::abs(delta) < 1e-9) return;
    if (c_.yaw_rate_radps > 0.0) {
      const double duration = std::abs(delta) / c_.yaw_rate_radps;
      const auto steps = static_cast<std::size_t>(std::ceil(duration / c_.time_step_s));
      const double t_start = t_;
      for (std::size_t k = 1; k <= steps; ++k) {
        const double f = static_cast<double>(k) / static_cast<double>(steps);
        t_ = t_start + f * duration;
        emit(p, yaw_ + f * delta);
      }
    }
    yaw_ = target;
    if (c_.yaw_rate_radps <= 0.0) {
      t_ += c_.time_step_s;
      emit(p, yaw_);
    }
  }
  void move(const geometry::Point2& a, const geometry::Point2& b) {
    const double length = (b - a).norm();
    const double duration = length / c_.speed_mps;
    const auto steps = static_cast<std::size_t>(std::ceil(duration / c_.time_step_s));
    const double t_start = t_;
    for (std::size_t k = 1; k <= steps; ++k) {
      const double f = static_cast<double>(k) / static_cast<double>(steps);
      t_ = t_start + f * duration;
      emit(a + f * (b - a), yaw_);
    }
  }
  void set_yaw(double yaw) { yaw_ = yaw; }

 private:
  const TrajectoryConfig& c_;
  std::vector<TimedPose>& out_;
  double t_ = 0.0;
  double yaw_ = 0.0;
};

}  // namespace

std::vector<TimedPose> route_trajectory(const RouteResult& route, const TrajectoryConfig& config) {
  if (!(config.speed_mps > 0.0)) throw std::invalid_argument("speed must be positive");
  if (!(config.time_step_s > 0.0)) throw std::invalid_argument("time step must be positive");
  std::vector<TimedPose> out;
  const auto& path = route.path;
  if (path.empty()) return out;
  // Viewpoint headings to face at each path vertex.
  std::vector<std::vector<double>> headings(path.size());
  if (route.turn_at_viewpoints)
    for (std::size_t k = 0; k < route.viewpoints.size() && k < route.viewpoint_path_index.size();
         ++k)
      if (route.viewpoint_path_index[k] < path.size())
        headings[route.viewpoint_path_index[k]].push_back(route.viewpoints[k].heading_rad);

  Builder b(config, out);
  // Initial yaw: along the first non-degenerate segment.
  geometry::Point2 first(1.0, 0.0);
  for (std::size_t i = 0; i + 1 < path.size(); ++i)
    if ((path[i + 1] - path[i]).norm() > 0.0) {
      first = path[i + 1] - path[i];
      break;
    }
  b.set_yaw(std::atan2(first.y(), first.x()));
  b.emit(path[0], std::atan2(first.y(), first.x()));
  for (std::size_t i = 0; i < path.size(); ++i) {
    for (double h : headings[i]) b.turn(path[i], h);
    if (i + 1 == path.size()) break;
    const geometry::Point2 d = path[i + 1] - path[i];
    if (d.norm() <= 0.0) continue;
    b.turn(path[i], std::atan2(d.y(), d.x()));
    b.move(path[i], path[i + 1]);
  }
  return out;
}

std::string to_tum(const std::vector<TimedPose>& poses) {
  std::string text = "# timestamp tx ty tz qx qy qz qw (fpx route)\n";
  char line[256];
  for (const auto& p : poses) {
    std::snprintf(line, sizeof line, "%.6f %.6f %.6f %.6f 0 0 %.9f %.9f\n", p.t, p.position.x(),
                  p.position.y(), p.position.z(), std::sin(0.5 * p.yaw_rad),
                  std::cos(0.5 * p.yaw_rad));
    text += line;
  }
  return text;
}

}  // namespace fpx::coverage
