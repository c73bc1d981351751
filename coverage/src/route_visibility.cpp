// fpx's visibility route: viewpoints by greedy set cover, geodesic TSP path.

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "fpx/coverage/route.hpp"
#include "fpx/geometry/offset.hpp"
#include "fpx/geometry/validate.hpp"
#include "fpx/geometry/visibility.hpp"
#include "fpx/geometry/visibility_graph.hpp"

namespace fpx::coverage {

RouteResult plan_visibility_route(const floorplan::Plan& plan, const geometry::Point2& start,
                                  const RouteConfig& config) {
  RouteStart resolved;
  resolved.point = start;
  return plan_visibility_route(plan, resolved, config);
}

RouteResult plan_visibility_route(const floorplan::Plan& plan, const RouteStart& resolved,
                                  const RouteConfig& config) {
  if (!resolved.point) throw std::invalid_argument("plan_visibility_route: no start");
  const geometry::Point2 start = *resolved.point;
  const auto t0 = std::chrono::steady_clock::now();
  if (!(config.robot_radius_m >= 0.0))
    throw std::invalid_argument("VisibilityGraph: robot_radius_m must be >= 0");
  if (const auto problem = geometry::find_polygon_problem(plan.free))
    throw std::invalid_argument("VisibilityGraph: invalid free region: " + *problem);
  // The eroded space once (geometry::shrink), shared with the start search.
  std::vector<geometry::PolygonWithHoles> eroded =
      !resolved.eroded.empty() && resolved.robot_radius_m == config.robot_radius_m ? resolved.eroded
      : config.robot_radius_m > 0.0 ? geometry::shrink(plan.free, config.robot_radius_m)
                                    : std::vector<geometry::PolygonWithHoles>{plan.free};
  const auto graph = geometry::VisibilityGraph::over_regions(std::move(eroded));
  const geometry::VisibilityComputer visibility(plan.free);
  const WallVisibility walls(visibility, wall_samples(plan.free, config.wall_sample_spacing_m),
                             config.sensor);
  const std::ptrdiff_t component = graph.component_of(start);
  if (component < 0)
    throw std::invalid_argument("the start is not in the free space eroded by the robot radius");
  const geometry::PolygonWithHoles& reachable = graph.regions()[std::size_t(component)];
  // Membership by the graph's edge index: a polygon scan per point was the
  // bottleneck on SLAM maps with thousands of vertices.
  const InRegion in_reachable = [&](const geometry::Point2& p) {
    return graph.component_of(p) == component;
  };
  ViewpointConfig vp;
  vp.sensor = config.sensor;
  vp.wall_sample_spacing_m = config.wall_sample_spacing_m;
  vp.robot_radius_m = config.robot_radius_m;
  vp.candidate_spacing_m = config.candidate_spacing_m;
  const auto candidates =
      viewpoint_candidates(plan.free, geometry::bounding_box(reachable), in_reachable, vp);
  const ViewpointSelection selection =
      select_viewpoints(walls, candidates, start, vp, in_reachable);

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
  // All geodesic distances at once: each position linked to the graph once.
  const std::vector<double> all = graph.distance_matrix(positions);
  const std::size_t m = positions.size();
  std::vector<std::size_t> nodes{0};
  for (std::size_t i = 1; i < m; ++i) {
    if (!std::isfinite(all[i])) {
      result.dropped_unreachable += poses_at[i].size();
      continue;
    }
    nodes.push_back(i);
  }
  const std::size_t n = nodes.size();
  std::vector<double> matrix(n * n, 0.0);
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b) matrix[a * n + b] = all[nodes[a] * m + nodes[b]];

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
