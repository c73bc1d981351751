// fpx explore --env ENV --planner NAME|preset.yaml --duration 30m -o DIR: one
// exploration run with the run logs, the coverage curve and the planner's
// statistics.

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "fidelity_option.hpp"
#include "fpx/evaluation/experiments/sweep_grid.hpp"
#include "fpx/evaluation/metrics/ate.hpp"
#include "fpx/explorer/explore.hpp"
#include "fpx/explorer/run_summary.hpp"
#include "fpx/geometry/input_error.hpp"
#include "fpx/geometry/polygon.hpp"
#include "import_options.hpp"
#include "progress_bar.hpp"

namespace fpx::cli {

namespace {

struct ExploreOptions {
  ImportOptions env;
  std::string planner = "rcp";
  std::string duration = "30m";
  std::string output;
  std::uint64_t seed = 1;
  std::uint64_t world_seed = 0;
  bool progress = false;
  bool floorplan_aided_slam = false;
  bool map_reintegration = false;
  std::string fidelity = explorer::to_string(explorer::default_profile());
};

void run_explore(const ExploreOptions& o) {
  const double duration_s = evaluation::parse_duration_s(o.duration, "--duration");
  explorer::ExploreConfig config;
  config.planner = explorer::load_planner_preset(o.planner);
  config.duration_s = duration_s;
  config.simulation.follow = explorer::FollowMode::kEstimate;  // the agent flies on its estimate
  if (o.floorplan_aided_slam) {
    if (config.planner.cost.reference != explorer::ReferenceKind::kFloorPlan ||
        !explorer::reads_reference(config.planner))
      throw geometry::InputError(
          o.planner, "--floorplan-aided-slam needs a floor-plan planner (dafp, dafp-tsp)");
    config.simulation.odometry.floorplan_fix.enabled = true;
  }
  config.simulation.mapping.reintegration.enabled = o.map_reintegration;
  explorer::WorldConfig world_config;
  const explorer::FidelityConfig fidelity =
      apply_fidelity_option(o.fidelity, world_config, config.simulation);
  floorplan::EnvironmentPlan env = o.env.import_environment();
  const std::string env_name = env.environment.name;
  const explorer::World world(std::move(env), world_config, o.world_seed);

  explorer::ExploreProgress progress;
  const auto wall_start = std::chrono::steady_clock::now();
  if (o.progress || ::isatty(STDERR_FILENO)) {
    auto bar = std::make_shared<ProgressBar>("explore");
    progress = [bar, duration_s, wall_start](double t, double fraction) {
      if (std::fmod(t, 10.0) > 1e-6 && t < duration_s) return;
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
      char note[96];
      std::snprintf(note, sizeof note, "s simulated, coverage %.1f %%, %.0fx real time",
                    100.0 * fraction, wall > 0.0 ? t / wall : 0.0);
      (*bar)(static_cast<std::size_t>(t), static_cast<std::size_t>(duration_s), note);
    };
  }
  const explorer::ExploreResult result = explorer::explore(world, config, o.seed, progress);
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  explorer::ExplorationRunInfo info;
  info.run = {env_name, o.seed, o.world_seed, fidelity, wall_s};
  info.planner = config.planner.name;
  info.oracle = explorer::is_oracle(config.planner);
  info.aided_slam = o.floorplan_aided_slam;
  info.free_area_m2 = geometry::area(world.plan().free);
  explorer::write_exploration_outputs(o.output, info, result);

  const auto& sim = result.simulation;
  const auto ate =
      evaluation::compute_ate(sim.ground_truth, sim.estimate, {evaluation::Alignment::none});
  const std::size_t closures = explorer::loop_closure_count(sim);
  const double coverage = result.observed_fraction.empty() ? 0.0 : result.observed_fraction.back();
  std::printf(
      "%s: %.0f s simulated, %.1f m flown, coverage %.1f %%, %zu collisions, %zu loop "
      "closures, ATE %.2f m, %.0fx real time\n",
      config.planner.name.c_str(), sim.stats.duration_s, sim.stats.distance_m, 100.0 * coverage,
      sim.collisions.size(), closures, ate.translation.rmse,
      wall_s > 0.0 ? sim.stats.duration_s / wall_s : 0.0);
}

}  // namespace

void add_explore_command(CLI::App& app) {
  auto o = std::make_shared<ExploreOptions>();
  CLI::App* c = app.add_subcommand(
      "explore",
      "Run one exploration: a planner (rcp, aep, rh-nbvp, frontier, fuel, dap, dap-tsp, dafp, "
      "dafp-tsp, uap, uap-tsp; "
      "or a preset YAML) "
      "explores the environment on the agent's drifting estimate and its own OctoMap for a "
      "simulated duration. Writes the simulation's run logs, coverage.csv (t_s, "
      "free_area_fraction, wall_length_fraction per simulated second), planner.json (the "
      "planner's counts; under \"executor\" why the flights came to rest) and summary.json "
      "into DIR.");
  add_import_options(*c, o->env, "--env");
  c->add_option("--planner", o->planner, "Planner preset name (assets/planners/) or YAML file")
      ->capture_default_str();
  c->add_option("--duration", o->duration, "Simulated duration: 30m, 90s, 1h or seconds")
      ->capture_default_str();
  c->add_option("-o,--output", o->output, "Output directory (created if missing)")->required();
  c->add_option("--seed", o->seed, "Run seed")->capture_default_str();
  c->add_option("--world-seed", o->world_seed,
                "Seed of the world: its landmarks and as-built draws")
      ->capture_default_str();
  add_fidelity_option(*c, o->fidelity);
  c->add_flag("--progress", o->progress,
              "Show the progress bar even when stderr is not a terminal");
  c->add_flag("--floorplan-aided-slam", o->floorplan_aided_slam,
              "dafp, dafp-tsp: accepted floor-plan localizations also enter the SLAM pose graph "
              "as absolute x, y, yaw constraints (one per 5 keyframes), so the map is built on a "
              "plan-corrected estimate");
  c->add_flag("--map-reintegration", o->map_reintegration,
              "Build the OctoMap again from the kept depth images at their corrected poses "
              "once a loop closure (or floor-plan fix) has moved them by more than 0.3 m, at "
              "most every 30 s (voxblox/maplab-style re-integration; costs memory for the images "
              "and time for the rebuilds; fuel's preset keeps them anyway and asks for a "
              "rebuild when it is stuck)");
  c->callback([o] { run_explore(*o); });
}

}  // namespace fpx::cli
