#include "fpx/explorer/planning/frontier_route.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>

namespace fpx::explorer {

namespace {

enum Cell : std::uint8_t { kBlocked = 0, kFree = 1, kUnknown = 2 };

}  // namespace

FrontierRoute route_to_frontier(const VoxelMap& map, const ViewGainEvaluator& gain,
                                const Waypoint& agent, const FrontierRouteConfig& config,
                                const ObstacleMemory* obstacles, const LegCheck& leg_check) {
  FrontierRoute out;
  const double h = map.config().resolution_m;
  const int half = static_cast<int>(std::ceil(config.search_radius_m / h));
  const int n = 2 * half + 1;
  const double x0 = agent.position.x() - half * h, y0 = agent.position.y() - half * h;
  const double z = agent.position.z();
  auto centre = [&](int i, int j) { return Eigen::Vector3d(x0 + i * h, y0 + j * h, z); };
  auto index = [n](int i, int j) { return static_cast<std::size_t>(j) * n + i; };

  // The slice: free only when free at z and 0.3 m above and below; unknown
  // when unknown at z (that is where the camera would look).
  std::vector<std::uint8_t> cell(static_cast<std::size_t>(n) * n, kBlocked);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d c = centre(i, j);
      const VoxelState s = map.state(c);
      if (s == VoxelState::kUnknown) {
        cell[index(i, j)] = kUnknown;
      } else if (s == VoxelState::kFree &&
                 map.state(c + Eigen::Vector3d(0, 0, 0.3)) == VoxelState::kFree &&
                 map.state(c - Eigen::Vector3d(0, 0, 0.3)) == VoxelState::kFree) {
        cell[index(i, j)] = kFree;
      }
    }
  // What the camera saw lately blocks its cell (the map may have drifted away from it).
  if (obstacles)
    for (const Eigen::Vector3d& p :
         obstacles->points_in_band(z - config.clearance_m, z + config.clearance_m)) {
      const auto i = static_cast<int>(std::lround((p.x() - x0) / h));
      const auto j = static_cast<int>(std::lround((p.y() - y0) / h));
      if (i >= 0 && j >= 0 && i < n && j < n) cell[index(i, j)] = kBlocked;
    }
  // Passable: free with no blocked or unknown cell within the clearance (a disc).
  const int r = static_cast<int>(std::ceil(config.clearance_m / h));
  std::vector<std::pair<int, int>> disc;
  for (int dj = -r; dj <= r; ++dj)
    for (int di = -r; di <= r; ++di)
      if ((di * di + dj * dj) * h * h <= config.clearance_m * config.clearance_m)
        disc.push_back({di, dj});
  // Frontier cells: passable ones with an unknown cell just beyond the clearance.
  const double reach = config.clearance_m + 1.5 * h;
  std::vector<std::pair<int, int>> ring;
  for (int dj = -r - 2; dj <= r + 2; ++dj)
    for (int di = -r - 2; di <= r + 2; ++di)
      if ((di * di + dj * dj) * h * h <= reach * reach) ring.push_back({di, dj});
  std::vector<std::uint8_t> passable(cell.size(), 1), near_unknown(cell.size(), 0);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      if (cell[index(i, j)] == kFree) continue;
      passable[index(i, j)] = 0;
      // Only cells on the border of the free space spread their disc.
      bool border = false;
      for (const auto& [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        const int a = i + di, b = j + dj;
        if (a >= 0 && b >= 0 && a < n && b < n && cell[index(a, b)] == kFree) border = true;
      }
      if (!border) continue;
      for (const auto& [di, dj] : disc) {
        const int a = i + di, b = j + dj;
        if (a >= 0 && b >= 0 && a < n && b < n) passable[index(a, b)] = 0;
      }
      if (cell[index(i, j)] != kUnknown) continue;
      for (const auto& [di, dj] : ring) {
        const int a = i + di, b = j + dj;
        if (a >= 0 && b >= 0 && a < n && b < n) near_unknown[index(a, b)] = 1;
      }
    }
  auto is_passable = [&](int i, int j) {
    return i >= 0 && j >= 0 && i < n && j < n && passable[index(i, j)] != 0;
  };
  // The agent stands where its clearance may be slightly less (it hugs the
  // corridor it came from): start from the nearest passable cell within 1 m.
  int si = half, sj = half;
  if (!is_passable(si, sj)) {
    double best = std::numeric_limits<double>::infinity();
    const int reach = static_cast<int>(std::ceil(1.0 / h));
    for (int dj = -reach; dj <= reach; ++dj)
      for (int di = -reach; di <= reach; ++di)
        if (is_passable(half + di, half + dj) && di * di + dj * dj < best) {
          best = di * di + dj * dj;
          si = half + di;
          sj = half + dj;
        }
    if (!is_passable(si, sj)) return out;
  }

