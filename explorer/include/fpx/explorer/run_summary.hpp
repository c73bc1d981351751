#pragma once
// The run outputs of fpx simulate and fpx explore (and of the Python module's
// simulate() and explore() with an out_dir), written by one library:
//   simulate: the run logs (run_log.hpp), then summary.json ("fpx-simulation")
//   explore:  the run logs, coverage.csv, planner.json, floorplan.tum (floor-
//             plan planners), then summary.json ("fpx-exploration")
// summary.json is written last, atomically: its presence marks a finished run.
// run_summary_record.hpp reads these summaries back.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "fpx/evaluation/metrics/planar_error.hpp"
#include "fpx/explorer/explore.hpp"
#include "fpx/explorer/planning/floorplan_reference.hpp"
#include "fpx/explorer/run_summary_record.hpp"
#include "fpx/explorer/sim/fidelity.hpp"
#include "fpx/explorer/sim/loop_closure.hpp"
#include "fpx/explorer/sim/simulation.hpp"

namespace fpx::explorer {

/// What every run summary records beside the result.
struct RunIdentity {
  std::string environment;  ///< the environment's name
  std::uint64_t seed = 1;
  std::uint64_t world_seed = 0;
  FidelityConfig fidelity;
  double wall_time_s = 0.0;  ///< [s]
};

struct SimulationRunInfo {
  RunIdentity run;
  std::string trajectory;  ///< the flown path's file
  FollowMode follow = FollowMode::kTruth;
  std::size_t landmarks = 0;  ///< the world's landmarks [-]
};

struct ExplorationRunInfo {
  RunIdentity run;
  std::string planner;        ///< preset name, or the caller's planner's name
  bool oracle = false;        ///< the planner read the true pose
  bool aided_slam = false;    ///< floor-plan fixes entered the pose graph
  double free_area_m2 = 0.0;  ///< the plan's reachable free area [m^2]
};

/// Loop closures the run's SLAM accepted [-].
std::size_t loop_closure_count(const SimulationResult& result);
/// Whether `planner` reads the true pose (dap, dap-tsp).
bool is_oracle(const PlannerConfig& planner);

std::string format_simulation_summary(const SimulationRunInfo& info, const SimulationResult& result,
                                      double dt);
std::string format_exploration_summary(const ExplorationRunInfo& info, const ExploreResult& result);
/// coverage.csv: t_s, free_area_fraction, wall_length_fraction per simulated second.
std::string format_coverage_csv(const ExploreResult& result);
/// planner.json: the planner's counts and, under "executor", why the flights came to rest.
std::string format_planner_json(const std::string& planner, const PlannerStats& stats,
                                const ExecutorStats& executor);

/// Writes the run logs and summary.json into `dir` (created if missing).
void write_simulation_outputs(const std::string& dir, const SimulationRunInfo& info,
                              const SimulationResult& result, double dt);
/// Writes the run logs, coverage.csv, planner.json, floorplan.tum (when the
/// result has a floor-plan reference) and summary.json into `dir`.
void write_exploration_outputs(const std::string& dir, const ExplorationRunInfo& info,
                               const ExploreResult& result);

/// The JSON pieces shared with fpx localize's localization.json.
nlohmann::ordered_json planar_error_json(const evaluation::PlanarError& e);
nlohmann::ordered_json localization_updates_json(const FloorPlanReferenceStats& stats);
nlohmann::ordered_json loop_closure_json(const LoopClosureStats& stats);
/// planner.json's "executor" object, also the Python result's.
nlohmann::ordered_json executor_json(const ExecutorStats& stats);

}  // namespace fpx::explorer
