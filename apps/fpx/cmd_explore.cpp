// fpx explore --env ENV --planner NAME|preset.yaml --duration 30m -o DIR: one
// exploration run with the run logs, the coverage curve and the planner's
// statistics.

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
#include "fpx/evaluation/planar_error.hpp"
#include "fpx/evaluation/sweep_grid.hpp"
#include "fpx/evaluation/trajectory_io.hpp"
#include "fpx/explorer/explore.hpp"
#include "fpx/explorer/run_log.hpp"
#include "fpx/geometry/atomic_write.hpp"
#include "fpx/geometry/input_error.hpp"
#include "fpx/geometry/polygon.hpp"
#include "import_options.hpp"
#include "localization_json.hpp"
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
  std::string fidelity = explorer::to_string(explorer::default_profile());
};

void run_explore(const ExploreOptions& o) {
  const double duration_s = evaluation::parse_duration_s(o.duration, "--duration");
  explorer::ExploreConfig config;
  config.planner = explorer::load_planner_preset(o.planner);
  config.duration_s = duration_s;
  config.simulation.follow = explorer::FollowMode::kEstimate;  // the agent flies on its estimate
  if (o.floorplan_aided_slam) {
    if (config.planner.reference != explorer::ReferenceKind::kFloorPlan ||
        config.planner.cost == explorer::CostKind::kTime)
      throw geometry::InputError(
          o.planner, "--floorplan-aided-slam needs a floor-plan planner (dafp, dafp-tsp)");
    config.simulation.odometry.floorplan_fix.enabled = true;
  }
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

  const std::filesystem::path dir(o.output);
  explorer::write_run_logs(o.output, result.simulation);
  std::string csv = "t_s,free_area_fraction,wall_length_fraction\n";
  for (std::size_t k = 0; k < result.observed_fraction.size(); ++k) {
    char line[80];
    std::snprintf(line, sizeof line, "%zu,%.6f,%.6f\n", k, result.observed_fraction[k],
                  result.observed_wall_fraction[k]);
    csv += line;
  }
  geometry::write_file_atomically((dir / "coverage.csv").string(), csv);
  const auto& p = result.planner;
  nlohmann::ordered_json tree{{"planner", config.planner.name},
                              {"expansions", p.expansions},
                              {"nodes_added", p.nodes_added},
                              {"rewirings", p.rewirings},
                              {"gain_evaluations", p.gain_evaluations},
                              {"voxels_traced", p.voxels_traced},
                              {"segments", p.segments},
                              {"backtracks", p.backtracks},
                              {"global_searches", p.global_searches},
                              {"global_routes", p.global_routes}};
  geometry::write_file_atomically((dir / "planner.json").string(), tree.dump(2) + "\n");

  const auto& sim = result.simulation;
  const auto ate =
      evaluation::compute_ate(sim.ground_truth, sim.estimate, {evaluation::Alignment::none});
  std::size_t closures = 0;
  for (const auto& e : sim.odometry_events)
    closures += e.kind == explorer::OdometryEvent::Kind::kLoopClosure;
  const double coverage = result.observed_fraction.empty() ? 0.0 : result.observed_fraction.back();
  nlohmann::ordered_json j;
  j["format"] = "fpx-exploration";
  j["version"] = 1;
  j["environment"] = env_name;
  j["planner"] = config.planner.name;
  j["oracle"] =
      config.planner.cost != explorer::CostKind::kTime &&
      config.planner.reference == explorer::ReferenceKind::kTruePose;  // reads the true pose
  j["seed"] = o.seed;
  j["world_seed"] = o.world_seed;
  j["simulated_s"] = sim.stats.duration_s;
  j["distance_m"] = sim.stats.distance_m;
  j["free_area_fraction"] = coverage;
  j["free_area_m2"] = geometry::area(world.plan().free);
  j["wall_length_fraction"] =
      result.observed_wall_fraction.empty() ? 0.0 : result.observed_wall_fraction.back();
  j["keyframes"] = sim.keyframes.size();
  j["loop_closures"] = closures;
  j.update(loop_closure_json(sim.loop_closures));
  j["diverged"] = sim.diverged;
  j["divergence_detected"] = sim.divergence_detected;
  j["collisions"] = sim.collisions.size();
  j["ate_online"] = {{"rmse_m", ate.translation.rmse}, {"max_m", ate.translation.max}};
  if (!result.floorplan_truth.empty()) {
    // The floor-plan reference against the truth, next to the odometry it corrects.
    const auto fp = evaluation::planar_error(result.floorplan_truth, result.floorplan_estimate);
    const auto od = evaluation::planar_error(result.floorplan_truth, result.floorplan_odometry);
    const auto& st = result.floorplan_stats;
    j["localization"] = {
        {"samples", result.floorplan_truth.size()}, {"aided_slam", o.floorplan_aided_slam},
        {"slam_fixes", sim.floorplan_fixes},        {"updates", localization_updates_json(st)},
        {"floorplan", planar_error_json(fp)},       {"odometry", planar_error_json(od)}};
    evaluation::write_tum((dir / "floorplan.tum").string(), result.floorplan_estimate);
  }
  j["fidelity"] = explorer::fidelity_json(fidelity);
  j["wall_time_s"] = wall_s;
  j["real_time_factor"] = wall_s > 0.0 ? sim.stats.duration_s / wall_s : 0.0;
  geometry::write_file_atomically((dir / "summary.json").string(), j.dump(2) + "\n");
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
      "Run one exploration: a planner (rcp, aep, rh-nbvp, frontier, dap, dap-tsp, dafp, dafp-tsp; "
      "or a preset YAML) "
      "explores the environment on the agent's drifting estimate and its own OctoMap for a "
      "simulated duration. Writes the simulation's run logs, coverage.csv (t_s, "
      "free_area_fraction, wall_length_fraction per simulated second), planner.json and "
      "summary.json into DIR.");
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
  c->callback([o] { run_explore(*o); });
}

}  // namespace fpx::cli
