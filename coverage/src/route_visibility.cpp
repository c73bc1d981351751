// fpx's visibility route: viewpoints by greedy set cover, geodesic TSP path.

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "fpx/coverage/route.hpp"
#include "fpx/geometry/validate.hpp"
#include "fpx/geometry/visibility.hpp"
#include "fpx/geometry/visibility_graph.hpp"

namespace fpx::coverage {

RouteResult plan_visibility_route(const floorplan::Plan& plan, const geometry::Point2& start,
                                  const RouteConfig& config) {
  const auto t0 = std::chrono::steady_clock::now();
  geometry::VisibilityGraphConfig graph_config;
  graph_config.robot_radius_m = config.robot_radius_m;
  const geometry::VisibilityGraph graph(plan.free, graph_config);
  const geometry::PolygonWithHoles* reachable = nullptr;
  for (const auto& r : graph.regions())
    if (geometry::contains(r, start)) reachable = &r;
  if (reachable == nullptr)
    throw std::invalid_argument("the start is not in the free space eroded by the robot radius");

  const geometry::VisibilityComputer visibility(plan.free);
  const WallVisibility walls(visibility, wall_samples(plan.free, config.wall_sample_spacing_m),
                             config.sensor);
  ViewpointConfig vp;
  vp.sensor = config.sensor;
  vp.wall_sample_spacing_m = config.wall_sample_spacing_m;
  vp.robot_radius_m = config.robot_radius_m;
  vp.candidate_spacing_m = config.candidate_spacing_m;
  const auto candidates = viewpoint_candidates(plan.free, *reachable, vp);
  const ViewpointSelection selection = select_viewpoints(walls, candidates, start, vp, reachable);

  RouteResult result;
  result.method = RouteMethod::kVisibility;
  result.start = start;
  result.wall_length_m = selection.wall_length_m;
  result.coverable_wall_fraction = selection.coverable_fraction;
  result.candidates = selection.candidates;
  result.sample_candidates = selection.sample_candidates;
  result.graph_nodes = graph.nodes().size();
  result.graph_edges = graph.edge_count();
  result.turn_at_viewpoints = config.sensor.fov_rad < 2.0 * std::numbers::pi;

  // TSP nodes: the start, then each distinct viewpoint position (poses of one
  // position with several headings are visited together).
  std::vector<geometry::Point2> positions{start};
  std::vector<std::vector<std::size_t>> poses_at{{}};
  for (std::size_t k = 0; k < selection.viewpoints.size(); ++k) {
    const auto& p = selection.viewpoints[k].position;
    std::size_t at = 1;
    while (at < positions.size() && positions[at] != p) ++at;
    if (at == positions.size()) {
      positions.push_back(p);
      poses_at.emplace_back();
    }
    poses_at[at].push_back(k);
  }
  std::vector<std::size_t> nodes{0};
  std::vector<std::vector<double>> rows;
  rows.push_back(graph.distances_from(start, positions));
  for (std::size_t i = 1; i < positions.size(); ++i) {
    if (!std::isfinite(rows[0][i])) {
      result.dropped_unreachable += poses_at[i].size();
      continue;
    }
    nodes.push_back(i);
  }
  for (std::size_t a = 1; a < nodes.size(); ++a)
    rows.push_back(graph.distances_from(positions[nodes[a]], positions));
  const std::size_t n = nodes.size();
  std::vector<double> matrix(n * n, 0.0);
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b)
      matrix[a * n + b] = matrix[b * n + a] = std::min(rows[a][nodes[b]], rows[b][nodes[a]]);

  // An open TSP path from the start (node 0); a lone start is its own path.
  const TspResult tsp =
      solve_tsp_path(TspDistances::matrix(n, std::move(matrix)), 0, std::nullopt, config.tsp);
  const std::vector<std::size_t>& order = tsp.order;
  result.tsp_length_m = tsp.length;
  result.path.push_back(start);
  for (std::size_t k = 0; k + 1 < order.size(); ++k) {
    const auto leg =
        graph.shortest_path(positions[nodes[order[k]]], positions[nodes[order[k + 1]]]);
    if (!leg.reachable()) throw std::logic_error("visibility route: a leg became unreachable");
    for (std::size_t h = 1; h < leg.points.size(); ++h) result.path.push_back(leg.points[h]);
    for (std::size_t pose : poses_at[nodes[order[k + 1]]]) {
      result.viewpoints.push_back(selection.viewpoints[pose]);
      result.viewpoint_path_index.push_back(result.path.size() - 1);
    }
  }
  result.length_m = polyline_length(result.path);

  if (config.coverage_step_m > 0.0) {
    auto poses = poses_along_path(result.path, config.coverage_step_m);
    if (result.turn_at_viewpoints)
      poses.insert(poses.end(), result.viewpoints.begin(), result.viewpoints.end());
    result.route_wall_fraction = seen_wall_fraction(walls, poses);
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace fpx::coverage
