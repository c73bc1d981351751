// The seed project's route: random samples, Bresenham graph, TSP open path.

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "fpx/coverage/plan_grid.hpp"
#include "fpx/coverage/route.hpp"
#include "fpx/coverage/seed_graph.hpp"
#include "fpx/geometry/visibility.hpp"

namespace fpx::coverage {

namespace {

/// The free grid cell nearest to `p` within `max_cells` (Chebyshev rings), or p's own cell.
geometry::GridCell nearest_free_cell(const PlanGrid& grid, const geometry::Point2& p,
                                     int max_cells) {
  const geometry::GridCell c = grid.cell_of(p);
  const geometry::GridView view = grid.view();
  if (!view.blocked(c.x, c.y)) return c;
  double best = std::numeric_limits<double>::infinity();
  geometry::GridCell found = c;
  for (int ring = 1; ring <= max_cells && !std::isfinite(best); ++ring)
    for (int dy = -ring; dy <= ring; ++dy)
      for (int dx = -ring; dx <= ring; ++dx) {
        if (std::max(std::abs(dx), std::abs(dy)) != ring) continue;
        const geometry::GridCell q{c.x + dx, c.y + dy};
        if (view.blocked(q.x, q.y)) continue;
        const double d = (grid.center(q) - p).squaredNorm();
        if (d < best) {
          best = d;
          found = q;
        }
      }
  return found;
}

}  // namespace

RouteResult plan_seed_route(const floorplan::Plan& plan, const geometry::Point2& start,
                            const RouteConfig& config, std::mt19937_64& rng) {
  const auto t0 = std::chrono::steady_clock::now();
  PlanGridConfig grid_config;
  grid_config.resolution_m = config.grid_resolution_m;
  grid_config.clearance_m = config.robot_radius_m;
  grid_config.block_obstacles = !config.fly_over_obstacles;
  const PlanGrid grid = rasterize_plan(plan, grid_config);
  // The start keeps the clearance exactly, but its cell centre may not: use the
  // nearest free cell for its Bresenham lines.
  const geometry::GridCell start_cell = nearest_free_cell(grid, start, 3);
  if (grid.view().blocked(start_cell.x, start_cell.y))
    throw std::invalid_argument("the start has no free grid cell nearby");

  SeedGraphConfig graph_config;
  graph_config.samples = config.samples;
  graph_config.obstacle_cost_factor = config.obstacle_cost_factor;
  SeedGraph graph = build_seed_graph(grid, grid.center(start_cell), graph_config, rng);
  graph.points[0] = start;

  RouteResult result;
  result.method = RouteMethod::kSeed;
  result.start = start;
  result.graph_nodes = graph.points.size();
  result.graph_edges = graph.edge_count();
  result.wall_length_m = geometry::boundary_length(plan.free);

  const GraphPaths from_start = shortest_paths(graph, 0);
  std::vector<std::size_t> nodes;  // reachable graph nodes, start first
  for (std::size_t i = 0; i < graph.points.size(); ++i)
    if (std::isfinite(from_start.cost[i])) nodes.push_back(i);
  result.dropped_unreachable = graph.points.size() - nodes.size();

  const std::size_t n = nodes.size();
  std::vector<GraphPaths> paths;
  paths.reserve(n);
  std::vector<double> matrix(n * n, 0.0);
  for (std::size_t a = 0; a < n; ++a) {
    paths.push_back(a == 0 ? from_start : shortest_paths(graph, nodes[a]));
    for (std::size_t b = 0; b < n; ++b) matrix[a * n + b] = paths[a].cost[nodes[b]];
  }
  // Dijkstra costs are symmetric up to rounding; make the matrix exactly so.
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b)
      matrix[a * n + b] = matrix[b * n + a] = std::min(matrix[a * n + b], matrix[b * n + a]);

  // An open TSP path from the start (node 0); a lone start is its own path.
  const TspResult tsp =
      solve_tsp_path(TspDistances::matrix(n, std::move(matrix)), 0, std::nullopt, config.tsp);
  const std::vector<std::size_t>& order = tsp.order;
  result.tsp_length_m = tsp.length;
  result.path.push_back(start);
  for (std::size_t k = 0; k + 1 < order.size(); ++k) {
    const auto hops = extract_path(paths[order[k]], nodes[order[k]], nodes[order[k + 1]]);
    for (std::size_t h = 1; h < hops.size(); ++h) result.path.push_back(graph.points[hops[h]]);
    result.viewpoints.push_back({graph.points[nodes[order[k + 1]]], 0.0});
    result.viewpoint_path_index.push_back(result.path.size() - 1);
  }
  result.length_m = polyline_length(result.path);

  if (config.coverage_step_m > 0.0) {
    const geometry::VisibilityComputer visibility(plan.free);
    const WallVisibility walls(visibility, wall_samples(plan.free, config.wall_sample_spacing_m),
                               config.sensor);
    result.route_wall_fraction =
        seen_wall_fraction(walls, poses_along_path(result.path, config.coverage_step_m));
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace fpx::coverage
