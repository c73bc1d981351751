#include "fpx/coverage/seed_graph.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <queue>
#include <stdexcept>
#include <unordered_set>

namespace fpx::coverage {

std::size_t SeedGraph::edge_count() const {
  std::size_t n = 0;
  for (const auto& a : adjacency) n += a.size();
  return n / 2;
}

SeedGraph build_seed_graph(const PlanGrid& grid, const geometry::Point2& start,
                           const SeedGraphConfig& config, std::mt19937_64& rng) {
  const geometry::GridCell start_cell = grid.cell_of(start);
  if (grid.view().blocked(start_cell.x, start_cell.y))
    throw std::invalid_argument("the start is not in a free grid cell (wall or clearance)");

  std::vector<std::size_t> free;
  for (int y = 0; y < grid.height; ++y)
    for (int x = 0; x < grid.width; ++x)
      if (!grid.blocked[grid.index(x, y)] && !(geometry::GridCell{x, y} == start_cell))
        free.push_back(grid.index(x, y));

  std::vector<std::size_t> chosen;
  if (config.samples >= free.size()) {
    chosen = free;
  } else {
    // Uniform distinct draws by rejection (samples << free cells in practice).
    std::unordered_set<std::size_t> taken;
    std::uniform_int_distribution<std::size_t> pick(0, free.size() - 1);
    while (chosen.size() < config.samples) {
      const std::size_t c = free[pick(rng)];
      if (taken.insert(c).second) chosen.push_back(c);
    }
  }

  SeedGraph g;
  g.points.push_back(start);
  g.cells.push_back(start_cell);
  for (std::size_t c : chosen) {
    const geometry::GridCell cell{static_cast<int>(c % static_cast<std::size_t>(grid.width)),
                                  static_cast<int>(c / static_cast<std::size_t>(grid.width))};
    g.cells.push_back(cell);
    g.points.push_back(grid.center(cell));
  }
  const std::size_t n = g.points.size();
  g.adjacency.resize(n);
  const geometry::GridView view = grid.view();
  const bool obstacles = !grid.obstacle.empty();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const auto line =
          geometry::bresenham_cells(g.cells[i].x, g.cells[i].y, g.cells[j].x, g.cells[j].y);
      std::size_t in_obstacle = 0;
      bool ok = true;
      for (const auto& c : line) {
        if (view.blocked(c.x, c.y)) {
          ok = false;
          break;
        }
        if (obstacles && grid.obstacle[grid.index(c.x, c.y)]) ++in_obstacle;
      }
      if (!ok) continue;
      const double length = (g.points[i] - g.points[j]).norm();
      const double share = static_cast<double>(in_obstacle) / static_cast<double>(line.size());
      const double cost = length * (1.0 + (config.obstacle_cost_factor - 1.0) * share);
      g.adjacency[i].push_back({j, length, cost});
      g.adjacency[j].push_back({i, length, cost});
    }
  }
  return g;
}

GraphPaths shortest_paths(const SeedGraph& graph, std::size_t source) {
  const std::size_t n = graph.points.size();
  GraphPaths r;
  r.cost.assign(n, std::numeric_limits<double>::infinity());
  r.predecessor.assign(n, SIZE_MAX);
  if (source >= n) return r;
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  r.cost[source] = 0.0;
  r.predecessor[source] = source;
  queue.push({0.0, source});
  while (!queue.empty()) {
    const auto [d, u] = queue.top();
    queue.pop();
    if (d > r.cost[u]) continue;
    for (const auto& e : graph.adjacency[u]) {
      const double nd = d + e.cost;
      if (nd < r.cost[e.to]) {
        r.cost[e.to] = nd;
        r.predecessor[e.to] = u;
        queue.push({nd, e.to});
      }
    }
  }
  return r;
}

std::vector<std::size_t> extract_path(const GraphPaths& paths, std::size_t source,
                                      std::size_t target) {
  if (target >= paths.predecessor.size() || paths.predecessor[target] == SIZE_MAX) return {};
  std::vector<std::size_t> nodes{target};
  while (nodes.back() != source) nodes.push_back(paths.predecessor[nodes.back()]);
  std::reverse(nodes.begin(), nodes.end());
  return nodes;
}

}  // namespace fpx::coverage
