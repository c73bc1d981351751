#pragma once
// One exploration run: a planner drives the simulation core for a simulated
// duration through the move executor. The planner sees the agent's estimate
// and map only (and, for the labelled oracle presets, the true pose through
// ReferencePose).

#include <functional>
#include <string>
#include <vector>

#include "fpx/explorer/planning/exploration_planner.hpp"
#include "fpx/explorer/planning/floorplan_reference.hpp"
#include "fpx/explorer/planning/move_executor.hpp"
#include "fpx/explorer/planning/planner.hpp"
#include "fpx/explorer/planning/planner_preset.hpp"
#include "fpx/explorer/sim/simulation.hpp"

namespace fpx::explorer {

struct ExploreConfig {
  SimulationConfig simulation;
  PlannerConfig planner;
  double duration_s = 1800.0;    ///< simulated [s]
  double observed_cell_m = 0.1;  ///< observed-area grid [m]
  MoveExecutorConfig executor;   ///< how the planner's moves are flown
};

/// Wall-clock time the planner took (the only figures of a run that depend
/// on the machine; no run output but summary.json's wall time records them).
struct PlannerTiming {
  std::size_t decisions = 0;  ///< next() calls [-]
  double next_wall_s = 0.0;   ///< wall time in next() [s]
  double think_wall_s = 0.0;  ///< wall time in think() [s]
};

struct ExploreResult {
  SimulationResult simulation;
  PlannerStats planner;
  PlannerTiming timing;
  ExecutorStats executor;  ///< why the flights came to rest
  /// Per simulated second: fraction of the plan's free area observed [-].
  std::vector<double> observed_fraction;
  /// Per simulated second: fraction of the plan's wall length observed [-].
  std::vector<double> observed_wall_fraction;
  /// Floor-plan reference (dafp, dafp-tsp): its pose at every depth image
  /// (x, y, yaw corrected; z, roll, pitch of the estimate), and the true and
  /// estimated poses of the same instants (evaluation only).
  geometry::Trajectory floorplan_estimate, floorplan_truth, floorplan_odometry;
  FloorPlanReferenceStats floorplan_stats;
};

/// (simulated seconds, observed fraction): once per simulated second, for a
/// progress display; the fraction is the newest sample taken so far (the
/// result's curve has the exact one of every second).
using ExploreProgress = std::function<void(double, double)>;

/// A run of the built-in planner `config.planner`.
ExploreResult explore(const World& world, const ExploreConfig& config, std::uint64_t seed,
                      const ExploreProgress& progress = {});
/// A run of a planner of the caller's (config.planner is not used): it sees
/// the agent through AgentView only. The result's planner stats are its own.
ExploreResult explore(const World& world, const ExploreConfig& config, std::uint64_t seed,
                      ExplorationPlanner& planner, const ExploreProgress& progress = {});

}  // namespace fpx::explorer
