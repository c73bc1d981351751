// fpx simulate --env ENV --trajectory PATH -o DIR: fly a given path through a
// simulated world and write the run logs plus summary.json.

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "fidelity_option.hpp"
#include "fpx/evaluation/metrics/ate.hpp"
#include "fpx/explorer/run_summary.hpp"
#include "fpx/explorer/sim/flight_plan.hpp"
#include "fpx/explorer/sim/simulation.hpp"
#include "fpx/geometry/input_error.hpp"
#include "import_options.hpp"
#include "progress_bar.hpp"

namespace fpx::cli {

namespace {

struct SimulateOptions {
  ImportOptions env;
  std::string trajectory;
  std::string output;
  std::uint64_t seed = 1;
  std::uint64_t world_seed = 0;
  std::string follow = "truth";
  double height_m = 0.0;
  double map_resolution_m = 0.15;
  double map_rate_hz = 2.0;
  double max_duration_s = 14400.0;
  double v_max = 1.0;
  bool no_loop_closure = false;
  bool progress = false;
  std::string fidelity = explorer::to_string(explorer::default_profile());
};

void run_simulate(const SimulateOptions& o) {
  auto bad = [&](const std::string& what) { throw geometry::InputError(o.trajectory, what); };
  if (o.follow != "estimate" && o.follow != "truth") bad("--follow must be estimate or truth");
  if (!(o.map_resolution_m > 0.0) || !(o.map_rate_hz > 0.0) || !(o.max_duration_s > 0.0) ||
      !(o.v_max > 0.0))
    bad("--map-resolution, --map-rate, --max-duration and --v-max must be > 0");

  explorer::SimulationConfig config;
  explorer::WorldConfig world_config;
  const explorer::FidelityConfig fidelity = apply_fidelity_option(o.fidelity, world_config, config);
  floorplan::EnvironmentPlan env = o.env.import_environment();
  const std::string env_name = env.environment.name;
  const explorer::World world(std::move(env), world_config, o.world_seed);
  explorer::FlightPlanConfig plan_config;
  plan_config.height_m = o.height_m > 0.0 ? o.height_m : world.start().position.z();
  const std::vector<explorer::Waypoint> waypoints =
      explorer::read_flight_plan(o.trajectory, plan_config);

  config.follow =
      o.follow == "truth" ? explorer::FollowMode::kTruth : explorer::FollowMode::kEstimate;
  config.mapping.voxels.resolution_m = o.map_resolution_m;
  config.mapping.rate_hz = o.map_rate_hz;
  config.max_duration_s = o.max_duration_s;
  config.kinematics.v_max = o.v_max;
  config.odometry.enable_loop_closure = !o.no_loop_closure;

  explorer::SimulationProgress progress;
  if (o.progress || ::isatty(STDERR_FILENO)) {
    auto bar = std::make_shared<ProgressBar>("simulate");
    progress = [bar](double t, std::size_t done, std::size_t total) {
      char note[64];
      std::snprintf(note, sizeof note, "waypoints, %.0f s simulated", t);
      (*bar)(done, total, note);
    };
  }
  const auto wall_start = std::chrono::steady_clock::now();
  const explorer::SimulationResult result =
      explorer::simulate_flight(world, waypoints, config, o.seed, progress);
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  explorer::SimulationRunInfo info;
  info.run = {env_name, o.seed, o.world_seed, fidelity, wall_s};
  info.trajectory = o.trajectory;
  info.follow = config.follow;
  info.landmarks = world.landmarks().landmarks().size();
  explorer::write_simulation_outputs(o.output, info, result, config.dt);

  const auto ate =
      evaluation::compute_ate(result.ground_truth, result.estimate, {evaluation::Alignment::none});
  const std::size_t closures = explorer::loop_closure_count(result);
  const explorer::VoxelCounts voxels = result.map->counts();
  const auto& s = result.stats;
  std::printf("simulated %.1f s (%.1f m, %zu waypoints) in %.2f s wall: %.0fx real time\n",
              s.duration_s, s.distance_m, s.waypoints_flown, wall_s,
              wall_s > 0.0 ? s.duration_s / wall_s : 0.0);
  std::printf("keyframes %zu, loop closures %zu, diverged %s, collisions %zu\n",
              result.keyframes.size(), closures, result.diverged ? "yes" : "no",
              result.collisions.size());
  std::printf("online ATE rmse %.3f m (max %.3f m)\n", ate.translation.rmse, ate.translation.max);
  std::printf("map %zu occupied, %zu free voxels at %.2f m\n", voxels.occupied, voxels.free,
              o.map_resolution_m);
  std::printf("wrote %s/{gt.tum,est.tum,keyframes.json,events.jsonl,map.bt,summary.json}\n",
              o.output.c_str());
}

}  // namespace

void add_simulate_command(CLI::App& app) {
  auto o = std::make_shared<SimulateOptions>();
  CLI::App* c = app.add_subcommand(
      "simulate",
      "Fly a given path (route.json from `fpx route`, or a TUM trajectory) through a simulated "
      "world: MAV kinematics, drifting VIO with landmarks, loop closures and a pose graph, depth "
      "images integrated into an OctoMap at the estimated pose, collisions against the true "
      "world. Writes gt.tum, est.tum, keyframes.json, events.jsonl, map.bt and summary.json into "
      "DIR. Deterministic: the same seed gives the same logs.");
  add_import_options(*c, o->env, "--env");
  c->add_option("--trajectory", o->trajectory,
                "Path to fly: route.json (\"path\": [[x, y], ...], flown at --height, turning in "
                "place at vertices) or TUM (t x y z qx qy qz qw)")
      ->required()
      ->check(CLI::ExistingFile);
  c->add_option("-o,--output", o->output, "Output directory (created if missing)")->required();
  c->add_option("--seed", o->seed, "Run seed (odometry noise, detections, RANSAC)")
      ->capture_default_str();
  c->add_option("--world-seed", o->world_seed,
                "Seed of the world: its landmarks and as-built draws")
      ->capture_default_str();
  c->add_option("--follow", o->follow,
                "truth: the MAV flies the path exactly and SLAM estimates it (a replay); estimate: "
                "the path is in the agent's frame and flown on the drifting estimate, so drift "
                "moves the true flight (and may collide)")
      ->capture_default_str();
  c->add_option("--height", o->height_m,
                "route.json: flight height [m] (default: the environment's start height)");
  c->add_option("--map-resolution", o->map_resolution_m, "OctoMap voxel size [m]")
      ->capture_default_str();
  c->add_option("--map-rate", o->map_rate_hz, "Depth images integrated per simulated second [Hz]")
      ->capture_default_str();
  c->add_option("--v-max", o->v_max, "Maximum speed [m/s]")->capture_default_str();
  c->add_option("--max-duration", o->max_duration_s, "Stop after this much simulated time [s]")
      ->capture_default_str();
  c->add_flag("--no-loop-closure", o->no_loop_closure, "Pure VIO: no loop closures, no pose graph");
  add_fidelity_option(*c, o->fidelity);
  c->add_flag("--progress", o->progress,
              "Show a progress bar on stderr even when it is not a terminal");
  c->callback([o] { run_simulate(*o); });
}

}  // namespace fpx::cli
