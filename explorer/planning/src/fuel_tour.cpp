#include "fpx/explorer/planning/fuel_tour.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>

#include "fpx/coverage/tsp.hpp"

namespace fpx::explorer {

namespace {

// |wrap(yaw_b - yaw_a)| / yaw_rate_max: the turn's time the short way round [s].
double turn_time(double yaw_a, double yaw_b, double yaw_rate_max_radps) {
  return std::abs(std::remainder(yaw_b - yaw_a, 2.0 * std::numbers::pi)) / yaw_rate_max_radps;
}

}  // namespace

double time_lower_bound(double length_m, double yaw_a, double yaw_b, double v_max_mps,
                        double yaw_rate_max_radps) {
  return std::max(length_m / v_max_mps, turn_time(yaw_a, yaw_b, yaw_rate_max_radps));
}

double time_from_agent(double length_m, const Waypoint& agent, const Waypoint& to,
                       const Eigen::Vector3d& direction, double weight_s_per_rad, double v_max_mps,
                       double yaw_rate_max_radps) {
  double translation = length_m / v_max_mps;
  const Eigen::Vector3d move = to.position - agent.position;
  if (direction.norm() > 1e-9 && move.norm() > 1e-9)  // `direction` is a unit vector or zero
    translation +=
        weight_s_per_rad * std::acos(std::clamp(direction.dot(move.normalized()), -1.0, 1.0));
  return std::max(translation, turn_time(agent.yaw, to.yaw, yaw_rate_max_radps));
}

std::vector<std::size_t> solve_global_tour(
    const std::vector<double>& from_agent,
    const std::function<double(std::size_t, std::size_t)>& between, int tsp_iterations) {
  const std::size_t n = from_agent.size();
  if (n <= 1) {
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t{0});
    return order;
  }
  // Node 0 is the agent, node i + 1 the i-th cluster.
  std::vector<double> matrix((n + 1) * (n + 1), 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    matrix[i + 1] = matrix[(i + 1) * (n + 1)] = from_agent[i];
    for (std::size_t j = i + 1; j < n; ++j)
      matrix[(i + 1) * (n + 1) + j + 1] = matrix[(j + 1) * (n + 1) + i + 1] = between(i, j);
  }
  // A tour over tens of clusters, solved at every decision: nearest-neighbour
  // candidates and 10-flip moves cost less than the solver's defaults (tuned
  // for 1000+ nodes) and lose nothing at this size.
  coverage::TspConfig config;
  config.max_iterations = static_cast<std::uint64_t>(tsp_iterations);
  config.candidates = coverage::TspCandidates::kNearest;
  config.lk_max_depth = 10;
  const coverage::TspResult result = coverage::solve_tsp_path(
      coverage::TspDistances::matrix(n + 1, std::move(matrix)), 0, std::nullopt, config);
  std::vector<std::size_t> order;
  for (const std::size_t node : result.order)
    if (node != 0) order.push_back(node - 1);
  return order;
}

std::vector<std::size_t> usable_viewpoints(const std::vector<Waypoint>& candidates,
                                           const std::vector<bool>& reachable,
                                           const Eigen::Vector3d& agent, double min_distance_m) {
  std::vector<std::size_t> near;
  std::vector<std::size_t> far;
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    if (!reachable[k]) continue;
    const bool far_enough = (candidates[k].position - agent).norm() >= min_distance_m;
    (far_enough ? far : near).push_back(k);
  }
  if (!far.empty()) return far;
  return near;
}

std::vector<std::size_t> refine_viewpoints(const Waypoint& agent,
                                           const std::vector<std::vector<Waypoint>>& layers,
                                           const std::optional<Waypoint>& then,
                                           const PoseCost& cost) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (layers.empty()) return {};
  // The layers form a DAG: Dijkstra on it settles layer by layer.
  std::vector<std::vector<double>> best(layers.size());
  std::vector<std::vector<std::size_t>> parent(layers.size());
  for (std::size_t k = 0; k < layers.size(); ++k) {
    best[k].assign(layers[k].size(), kInf);
    parent[k].assign(layers[k].size(), 0);
    for (std::size_t j = 0; j < layers[k].size(); ++j) {
      if (k == 0) {
        best[0][j] = cost(agent, layers[0][j]);
        continue;
      }
      for (std::size_t i = 0; i < layers[k - 1].size(); ++i) {
        const double c = best[k - 1][i] + cost(layers[k - 1][i], layers[k][j]);
        if (c < best[k][j]) {
          best[k][j] = c;
          parent[k][j] = i;
        }
      }
    }
  }
  const std::size_t last = layers.size() - 1;
  std::size_t end = 0;
  double end_cost = kInf;
  for (std::size_t j = 0; j < layers[last].size(); ++j) {
    const double c = best[last][j] + (then ? cost(layers[last][j], *then) : 0.0);
    if (c < end_cost) {
      end_cost = c;
      end = j;
    }
  }
  std::vector<std::size_t> chosen(layers.size());
  chosen[last] = end;
  for (std::size_t k = last; k > 0; --k) chosen[k - 1] = parent[k][chosen[k]];
  return chosen;
}

}  // namespace fpx::explorer
