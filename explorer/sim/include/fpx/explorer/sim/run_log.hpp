#pragma once
// Run logs of a simulation (formats in explorer/README.md):
//   gt.tum, est.tum   TUM trajectories (t tx ty tz qx qy qz qw), true and online estimate
//   keyframes.json    the keyframe map: poses and landmark measurements (truth labelled)
//   queries.json      (fpx queries) the re-localization query set, the same keyframe records
//   events.jsonl      loop closures, divergence, collisions, one JSON object per line
//   tracking.csv      t, landmarks tracked, |position error| (evaluation) at the log stamps
//   map.bt            the agent's OctoMap (octomap's binary format)
// Every file is written atomically; the caller writes summary.json last.

#include <string>
#include <vector>

#include "fpx/explorer/sim/queries.hpp"
#include "fpx/explorer/sim/simulation.hpp"

namespace fpx::explorer {

std::string format_keyframes_json(const std::vector<Keyframe>& keyframes);
/// queries.json (format "fpx-queries"): environment, seeds, the config, and
/// every query with the keyframe records of keyframes.json.
std::string format_queries_json(const std::vector<QueryTrajectory>& queries,
                                const std::string& environment, std::uint64_t world_seed,
                                std::uint64_t seed, const QueryConfig& config);
std::string format_events_jsonl(const std::vector<OdometryEvent>& odometry,
                                const std::vector<CollisionEvent>& collisions);

/// Writes gt.tum, est.tum, keyframes.json, events.jsonl, tracking.csv and map.bt into `dir`
/// (created if missing).
void write_run_logs(const std::string& dir, const SimulationResult& result);

}  // namespace fpx::explorer
