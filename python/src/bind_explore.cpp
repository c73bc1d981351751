// fpx.explore, fpx.simulate, fpx.FrontierCellPlanner.
#include <chrono>
#include <filesystem>

#include "bindings.hpp"
#include "fpx/explorer/explore.hpp"
#include "fpx/explorer/planning/frontier_cell_planner.hpp"
#include "fpx/explorer/run_summary.hpp"
#include "fpx/explorer/sim/fidelity.hpp"
#include "fpx/explorer/sim/flight_plan.hpp"
#include "fpx/explorer/sim/world.hpp"
#include "fpx/floorplan/import_settings.hpp"
#include "fpx/geometry/input_error.hpp"
#include "fpx/geometry/polygon.hpp"
#include "python_planner.hpp"

namespace fpx::python {

namespace {

// The world of `env` (a name such as "maze", an environment YAML or a plan
// file) with the fidelity applied to both configs.
explorer::World make_world(const std::string& env, std::uint64_t world_seed,
                           const explorer::FidelityConfig& fidelity,
                           explorer::SimulationConfig& sim, std::string& name) {
  explorer::WorldConfig world_config;
  explorer::apply_fidelity(fidelity, world_config, sim);
  floorplan::ImportSettings settings;
  settings.input = env;
  floorplan::EnvironmentPlan e = settings.import_environment();
  name = e.environment.name;
  return explorer::World(std::move(e), world_config, world_seed);
}

py::object parse_json(const std::string& text) {
  return py::module_::import("json").attr("loads")(text);
}

py::dict coverage_curve(const explorer::ExploreResult& r) {
  const auto n = static_cast<py::ssize_t>(r.observed_fraction.size());
  py::array_t<double> t(n), area(n), walls(n);
  auto tt = t.mutable_unchecked<1>();
  auto aa = area.mutable_unchecked<1>();
  auto ww = walls.mutable_unchecked<1>();
  for (py::ssize_t k = 0; k < n; ++k) {
    tt(k) = static_cast<double>(k);
    aa(k) = r.observed_fraction[static_cast<std::size_t>(k)];
    ww(k) = r.observed_wall_fraction[static_cast<std::size_t>(k)];
  }
  py::dict d;
  d["t"] = t;
  d["free_area_fraction"] = area;
  d["wall_length_fraction"] = walls;
  return d;
}

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

py::dict explore(const std::string& env, const py::object& planner, double duration_s,
                 std::uint64_t seed, std::uint64_t world_seed, const std::string& fidelity_name,
                 bool floorplan_aided_slam, std::optional<std::string> out_dir, double clearance_m,
                 bool continuous_flight, bool map_reintegration) {
  if (!(duration_s > 0.0) || !std::isfinite(duration_s))
    throw py::value_error("explore(): duration_s must be a finite number > 0");
  explorer::ExploreConfig config;
  config.duration_s = duration_s;
  config.simulation.follow = explorer::FollowMode::kEstimate;  // the agent flies on its estimate
  config.simulation.mapping.reintegration.enabled = map_reintegration;
  const explorer::FidelityConfig fidelity = explorer::read_fidelity(fidelity_name);
  std::string env_name;
  const explorer::World world = make_world(env, world_seed, fidelity, config.simulation, env_name);

  explorer::ExplorationRunInfo info;
  explorer::ExploreResult result;
  const auto start = Clock::now();
  if (py::isinstance<py::str>(planner)) {
    config.planner = explorer::load_planner_preset(planner.cast<std::string>());
    if (floorplan_aided_slam) {
      if (config.planner.cost.reference != explorer::ReferenceKind::kFloorPlan ||
          !explorer::reads_reference(config.planner))
        throw geometry::InputError(config.planner.name,
                                   "floorplan_aided_slam needs a floor-plan planner (dafp, "
                                   "dafp-tsp)");
      config.simulation.odometry.floorplan_fix.enabled = true;
    }
    info.planner = config.planner.name;
    info.oracle = explorer::is_oracle(config.planner);
    py::gil_scoped_release release;
    result = explorer::explore(world, config, seed);
  } else {
    if (floorplan_aided_slam)
      throw py::value_error("explore(): floorplan_aided_slam needs a built-in floor-plan planner");
    if (continuous_flight) config.executor = explorer::with_continuous_flight(config.executor, {});
    if (py::isinstance<explorer::FrontierCellPlanner>(planner)) {
      // A copy: the caller's object keeps no state of this run.
      explorer::FrontierCellPlanner p = planner.cast<explorer::FrontierCellPlanner>();
      info.planner = "frontier-cells";
      py::gil_scoped_release release;
      result = explorer::explore(world, config, seed, p);
    } else {
      PythonPlanner p(planner, clearance_m);
      info.planner = py::hasattr(planner, "name")
                         ? py::str(planner.attr("name")).cast<std::string>()
                         : std::string("python");
      result = explorer::explore(world, config, seed, p);
    }
  }
  info.run = {env_name, seed, world_seed, fidelity, seconds_since(start)};
  info.aided_slam = floorplan_aided_slam;
  info.free_area_m2 = geometry::area(world.plan().free);
  if (out_dir) explorer::write_exploration_outputs(*out_dir, info, result);

  const auto& p = result.planner;
  py::dict planner_stats;
  planner_stats["segments"] = p.segments;
  planner_stats["backtracks"] = p.backtracks;
  planner_stats["expansions"] = p.expansions;
  planner_stats["gain_evaluations"] = p.gain_evaluations;
  planner_stats["global_routes"] = p.global_routes;
  planner_stats["revisit_moves"] = p.revisit_moves;
  planner_stats["revisit_closures"] = p.revisit_closures;
  py::dict timing;
  timing["decisions"] = result.timing.decisions;
  timing["next_wall_s"] = result.timing.next_wall_s;
  timing["think_wall_s"] = result.timing.think_wall_s;
  py::dict d;
  d["summary"] = parse_json(explorer::format_exploration_summary(info, result));
  d["coverage"] = coverage_curve(result);
  d["truth"] = trajectory_dict(result.simulation.ground_truth);
  d["estimate"] = trajectory_dict(result.simulation.estimate);
  d["planner"] = planner_stats;
  d["executor"] = parse_json(explorer::executor_json(result.executor).dump());
  d["timing"] = timing;
  return d;
}

py::dict simulate(const std::string& env, const std::string& trajectory, std::uint64_t seed,
                  std::uint64_t world_seed, const std::string& follow,
                  const std::string& fidelity_name, std::optional<std::string> out_dir) {
  if (follow != "truth" && follow != "estimate")
    throw py::value_error("simulate(): follow must be 'truth' or 'estimate'");
  explorer::SimulationConfig config;
  const explorer::FidelityConfig fidelity = explorer::read_fidelity(fidelity_name);
  std::string env_name;
  const explorer::World world = make_world(env, world_seed, fidelity, config, env_name);
  explorer::FlightPlanConfig plan_config;
  plan_config.height_m = world.start().position.z();
  const auto waypoints = explorer::read_flight_plan(trajectory, plan_config);
  config.follow =
      follow == "truth" ? explorer::FollowMode::kTruth : explorer::FollowMode::kEstimate;
  const auto start = Clock::now();
  explorer::SimulationResult result;
  {
    py::gil_scoped_release release;
    result = explorer::simulate_flight(world, waypoints, config, seed);
  }
  explorer::SimulationRunInfo info;
  info.run = {env_name, seed, world_seed, fidelity, seconds_since(start)};
  info.trajectory = trajectory;
  info.follow = config.follow;
  info.landmarks = world.landmarks().landmarks().size();
  if (out_dir) explorer::write_simulation_outputs(*out_dir, info, result, config.dt);
  py::dict d;
  d["summary"] = parse_json(explorer::format_simulation_summary(info, result, config.dt));
  d["truth"] = trajectory_dict(result.ground_truth);
  d["estimate"] = trajectory_dict(result.estimate);
  return d;
}

}  // namespace

void bind_explore(py::module_& m) {
  bind_agent_view(m);
  py::class_<explorer::FrontierCellPlanner>(
      m, "FrontierCellPlanner",
      "The C++ frontier planner: the reachable frontier cell of the best cluster size per "
      "second to reach it (a stand-off short of it), else the global step's route, else a "
      "quarter turn (twin of examples/python/frontier_planner.py).")
      .def(py::init([](const py::kwargs& kwargs) {
             explorer::FrontierCellPlannerConfig c;
             for (const auto& [key, value] : kwargs) {
               const std::string k = py::str(key);
               if (!py::isinstance<py::float_>(value) && !py::isinstance<py::int_>(value))
                 throw py::type_error("FrontierCellPlanner(): option '" + k + "' must be a number");
               if (k == "radius_m")
                 c.radius_m = value.cast<double>();
               else if (k == "clearance_m")
                 c.clearance_m = value.cast<double>();
               else if (k == "standoff_m")
                 c.standoff_m = value.cast<double>();
               else if (k == "min_move_m")
                 c.min_move_m = value.cast<double>();
               else if (k == "visited_radius_m")
                 c.visited_radius_m = value.cast<double>();
               else if (k == "max_checks")
                 c.max_checks = value.cast<int>();
               else if (k == "cluster_radius_m")
                 c.cluster_radius_m = value.cast<double>();
               else if (k == "speed_mps")
                 c.speed_mps = value.cast<double>();
               else if (k == "yaw_rate_radps")
                 c.yaw_rate_radps = value.cast<double>();
               else if (k == "move_overhead_s")
                 c.move_overhead_s = value.cast<double>();
               else if (k == "route_search_radius_m")
                 c.route_search_radius_m = value.cast<double>();
               else if (k == "route_min_gain_m3")
                 c.route_min_gain_m3 = value.cast<double>();
               else if (k == "route_leg_m")
                 c.route_leg_m = value.cast<double>();
               else if (k == "turn_rad")
                 c.turn_rad = value.cast<double>();
               else
                 throw py::type_error(
                     "FrontierCellPlanner() got an unknown option '" + k +
                     "'; valid: radius_m, clearance_m, standoff_m, min_move_m, visited_radius_m, "
                     "max_checks, cluster_radius_m, speed_mps, yaw_rate_radps, move_overhead_s, "
                     "route_search_radius_m, route_min_gain_m3, route_leg_m, turn_rad");
             }
             return explorer::FrontierCellPlanner(c);
           }),
           "Options (FrontierCellPlannerConfig, with its defaults): radius_m, clearance_m, "
           "standoff_m, min_move_m, visited_radius_m, max_checks, cluster_radius_m, speed_mps, "
           "yaw_rate_radps, move_overhead_s, route_search_radius_m, route_min_gain_m3, "
           "route_leg_m, turn_rad");

  m.def("explore", &explore, py::arg("env"), py::arg("planner") = "rcp",
        py::arg("duration_s") = 600.0, py::arg("seed") = 1, py::arg("world_seed") = 0,
        py::arg("fidelity") = explorer::to_string(explorer::default_profile()),
        py::arg("floorplan_aided_slam") = false, py::arg("out_dir") = py::none(),
        py::arg("clearance_m") = 0.4, py::arg("continuous_flight") = false,
        py::arg("map_reintegration") = false,
        "One exploration run, as `fpx explore`. env: maze|warehouse, an environment YAML or a "
        "plan file. planner: a preset name or YAML (rcp, aep, rh-nbvp, frontier, dap, dap-tsp, "
        "dafp, dafp-tsp), an fpx.FrontierCellPlanner, or a Python planner (a callable view -> "
        "waypoint, or an object with next(view) and optionally think, segment_clear, "
        "apply_correction, next_ahead; clearance_m is its default segment check's; "
        "continuous_flight: fly a returned list of waypoints through its corners and ask "
        "next_ahead(view) shortly before a path ends, as fuel flies; map_reintegration: build the "
        "map again at the corrected poses after loop closures, as `--map-reintegration`). "
        "Returns a dict: "
        "summary (summary.json's content), coverage curve, truth and estimate trajectories, "
        "planner stats, executor (why the flights came to rest: planner.json's \"executor\"), "
        "timing. out_dir: also write the CLI's files there.");
  m.def("simulate", &simulate, py::arg("env"), py::arg("trajectory"), py::arg("seed") = 1,
        py::arg("world_seed") = 0, py::arg("follow") = "truth",
        py::arg("fidelity") = explorer::to_string(explorer::default_profile()),
        py::arg("out_dir") = py::none(),
        "Fly a given path (route.json or TUM) through the simulated world, as `fpx simulate`. "
        "Returns summary, truth and estimate; out_dir: also write the run logs there.");
}

}  // namespace fpx::python
