#pragma once
// The query set of the re-localization metric (evaluation/relocalization.hpp): short
// trajectories (about 7 s, 2.5 m) flown through the building from varied
// start points, heights and headings, each with its own drifting odometry and
// noisy landmark measurements at its keyframes. One seeded set per
// environment is shared by every planner's run. Simulator side: the truth of
// each keyframe is stored for the evaluator only.

#include <cstdint>
#include <functional>
#include <numbers>
#include <vector>

#include "fpx/explorer/sim/keyframes.hpp"
#include "fpx/explorer/sim/simulation.hpp"
#include "fpx/explorer/sim/world.hpp"

namespace fpx::explorer {

struct QueryConfig {
  std::size_t count = 258;    ///< queries in the set [-]
  double length_m = 2.5;      ///< straight-line length of each query [m]
  double duration_s = 7.0;    ///< nominal flight time (sets the speed) [s]
  double clearance_m = 0.5;   ///< least distance of the path from any wall [m]
  double min_height_m = 0.8;  ///< lowest flight height (clipped to the flight bounds) [m]
  double max_height_m = 2.2;  ///< highest flight height (clipped to the flight bounds) [m]
  double max_climb_m = 0.5;   ///< largest height change along a query [m]
  /// The camera looks along the motion within this angle (a MAV or headset
  /// mostly looks where it goes, but not always) [rad].
  double max_heading_offset_rad = 60.0 * std::numbers::pi / 180.0;
  double max_turn_rad = 30.0 * std::numbers::pi / 180.0;  ///< yaw change along a query [rad]
  double keyframe_spacing_m = 0.25;                       ///< keyframe every ... [m]
  double keyframe_rotation_rad = 10.0 * std::numbers::pi / 180.0;  ///< ... or this rotation [rad]
  std::size_t max_attempts = 10000;  ///< draws per query before giving up [-]
  /// The sensors and drift the queries are flown with (apply_fidelity); the
  /// fields above set its speed, keyframe spacing and duration.
  SimulationConfig simulation;
};

/// A query: its keyframes with the query's own odometry pose T_Q_B (frame Q:
/// gravity-aligned, at the first keyframe's position and yaw), measurements,
/// and the truth (evaluation only).
struct QueryTrajectory {
  std::uint32_t id = 0;
  /// Keyframes with T_O_B = T_Q_B (odometry relative to the first keyframe);
  /// T_W_B is unused (equal to T_O_B); truth.T_W_B is the true pose.
  std::vector<Keyframe> keyframes;
};

/// (queries done, queries in all).
using QueryProgress = std::function<void(std::size_t, std::size_t)>;

/// Draws `config.count` collision-free queries in `world` from `seed` (query
/// i uses its own generator derived from (seed, i), so a set of n queries is
/// a prefix of a set of n + 1). Throws std::runtime_error when no valid
/// query can be drawn (a plan without room for the path and clearance).
std::vector<QueryTrajectory> generate_queries(const World& world, const QueryConfig& config,
                                              std::uint64_t seed,
                                              const QueryProgress& progress = {});

}  // namespace fpx::explorer