  // Breadth-first over passable cells (8-connected); frontier cells next to
  // an unknown cell are scored in the order they are reached.
  std::vector<std::int32_t> parent(cell.size(), -1);
  std::queue<std::pair<int, int>> queue;
  parent[index(si, sj)] = static_cast<std::int32_t>(index(si, sj));
  queue.push({si, sj});
  std::vector<Eigen::Vector3d> scored;
  int goal = -1;
  double goal_yaw = 0.0;
  const double spacing2 = config.candidate_spacing_m * config.candidate_spacing_m;
  while (!queue.empty() && goal < 0 &&
         static_cast<int>(out.gains_evaluated) < config.max_candidates) {
    const auto [i, j] = queue.front();
    queue.pop();
    ++out.cells_searched;
    if (near_unknown[index(i, j)] != 0) {
      const Eigen::Vector3d c = centre(i, j);
      const bool spaced = std::none_of(scored.begin(), scored.end(), [&](const Eigen::Vector3d& q) {
        return (q - c).squaredNorm() < spacing2;
      });
      if (spaced) {
        scored.push_back(c);
        const ViewGain g = gain.evaluate(c);
        ++out.gains_evaluated;
        if (g.gain_m3 >= config.min_gain_m3) {
          goal = static_cast<int>(index(i, j));
          goal_yaw = g.yaw_rad;
          break;
        }
      }
    }
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        const int a = i + di, b = j + dj;
        if ((di == 0 && dj == 0) || !is_passable(a, b) || parent[index(a, b)] >= 0) continue;
        parent[index(a, b)] = static_cast<std::int32_t>(index(i, j));
        queue.push({a, b});
      }
  }
  if (goal < 0) return out;

  // The cell path, then line-of-sight shortening into legs.
  std::vector<std::pair<int, int>> path;
  for (int k = goal;; k = parent[static_cast<std::size_t>(k)]) {
    path.push_back({k % n, k / n});
    if (parent[static_cast<std::size_t>(k)] == k) break;
  }
  std::reverse(path.begin(), path.end());
  auto visible = [&](std::pair<int, int> a, std::pair<int, int> b) {
    const int steps = std::max(std::abs(b.first - a.first), std::abs(b.second - a.second));
    for (int s = 1; s < steps; ++s) {
      const double t = static_cast<double>(s) / steps;
      const int i = static_cast<int>(std::lround(a.first + t * (b.first - a.first)));
      const int j = static_cast<int>(std::lround(a.second + t * (b.second - a.second)));
      if (!is_passable(i, j)) return false;
    }
    return true;
  };
  const double max_cells = config.leg_m / h;
  if (si != half || sj != half) {
    const Eigen::Vector3d c = centre(si, sj);
    out.waypoints.push_back(
        {c, std::atan2(c.y() - agent.position.y(), c.x() - agent.position.x())});
    out.starts_with_escape = true;
  }
  std::size_t from = 0;
  while (from + 1 < path.size()) {
    // Legs start where the agent will be: its position, then each waypoint.
    const Eigen::Vector3d previous =
        out.waypoints.empty() ? agent.position : out.waypoints.back().position;
    std::size_t to = from + 1;
    while (to + 1 < path.size() &&
           std::hypot(path[to + 1].first - path[from].first,
                      path[to + 1].second - path[from].second) <= max_cells &&
           visible(path[from], path[to + 1]) &&
           (!leg_check || leg_check(previous, centre(path[to + 1].first, path[to + 1].second))))
      ++to;
    const Eigen::Vector3d c = centre(path[to].first, path[to].second);
    out.waypoints.push_back({c, std::atan2(c.y() - previous.y(), c.x() - previous.x())});
    from = to;
  }
  if (!out.waypoints.empty()) out.waypoints.back().yaw = goal_yaw;
  return out;
}

}  // namespace fpx::explorer
