#pragma once
// Reference routes over a plan: the seed project's random-sample graph tour
// and fpx's visibility route (greedy viewpoints + geodesic TSP path).

#include <cstddef>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "fpx/coverage/tsp.hpp"
#include "fpx/coverage/viewpoints.hpp"
#include "fpx/floorplan/plan.hpp"

namespace fpx::coverage {

enum class RouteMethod { kSeed, kVisibility };
const char* to_string(RouteMethod method);

struct RouteConfig {
  SensorModel sensor;           ///< range, fov, incidence limit of the viewpoint sensor
  double robot_radius_m = 0.3;  ///< clearance from walls of the route (both methods) [m]
  // Seed method.
  double grid_resolution_m = 0.1;     ///< occupancy grid cell size [m]
  std::size_t samples = 300;          ///< random free samples [count]
  bool fly_over_obstacles = false;    ///< warehouse variant: edges may cross obstacle footprints
  double obstacle_cost_factor = 2.0;  ///< cost per metre inside obstacles, relative to free [-]
  // Visibility method.
  double wall_sample_spacing_m =
      0.1;  ///< distance between wall samples [m] (0.25 left 0.1 % of the depot walls unseen)
  double candidate_spacing_m = 0.5;  ///< lattice pitch of viewpoint candidates [m]
  // Both.
  TspConfig tsp;  ///< TSP solver settings (deterministic by default)
  /// Wall-sample coverage estimate along the finished route, sampled every this
  /// far [m]; 0 = skip (see RouteResult::route_wall_fraction).
  double coverage_step_m = 0.25;
};

/// Where a route starts, or why it cannot.
struct RouteStart {
  std::optional<geometry::Point2> point;  ///< [m]
  std::string problem;                    ///< set when point is empty
  /// The plan's free space eroded by the robot radius (what the start was
  /// checked against), for plan_visibility_route to reuse.
  std::vector<geometry::PolygonWithHoles> eroded;
  double robot_radius_m = 0.0;  ///< the radius `eroded` was computed with [m]
};

/// The start of a route. A requested start must lie in the plan's free space and
/// at least `robot_radius_m` from every wall (in the eroded free space). Without
/// one: plan.start when it qualifies, else the point of a 0.25 m lattice in the
/// largest eroded component nearest to plan.start (or the plan's bbox centre).
RouteStart resolve_route_start(const floorplan::Plan& plan,
                               const std::optional<geometry::Point2>& requested,
                               double robot_radius_m);

struct RouteResult {
  RouteMethod method = RouteMethod::kVisibility;
  geometry::Point2 start{0.0, 0.0};    ///< [m]
  std::vector<geometry::Point2> path;  ///< the route polyline from the start [m]
  double length_m = 0.0;               ///< Euclidean length of path [m]
  /// Visibility: the chosen viewpoints (with headings when fov < 2 pi) in visiting
  /// order. Seed: the visited samples in tour order.
  std::vector<ViewPose> viewpoints;
  std::vector<std::size_t> viewpoint_path_index;  ///< path vertex of each viewpoint
  bool turn_at_viewpoints = false;  ///< fov < 2 pi: face each viewpoint's heading there
  double wall_length_m = 0.0;       ///< plan boundary length [m]
  /// Visibility: wall length seen by at least one candidate / wall length [-].
  std::optional<double> coverable_wall_fraction;
  /// Wall samples seen along the route (poses every coverage_step_m, heading of
  /// motion, plus the viewpoint poses when turning there) / wall length [-].
  std::optional<double> route_wall_fraction;
  std::size_t graph_nodes = 0;  ///< seed samples incl. start / reflex nodes of the visibility graph
  std::size_t graph_edges = 0;  ///< [count]
  std::size_t dropped_unreachable = 0;  ///< samples or viewpoints not reachable from the start
  std::size_t candidates = 0;           ///< visibility: candidate positions [count]
  std::size_t sample_candidates = 0;    ///< visibility: of which targeted at missed samples [count]
  double tsp_length_m = 0.0;            ///< TSP path length over graph distances (seed: costs) [m]
  double seconds = 0.0;                 ///< wall-clock time [s]
};

/// The seed's method: occupancy grid with the robot radius as wall clearance,
/// `samples` random free cells (drawn with `rng`) plus the start, Bresenham
/// line-of-sight edges, shortest paths over them (unreachable samples dropped),
/// a TSP open path from the start, expanded along the graph edges.
/// Throws std::invalid_argument on an unusable start or plan.
RouteResult plan_seed_route(const floorplan::Plan& plan, const geometry::Point2& start,
                            const RouteConfig& config, std::mt19937_64& rng);

/// fpx's method: greedy set cover of wall samples by candidate viewpoints
/// (exact range/fov-limited visibility), geodesic distances over the visibility
/// graph of the free space eroded by the robot radius, a TSP open path from the
/// start, and the route made of the geodesic shortest paths (collision-free with
/// the robot radius). Throws std::invalid_argument on an unusable start or plan.
RouteResult plan_visibility_route(const floorplan::Plan& plan, const geometry::Point2& start,
                                  const RouteConfig& config);
/// As above from a resolved start (its point must be set), reusing its eroded
/// free space when it was computed with config.robot_radius_m.
RouteResult plan_visibility_route(const floorplan::Plan& plan, const RouteStart& start,
                                  const RouteConfig& config);

/// Length of a polyline [m].
double polyline_length(const std::vector<geometry::Point2>& path);

}  // namespace fpx::coverage
