// fpx simulate --env ENV --trajectory PATH -o DIR: fly a given path through a
// simulated world and write the run logs plus summary.json.

#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "commands.hpp"
#include "fidelity_option.hpp"
#include "fpx/evaluation/ate.hpp"
#include "fpx/explorer/flight_plan.hpp"
#include "fpx/explorer/run_log.hpp"
#include "fpx/explorer/simulation.hpp"
#include "fpx/geometry/atomic_write.hpp"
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

double peak_rss_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

nlohmann::ordered_json error_stats(const evaluation::AteResult& ate) {
  return {{"rmse_m", ate.translation.rmse},
          {"mean_m", ate.translation.mean},
          {"max_m", ate.translation.max},
          {"rotation_rmse_deg", ate.rotation_deg.rmse}};
}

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

  explorer::write_run_logs(o.output, result);

  // The online estimate shares the world frame with ground truth (it starts
  // at the true pose): ATE without alignment, and with SE(3) for reference.
  const auto ate =
      evaluation::compute_ate(result.ground_truth, result.estimate, {evaluation::Alignment::none});
  std::size_t closures = 0;
  double diverged_at = -1.0;
  for (const auto& e : result.odometry_events) {
    if (e.kind == explorer::OdometryEvent::Kind::kLoopClosure) ++closures;
    if (e.kind == explorer::OdometryEvent::Kind::kDivergence && diverged_at < 0.0)
      diverged_at = e.time;
  }
  const explorer::VoxelCounts voxels = result.map->counts();
  const auto& s = result.stats;
  nlohmann::ordered_json j;
  j["format"] = "fpx-simulation";
  j["version"] = 1;
  j["environment"] = env_name;
  j["trajectory"] = o.trajectory;
  j["seed"] = o.seed;
  j["world_seed"] = o.world_seed;
  j["follow"] = o.follow;
  j["simulated_s"] = s.duration_s;
  j["ticks"] = s.ticks;
  j["distance_m"] = s.distance_m;
  j["waypoints"] = s.waypoints;
  j["waypoints_flown"] = s.waypoints_flown;
  j["timed_out"] = s.timed_out;
  j["keyframes"] = result.keyframes.size();
  j["loop_closures"] = closures;
  j.update(loop_closure_json(result.loop_closures));
  j["diverged"] = result.diverged;
  j["divergence_detected"] = result.divergence_detected;
  if (result.diverged) j["diverged_at_s"] = diverged_at;
  j["collisions"] = result.collisions.size();
  j["collision_s"] = static_cast<double>(s.collision_ticks) * config.dt;
  j["mean_tracked_landmarks"] = s.mean_tracked;
  j["landmarks"] = world.landmarks().landmarks().size();
  j["ate_online"] = error_stats(ate);
  j["final_error_m"] =
      (result.ground_truth.poses.back().translation - result.estimate.poses.back().translation)
          .norm();
  j["map"] = {{"resolution_m", o.map_resolution_m},
              {"scans", s.scans},
              {"rays", s.rays},
              {"occupied_voxels", voxels.occupied},
              {"free_voxels", voxels.free},
              {"memory_mb", static_cast<double>(result.map->memory_bytes()) / 1e6}};
  j["fidelity"] = explorer::fidelity_json(fidelity);
  j["wall_time_s"] = wall_s;
  j["real_time_factor"] = wall_s > 0.0 ? s.duration_s / wall_s : 0.0;
  j["peak_rss_mb"] = peak_rss_mb();
  geometry::write_file_atomically((std::filesystem::path(o.output) / "summary.json").string(),
                                  j.dump(2) + "\n");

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
