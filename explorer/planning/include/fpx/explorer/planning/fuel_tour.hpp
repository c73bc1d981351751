#pragma once
// FUEL's hierarchical planning (Zhou et al. 2021, Sec. V): the global tour
// through one viewpoint per frontier cluster, an open path from the agent
// solved as a TSP (coverage::solve_tsp_path), and the local refinement of the
// viewpoints of its first clusters (a layered graph searched for the
// cheapest combination). Costs are the time of a move as fpx's executor
// flies it (move_time): FUEL's lower bound max(L / v_max, |dyaw| / yaw_rate_max)
// for a MAV that may yaw freely in flight, plus the turns in place before and
// after a long move whose camera must stay within a cone around the move.

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "fpx/explorer/sim/kinematics.hpp"

namespace fpx::explorer {

/// The MAV's limits as the executor flies it (MoveExecutor).
struct MoveTimeLimits {
  double v_max_mps = 1.0;            ///< top speed [m/s], > 0
  double yaw_rate_max_radps = 1.57;  ///< top yaw rate [rad/s], > 0
  /// How far off a long move the camera may point while flying it (the
  /// executor's look-ahead cone); pi: anywhere, FUEL's free yaw [rad], in [0, pi].
  double flight_cone_rad = 0.52;
  /// Moves this short are flown without facing them, yawing on the way [m], >= 0.
  double unfaced_max_m = 0.5;
};

/// Throws std::invalid_argument naming the first field out of range.
void validate(const MoveTimeLimits& limits);

/// The time of a move of `length_m` from a to b [s]. A move of at most
/// unfaced_max_m, or any move with a cone of pi, takes FUEL's lower bound
///   t = max(L / v_max, |wrap(yaw_b - yaw_a)| / yaw_rate_max);
/// a longer one turns in place until its heading h (a to b) is within the
/// cone c, flies yawing from y1 to y2, then turns in place to yaw_b:
///   t = (|wrap(yaw_a - h)| - c)+ / w + max(L / v_max, |y2 - y1| / w) + (|wrap(yaw_b - h)| - c)+ / w,
///   y_i = h + clamp(wrap(yaw_i - h), -c, c)  (|y2 - y1| the short way round).
double move_time(const Waypoint& a, const Waypoint& b, double length_m,
                 const MoveTimeLimits& limits);

/// The global tour: `from_agent[i]` the cost from the agent to node i,
/// `between(i, j)` the symmetric cost between nodes (both finite). Returns
/// every node once, in tour order (the agent not included).
std::vector<std::size_t> solve_global_tour(
    const std::vector<double>& from_agent,
    const std::function<double(std::size_t, std::size_t)>& between, int tsp_iterations);

/// The cost of a move between two poses [s] (infinity: no path).
using PoseCost = std::function<double(const Waypoint&, const Waypoint&)>;

/// The local refinement: `layers[k]` the candidate viewpoints of the tour's
/// k-th cluster (each non-empty), `then` the viewpoint the tour goes on to
/// (if any). The cheapest agent -> layer 0 -> ... -> last layer (-> then)
/// chain by Dijkstra on the layered graph; returns the chosen index per layer.
std::vector<std::size_t> refine_viewpoints(const Waypoint& agent,
                                           const std::vector<std::vector<Waypoint>>& layers,
                                           const std::optional<Waypoint>& then,
                                           const PoseCost& cost);

}  // namespace fpx::explorer
