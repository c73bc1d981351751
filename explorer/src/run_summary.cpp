#include "fpx/explorer/run_summary.hpp"

#include <sys/resource.h>

#include <cstdio>
#include <filesystem>

#include "fpx/evaluation/metrics/ate.hpp"
#include "fpx/explorer/sim/run_log.hpp"
#include "fpx/geometry/atomic_write.hpp"
#include "fpx/geometry/trajectory_io.hpp"

namespace fpx::explorer {

namespace {

double peak_rss_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

// The online estimate shares the world frame with ground truth (it starts at
// the true pose): ATE without alignment.
evaluation::AteResult online_ate(const SimulationResult& result) {
  return evaluation::compute_ate(result.ground_truth, result.estimate,
                                 {evaluation::Alignment::none});
}

void put_identity(nlohmann::ordered_json& j, const char* format, const RunIdentity& run) {
  j["format"] = format;
  j["version"] = 1;
  j["environment"] = run.environment;
}

void put_timing(nlohmann::ordered_json& j, const RunIdentity& run, double simulated_s) {
  j["fidelity"] = fidelity_json(run.fidelity);
  j["wall_time_s"] = run.wall_time_s;
  j["real_time_factor"] = run.wall_time_s > 0.0 ? simulated_s / run.wall_time_s : 0.0;
}

}  // namespace

std::size_t loop_closure_count(const SimulationResult& result) {
  std::size_t n = 0;
  for (const auto& e : result.odometry_events) n += e.kind == OdometryEvent::Kind::kLoopClosure;
  return n;
}

bool is_oracle(const PlannerConfig& planner) {
  return reads_reference(planner) && planner.cost.reference == ReferenceKind::kTruePose;
}

nlohmann::ordered_json planar_error_json(const evaluation::PlanarError& e) {
  return {{"translation",
           {{"rmse_m", e.translation.rmse},
            {"mean_m", e.translation.mean},
            {"median_m", e.translation.median},
            {"max_m", e.translation.max}}},
          {"yaw",
           {{"rmse_deg", e.yaw_deg.rmse},
            {"mean_deg", e.yaw_deg.mean},
            {"median_deg", e.yaw_deg.median},
            {"max_deg", e.yaw_deg.max}}}};
}

nlohmann::ordered_json localization_updates_json(const FloorPlanReferenceStats& st) {
  nlohmann::ordered_json updates{{"attempts", st.attempts}};
  for (std::size_t k = 0; k < st.by_status.size(); ++k)
    updates[floorplan::to_string(static_cast<floorplan::LocalizationStatus>(k))] = st.by_status[k];
  updates["recoveries"] = st.recoveries;
  return updates;
}

nlohmann::ordered_json loop_closure_json(const LoopClosureStats& s) {
  return {{"loop_closure_candidates", s.candidates},
          {"loop_closures_accepted", s.accepted},
          {"loop_closures_rejected", s.rejected},
          {"loop_closures_rejected_by_gate", s.rejected_gate},
          {"false_loop_closures_accepted", s.false_accepted}};
}

std::string format_simulation_summary(const SimulationRunInfo& info, const SimulationResult& result,
                                      double dt) {
  const auto ate = online_ate(result);
  double diverged_at = -1.0;
  for (const auto& e : result.odometry_events)
    if (e.kind == OdometryEvent::Kind::kDivergence && diverged_at < 0.0) diverged_at = e.time;
  const VoxelCounts voxels = result.map->counts();
  const auto& s = result.stats;
  nlohmann::ordered_json j;
  put_identity(j, "fpx-simulation", info.run);
  j["trajectory"] = info.trajectory;
  j["seed"] = info.run.seed;
  j["world_seed"] = info.run.world_seed;
  j["follow"] = info.follow == FollowMode::kTruth ? "truth" : "estimate";
  j["simulated_s"] = s.duration_s;
  j["ticks"] = s.ticks;
  j["distance_m"] = s.distance_m;
  j["waypoints"] = s.waypoints;
  j["waypoints_flown"] = s.waypoints_flown;
  j["timed_out"] = s.timed_out;
  j["keyframes"] = result.keyframes.size();
  j["loop_closures"] = loop_closure_count(result);
  j.update(loop_closure_json(result.loop_closures));
  j["diverged"] = result.diverged;
  j["divergence_detected"] = result.divergence_detected;
  if (result.diverged) j["diverged_at_s"] = diverged_at;
  j["collisions"] = result.collisions.size();
  j["collision_s"] = static_cast<double>(s.collision_ticks) * dt;
  j["mean_tracked_landmarks"] = s.mean_tracked;
  j["landmarks"] = info.landmarks;
  j["ate_online"] = {{"rmse_m", ate.translation.rmse},
                     {"mean_m", ate.translation.mean},
                     {"max_m", ate.translation.max},
                     {"rotation_rmse_deg", ate.rotation_deg.rmse}};
  j["final_error_m"] =
      (result.ground_truth.poses.back().translation - result.estimate.poses.back().translation)
          .norm();
  j["map"] = {{"resolution_m", result.map->config().resolution_m},
              {"scans", s.scans},
              {"rays", s.rays},
              {"rebuilds", s.map_rebuilds},
              {"occupied_voxels", voxels.occupied},
              {"free_voxels", voxels.free},
              {"memory_mb", static_cast<double>(result.map->memory_bytes()) / 1e6}};
  put_timing(j, info.run, s.duration_s);
  j["peak_rss_mb"] = peak_rss_mb();
  return j.dump(2) + "\n";
}

std::string format_exploration_summary(const ExplorationRunInfo& info,
                                       const ExploreResult& result) {
  const auto& sim = result.simulation;
  const auto ate = online_ate(sim);
  nlohmann::ordered_json j;
  put_identity(j, "fpx-exploration", info.run);
  j["planner"] = info.planner;
  j["oracle"] = info.oracle;
  j["seed"] = info.run.seed;
  j["world_seed"] = info.run.world_seed;
  j["simulated_s"] = sim.stats.duration_s;
  j["distance_m"] = sim.stats.distance_m;
  j["free_area_fraction"] =
      result.observed_fraction.empty() ? 0.0 : result.observed_fraction.back();
  j["free_area_m2"] = info.free_area_m2;
  j["wall_length_fraction"] =
      result.observed_wall_fraction.empty() ? 0.0 : result.observed_wall_fraction.back();
  j["keyframes"] = sim.keyframes.size();
  j["loop_closures"] = loop_closure_count(sim);
  j.update(loop_closure_json(sim.loop_closures));
  j["map_rebuilds"] = sim.stats.map_rebuilds;
  j["diverged"] = sim.diverged;
  j["divergence_detected"] = sim.divergence_detected;
  j["collisions"] = sim.collisions.size();
  j["ate_online"] = {{"rmse_m", ate.translation.rmse}, {"max_m", ate.translation.max}};
  if (!result.floorplan_truth.empty()) {
    // The floor-plan reference against the truth, next to the odometry it corrects.
    const auto fp = evaluation::planar_error(result.floorplan_truth, result.floorplan_estimate);
    const auto od = evaluation::planar_error(result.floorplan_truth, result.floorplan_odometry);
    j["localization"] = {{"samples", result.floorplan_truth.size()},
                         {"aided_slam", info.aided_slam},
                         {"slam_fixes", sim.floorplan_fixes},
                         {"updates", localization_updates_json(result.floorplan_stats)},
                         {"floorplan", planar_error_json(fp)},
                         {"odometry", planar_error_json(od)}};
  }
  put_timing(j, info.run, sim.stats.duration_s);
  return j.dump(2) + "\n";
}

std::string format_coverage_csv(const ExploreResult& result) {
  std::string csv = "t_s,free_area_fraction,wall_length_fraction\n";
  for (std::size_t k = 0; k < result.observed_fraction.size(); ++k) {
    char line[80];
    std::snprintf(line, sizeof line, "%zu,%.6f,%.6f\n", k, result.observed_fraction[k],
                  result.observed_wall_fraction[k]);
    csv += line;
  }
  return csv;
}

nlohmann::ordered_json executor_json(const ExecutorStats& e) {
  return {{"rest_to_rest_moves", e.rest_to_rest_moves},
          {"moves_in_place", e.moves_in_place},
          {"refused_after_turn", e.refused_after_turn},
          {"paths_ended", e.paths_ended},
          {"paths_ended_before_planned_move", e.paths_ended_before_planned_move},
          {"tracking_brakes", e.tracking_brakes},
          {"blocked_brakes", e.blocked_brakes},
          {"path_extensions", e.path_extensions}};
}

std::string format_planner_json(const std::string& planner, const PlannerStats& p,
                                const ExecutorStats& executor) {
  const nlohmann::ordered_json j{{"planner", planner},
                                 {"expansions", p.expansions},
                                 {"nodes_added", p.nodes_added},
                                 {"rewirings", p.rewirings},
                                 {"gain_evaluations", p.gain_evaluations},
                                 {"voxels_traced", p.voxels_traced},
                                 {"segments", p.segments},
                                 {"backtracks", p.backtracks},
                                 {"global_searches", p.global_searches},
                                 {"global_routes", p.global_routes},
                                 {"revisit_moves", p.revisit_moves},
                                 {"revisit_closures", p.revisit_closures},
                                 {"executor", executor_json(executor)}};
  return j.dump(2) + "\n";
}

void write_simulation_outputs(const std::string& dir, const SimulationRunInfo& info,
                              const SimulationResult& result, double dt) {
  write_run_logs(dir, result);
  geometry::write_file_atomically((std::filesystem::path(dir) / "summary.json").string(),
                                  format_simulation_summary(info, result, dt));
}

void write_exploration_outputs(const std::string& dir, const ExplorationRunInfo& info,
                               const ExploreResult& result) {
  const std::filesystem::path d(dir);
  write_run_logs(dir, result.simulation);
  geometry::write_file_atomically((d / "coverage.csv").string(), format_coverage_csv(result));
  geometry::write_file_atomically(
      (d / "planner.json").string(),
      format_planner_json(info.planner, result.planner, result.executor));
  if (!result.floorplan_truth.empty())
    geometry::write_tum((d / "floorplan.tum").string(), result.floorplan_estimate);
  geometry::write_file_atomically((d / "summary.json").string(),
                                  format_exploration_summary(info, result));
}

}  // namespace fpx::explorer
