#include "fpx/explorer/planning/frontier_cell_planner.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "fpx/geometry/input_error.hpp"

namespace fpx::explorer {

void FrontierCellPlannerConfig::validate() const {
  const auto require = [](bool ok, const char* what) {
    if (!ok) throw geometry::InputError("frontier cell planner", what);
  };
  const auto positive = [](double v) { return v > 0.0 && std::isfinite(v); };
  const auto non_negative = [](double v) { return v >= 0.0 && std::isfinite(v); };
  require(positive(radius_m), "radius_m must be a finite number > 0");
  require(non_negative(clearance_m), "clearance_m must be a finite number >= 0");
  require(non_negative(standoff_m), "standoff_m must be a finite number >= 0");
  require(positive(min_move_m), "min_move_m must be a finite number > 0");
  require(non_negative(visited_radius_m), "visited_radius_m must be a finite number >= 0");
  require(max_checks >= 1, "max_checks must be >= 1");
  require(non_negative(cluster_radius_m), "cluster_radius_m must be a finite number >= 0");
  require(positive(speed_mps), "speed_mps must be a finite number > 0");
  require(positive(yaw_rate_radps), "yaw_rate_radps must be a finite number > 0");
  require(positive(move_overhead_s), "move_overhead_s must be a finite number > 0");
  require(positive(route_search_radius_m), "route_search_radius_m must be a finite number > 0");
  require(non_negative(route_min_gain_m3), "route_min_gain_m3 must be a finite number >= 0");
  require(positive(route_leg_m), "route_leg_m must be a finite number > 0");
  require(std::isfinite(turn_rad), "turn_rad must be finite");
}

FrontierCellPlanner::FrontierCellPlanner(const FrontierCellPlannerConfig& config)
    : config_(config) {
  config_.validate();
}

bool FrontierCellPlanner::near_visited(const Eigen::Vector3d& cell) const {
  const double r2 = config_.visited_radius_m * config_.visited_radius_m;
  return std::any_of(visited_.begin(), visited_.end(), [&](const Eigen::Vector2d& v) {
    const double dx = v.x() - cell.x(), dy = v.y() - cell.y();
    return dx * dx + dy * dy < r2;
  });
}

std::vector<double> FrontierCellPlanner::utilities(const std::vector<Eigen::Vector3d>& cells,
                                                   const Waypoint& agent) const {
  const double r2 = config_.cluster_radius_m * config_.cluster_radius_m;
  std::vector<double> u(cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) {
    std::size_t cluster = 0;
    for (const Eigen::Vector3d& other : cells) {
      const double ex = cells[i].x() - other.x(), ey = cells[i].y() - other.y();
      cluster += ex * ex + ey * ey < r2;
    }
    const double dx = cells[i].x() - agent.position.x(), dy = cells[i].y() - agent.position.y();
    const double length = std::sqrt(dx * dx + dy * dy);
    const double turn =
        std::abs(std::remainder(std::atan2(dy, dx) - agent.yaw, 2.0 * std::numbers::pi));
    const double seconds = std::max(length - config_.standoff_m, 0.0) / config_.speed_mps +
                           turn / config_.yaw_rate_radps + config_.move_overhead_s;
    u[i] = static_cast<double>(cluster) / seconds;
  }
  return u;
}

std::optional<Waypoint> FrontierCellPlanner::best_cell(AgentView& view,
                                                       std::optional<double> max_segment_m) {
  const Waypoint agent = view.estimate();
  const Eigen::Vector3d& a = agent.position;
  const std::vector<Eigen::Vector3d> cells = view.frontier_cells(config_.radius_m);
  const std::vector<double> u = utilities(cells, agent);
  // Best first (ties keep the grid order).
  std::vector<std::size_t> order(cells.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t i, std::size_t j) { return u[i] > u[j]; });
  int checked = 0;
  for (const std::size_t i : order) {
    const double dx = cells[i].x() - a.x(), dy = cells[i].y() - a.y();
    const double length = std::sqrt(dx * dx + dy * dy);
    double move = length - config_.standoff_m;
    if (move < config_.min_move_m || near_visited(cells[i])) continue;
    if (checked >= config_.max_checks) break;
    ++checked;
    if (max_segment_m && *max_segment_m < move) move = *max_segment_m;
    const double f = move / length;
    const Eigen::Vector3d target(a.x() + f * dx, a.y() + f * dy, a.z());
    ++stats_.gain_evaluations;
    if (!view.segment_clear(a, target, config_.clearance_m)) continue;
    visited_.emplace_back(cells[i].x(), cells[i].y());
    return Waypoint{target, std::atan2(dy, dx)};
  }
  return std::nullopt;
}

Waypoint FrontierCellPlanner::next(AgentView& view, std::optional<double> max_segment_m) {
  if (queued_.empty()) {
    if (const auto w = best_cell(view, max_segment_m)) {
      ++stats_.segments;
      return *w;
    }
    FrontierRouteConfig rc;
    rc.clearance_m = config_.clearance_m;
    rc.search_radius_m = config_.route_search_radius_m;
    rc.min_gain_m3 = config_.route_min_gain_m3;
    rc.leg_m = config_.route_leg_m;
    ++stats_.global_searches;
    const FrontierRoute route = view.route_to_frontier(rc);
    if (route.waypoints.empty()) {
      ++stats_.backtracks;
      const Waypoint agent = view.estimate();
      return {agent.position, agent.yaw + config_.turn_rad};
    }
    ++stats_.global_routes;
    queued_.assign(route.waypoints.begin(), route.waypoints.end());
  }
  const Waypoint w = queued_.front();
  queued_.pop_front();
  ++stats_.segments;
  return w;
}

bool FrontierCellPlanner::segment_clear(AgentView& view, const Eigen::Vector3d& a,
                                        const Eigen::Vector3d& b) {
  const bool clear = view.segment_clear(a, b, config_.clearance_m);
  if (!clear) queued_.clear();  // the rest of the route was planned past a blocked move
  return clear;
}

void FrontierCellPlanner::apply_correction(const geometry::SE3& C) {
  explorer::apply_correction(C, queued_);
}

}  // namespace fpx::explorer
