#pragma once
// FUEL's hierarchical planning (Zhou et al. 2021, Sec. V): the global tour
// through one viewpoint per frontier cluster, an open path from the agent
// solved as a TSP (coverage::solve_tsp_path), and the local refinement of the
// viewpoints of its first clusters (a layered graph searched for the
// cheapest combination). Costs are FUEL's lower bound of a move's time,
//   t(a, b) = max(L(a, b) / v_max, |wrap(yaw_b - yaw_a)| / yaw_rate_max),
// with L the path length in the agent's map.

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "fpx/explorer/sim/kinematics.hpp"

namespace fpx::explorer {

/// FUEL's time lower bound of a move of `length_m` [m] from yaw_a to yaw_b [rad] [s].
double time_lower_bound(double length_m, double yaw_a, double yaw_b, double v_max_mps,
                        double yaw_rate_max_radps);

/// FUEL's cost of the first move, from the agent (Zhou et al. 2021, eq. 4):
///   t(0, k) = max(L / v_max + w_c acos(v0^ . (p_k - p0)^), |wrap(yaw_k - yaw_0)| / yaw_rate_max),
/// `direction` v0^ the unit direction the agent flies in (zero at rest: no
/// term), `weight_s_per_rad` w_c [s/rad].
double time_from_agent(double length_m, const Waypoint& agent, const Waypoint& to,
                       const Eigen::Vector3d& direction, double weight_s_per_rad, double v_max_mps,
                       double yaw_rate_max_radps);

/// The global tour: `from_agent[i]` the cost from the agent to node i,
/// `between(i, j)` the symmetric cost between nodes (both finite). Returns
/// every node once, in tour order (the agent not included).
std::vector<std::size_t> solve_global_tour(
    const std::vector<double>& from_agent,
    const std::function<double(std::size_t, std::size_t)>& between, int tsp_iterations);

/// The viewpoints of a cluster the tour and the refinement may use, best
/// first: of `candidates` (best first; `reachable[k]` whether the agent's
/// path grid reaches candidate k) the reachable ones at least
/// `min_distance_m` [m] from `agent`, or every reachable one when all are
/// nearer (FUEL's min_candidate_dist: a tour planned at a viewpoint whose
/// cluster was split does not choose the place the MAV stands at again).
std::vector<std::size_t> usable_viewpoints(const std::vector<Waypoint>& candidates,
                                           const std::vector<bool>& reachable,
                                           const Eigen::Vector3d& agent, double min_distance_m);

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
