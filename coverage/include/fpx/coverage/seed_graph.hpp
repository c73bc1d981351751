#pragma once
// The seed project's plan graph: random free cells of the occupancy grid,
// joined where the Bresenham line between them is free, Euclidean weights.
// The warehouse variant lets edges cross obstacle footprints at a cost factor.

#include <cstddef>
#include <random>
#include <vector>

#include "fpx/coverage/plan_grid.hpp"

namespace fpx::coverage {

struct SeedGraphConfig {
  std::size_t samples = 300;  ///< random free cells besides the start [count]
  /// Warehouse variant: edges may cross obstacle footprints (a MAV flies over
  /// shelves); the part inside them costs this factor times its length [-].
  /// Only used when the grid was built with block_obstacles = false.
  double obstacle_cost_factor = 2.0;
};

struct SeedGraphEdge {
  std::size_t to = 0;     ///< neighbour node
  double length_m = 0.0;  ///< Euclidean length [m]
  double cost = 0.0;      ///< weight: length, obstacle part times obstacle_cost_factor [m]
};

struct SeedGraph {
  std::vector<geometry::Point2> points;               ///< node 0 = the start [m]
  std::vector<geometry::GridCell> cells;              ///< each node's grid cell
  std::vector<std::vector<SeedGraphEdge>> adjacency;  ///< undirected, both directions stored
  std::size_t edge_count() const;
};

/// Node 0 is `start` (its cell must be free), then `samples` distinct free
/// cells drawn uniformly with `rng` (all free cells when there are fewer), at
/// their centres. Every pair whose Bresenham line has only free cells is an
/// edge; with obstacles left free in the grid, cost = L * (1 + (f - 1) k / m)
/// for k obstacle cells among the line's m cells. Throws std::invalid_argument
/// when the start cell is blocked.
SeedGraph build_seed_graph(const PlanGrid& grid, const geometry::Point2& start,
                           const SeedGraphConfig& config, std::mt19937_64& rng);

/// Single-source shortest paths (Dijkstra over edge costs).
struct GraphPaths {
  std::vector<double> cost;              ///< +inf when unreachable
  std::vector<std::size_t> predecessor;  ///< predecessor[source] = source; SIZE_MAX unreachable
};
GraphPaths shortest_paths(const SeedGraph& graph, std::size_t source);

/// Nodes from `source` to `target` along `paths` (computed from source), both included;
/// empty when unreachable.
std::vector<std::size_t> extract_path(const GraphPaths& paths, std::size_t source,
                                      std::size_t target);

}  // namespace fpx::coverage
