// fpx route PLAN: a reference route that sees the walls (seed or visibility method).

#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <random>
#include <string>

#include "commands.hpp"
#include "fpx/coverage/route.hpp"
#include "fpx/coverage/route_trajectory.hpp"
#include "fpx/geometry/atomic_write.hpp"
#include "fpx/geometry/input_error.hpp"
#include "import_options.hpp"

namespace fpx::cli {

namespace {

struct RouteOptions {
  ImportOptions plan;
  std::string method = "visibility";
  double sensor_range = 5.0;
  double fov_deg = 360.0;
  double max_incidence_deg = 90.0;
  std::size_t samples = 300;
  std::uint64_t seed = 1;
  double robot_radius = 0.3;
  double grid_resolution = 0.1;
  bool fly_over_obstacles = false;
  double obstacle_cost = 2.0;
  double candidate_spacing = 0.5;
  double wall_spacing = 0.1;
  std::string output;
  std::string tum;
  double speed = 1.0;
  double height = 1.0;
  double time_step = 0.1;
  double yaw_rate_deg = 90.0;
};

nlohmann::ordered_json xy(const geometry::Point2& p) { return {p.x(), p.y()}; }

nlohmann::ordered_json route_json(const coverage::RouteResult& r, const RouteOptions& o) {
  nlohmann::ordered_json j;
  j["format"] = "fpx-route";
  j["version"] = 1;
  j["method"] = coverage::to_string(r.method);
  j["plan"] = o.plan.input;
  j["start"] = xy(r.start);
  auto& path = j["path"] = nlohmann::ordered_json::array();
  for (const auto& p : r.path) path.push_back(xy(p));
  j["length_m"] = r.length_m;
  auto& vps = j["viewpoints"] = nlohmann::ordered_json::array();
  for (const auto& v : r.viewpoints) vps.push_back(xy(v.position));
  if (r.turn_at_viewpoints) {
    auto& h = j["viewpoint_headings_deg"] = nlohmann::ordered_json::array();
    for (const auto& v : r.viewpoints) h.push_back(v.heading_rad * 180.0 / std::numbers::pi);
  }
  j["viewpoint_path_index"] = r.viewpoint_path_index;
  j["coverable_wall_fraction"] =
      r.coverable_wall_fraction ? nlohmann::ordered_json(*r.coverable_wall_fraction) : nullptr;
  j["route_wall_fraction_estimate"] =
      r.route_wall_fraction ? nlohmann::ordered_json(*r.route_wall_fraction) : nullptr;
  j["wall_length_m"] = r.wall_length_m;
  j["sensor"] = {{"range_m", o.sensor_range},
                 {"fov_deg", o.fov_deg},
                 {"max_incidence_deg", o.max_incidence_deg}};
  j["robot_radius_m"] = o.robot_radius;
  nlohmann::ordered_json stats = {{"graph_nodes", r.graph_nodes},
                                  {"graph_edges", r.graph_edges},
                                  {"dropped_unreachable", r.dropped_unreachable},
                                  {"tsp_length_m", r.tsp_length_m},
                                  {"seconds", r.seconds}};
  if (r.method == coverage::RouteMethod::kSeed) {
    stats["samples"] = o.samples;
    stats["seed"] = o.seed;
    stats["grid_resolution_m"] = o.grid_resolution;
    stats["fly_over_obstacles"] = o.fly_over_obstacles;
  } else {
    stats["candidates"] = r.candidates;
    stats["sample_candidates"] = r.sample_candidates;
    stats["candidate_spacing_m"] = o.candidate_spacing;
    stats["wall_sample_spacing_m"] = o.wall_spacing;
  }
  j["stats"] = stats;
  return j;
}

void run_route(const RouteOptions& o) {
  const floorplan::Plan plan = o.plan.import();
  const std::string& file = o.plan.input;
  std::optional<geometry::Point2> requested;
  if (o.plan.start.size() >= 2) requested = geometry::Point2(o.plan.start[0], o.plan.start[1]);
  const coverage::RouteStart start = coverage::resolve_route_start(plan, requested, o.robot_radius);
  if (!start.point) throw geometry::InputError(file, start.problem);

  coverage::RouteConfig config;
  config.sensor.range_m = o.sensor_range;
  config.sensor.fov_rad = std::min(o.fov_deg, 360.0) * std::numbers::pi / 180.0;
  config.sensor.max_incidence_rad = o.max_incidence_deg * std::numbers::pi / 180.0;
  config.robot_radius_m = o.robot_radius;
  config.grid_resolution_m = o.grid_resolution;
  config.samples = o.samples;
  config.fly_over_obstacles = o.fly_over_obstacles;
  config.obstacle_cost_factor = o.obstacle_cost;
  config.candidate_spacing_m = o.candidate_spacing;
  config.wall_sample_spacing_m = o.wall_spacing;
  config.tsp.seed = o.seed;

  coverage::RouteResult route;
  if (o.method == "seed") {
    std::mt19937_64 rng(o.seed);
    route = coverage::plan_seed_route(plan, *start.point, config, rng);
  } else {
    route = coverage::plan_visibility_route(plan, start, config);
  }
  if (!o.tum.empty()) {
    coverage::TrajectoryConfig t;
    t.speed_mps = o.speed;
    t.height_m = o.height;
    t.time_step_s = o.time_step;
    t.yaw_rate_radps = o.yaw_rate_deg * std::numbers::pi / 180.0;
    geometry::write_file_atomically(o.tum, coverage::to_tum(coverage::route_trajectory(route, t)));
  }
  geometry::write_file_atomically(o.output, route_json(route, o).dump(1) + "\n");
  std::printf("method %s\nlength_m %.3f\nviewpoints %zu\n", coverage::to_string(route.method),
              route.length_m, route.viewpoints.size());
  if (route.coverable_wall_fraction)
    std::printf("coverable_wall_fraction %.4f\n", *route.coverable_wall_fraction);
  if (route.route_wall_fraction)
    std::printf("route_wall_fraction_estimate %.4f\n", *route.route_wall_fraction);
  if (route.dropped_unreachable > 0)
    std::printf("dropped_unreachable %zu\n", route.dropped_unreachable);
  std::printf("seconds %.3f\n", route.seconds);
}

}  // namespace

void add_route_command(CLI::App& app) {
  auto o = std::make_shared<RouteOptions>();
  CLI::App* c = app.add_subcommand(
      "route",
      "Compute a reference route that sees the plan's walls and write it as route.json "
      "(path [[x, y], ...] in plan metres, length, viewpoints). --method seed: the seed's "
      "random free samples with Bresenham line-of-sight edges and a TSP path over them; "
      "--method visibility: greedy viewpoints over exact range/fov-limited visibility, TSP over "
      "geodesic distances, collision-free shortest-path legs. The route starts at --start "
      "(which also picks the plan region) or a default point.");
  add_import_options(*c, o->plan);
  c->add_option("--method", o->method, "seed | visibility")
      ->check(CLI::IsMember({"seed", "visibility"}))
      ->capture_default_str();
  c->add_option("-o,--output", o->output, "route JSON file to write (atomically)")->required();
  c->add_option("--sensor-range", o->sensor_range, "Sensor range [m]")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  c->add_option("--fov", o->fov_deg,
                "Horizontal field of view [deg]; below 360 each viewpoint gets a heading and the "
                "trajectory turns to it")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 360.0));
  c->add_option("--max-incidence", o->max_incidence_deg,
                "Visibility method: a wall sample counts as seen only below this angle between "
                "view ray and wall normal [deg] (90 = no limit)")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 90.0));
  c->add_option("--samples", o->samples, "Seed method: random free samples")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  c->add_option("--seed", o->seed, "Seed of the sample draws and the TSP kicks")
      ->capture_default_str();
  c->add_option("--robot-radius", o->robot_radius,
                "Clearance of the route from walls [m] (seed: grid clearance)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  c->add_option("--grid-resolution", o->grid_resolution, "Seed method: occupancy cell size [m]")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 10.0));
  c->add_flag("--fly-over-obstacles", o->fly_over_obstacles,
              "Seed method, warehouse variant: edges may cross obstacle footprints at a cost");
  c->add_option("--obstacle-cost", o->obstacle_cost,
                "Seed method: cost factor per metre inside obstacles with --fly-over-obstacles")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 1000.0));
  c->add_option("--candidate-spacing", o->candidate_spacing,
                "Visibility method: lattice pitch of viewpoint candidates [m]")
      ->capture_default_str()
      ->check(CLI::Range(0.05, 100.0));
  c->add_option("--wall-spacing", o->wall_spacing, "Distance between wall samples [m]")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 100.0));
  c->add_option("--tum", o->tum, "Also write the route as a timed TUM trajectory (t x y z q)");
  c->add_option("--speed", o->speed, "TUM: speed along the route [m/s]")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  c->add_option("--height", o->height, "TUM: flight height z [m]")->capture_default_str();
  c->add_option("--time-step", o->time_step, "TUM: time between poses [s]")
      ->capture_default_str()
      ->check(CLI::Range(0.001, 100.0));
  c->add_option("--yaw-rate", o->yaw_rate_deg,
                "TUM: in-place turning rate at corners and viewpoints [deg/s] (0 = instant)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  c->callback([o] { run_route(*o); });
}

}  // namespace fpx::cli
