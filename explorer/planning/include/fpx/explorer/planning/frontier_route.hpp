#pragma once
// The global step of the exploration planners (AEP's global planner, in the
// classic frontier form of Yamauchi 1997): when nothing near the agent is
// worth a move, search the agent's own map for the nearest reachable view
// that still sees unknown space, and return a path to it.
//
// The search runs on a horizontal slice of the voxel map at the agent's
// height: a cell is passable when it and the cells 0.3 m above and below are
// known free and no blocked cell lies within the clearance. Breadth-first
// from the agent, frontier cells (passable, an unknown cell just beyond the
// clearance) are scored in path order with the view gain; the first that
// passes the gain threshold is the goal. The path is shortened by line of sight on the
// passable cells into legs of at most `leg_m`.

#include <functional>
#include <vector>

#include "fpx/explorer/mapping/obstacle_memory.hpp"
#include "fpx/explorer/mapping/view_gain.hpp"
#include "fpx/explorer/mapping/voxel_map.hpp"
#include "fpx/explorer/sim/kinematics.hpp"

namespace fpx::explorer {

struct FrontierRouteConfig {
  double clearance_m = 0.4;       ///< passable cells keep this from blocked ones [m]
  double search_radius_m = 60.0;  ///< the slice spans this around the agent [m]
  double min_gain_m3 = 0.005;     ///< a goal must see at least this much unknown [m^3]
  int max_candidates = 40;        ///< view gains evaluated per search [-]
  double candidate_spacing_m =
      1.0;             ///< scored frontier cells are this far apart along the search [m]
  double leg_m = 1.5;  ///< longest straight leg of the returned path [m]
};

struct FrontierRoute {
  std::vector<Waypoint> waypoints;  ///< agent frame, the goal (with its view yaw) last; empty: none
  std::size_t cells_searched = 0;   ///< [-]
  std::size_t gains_evaluated = 0;  ///< [-]
  /// The agent stands off the passable cells (within the clearance of
  /// something in its map): the first waypoint is the nearest passable cell,
  /// at most 1 m away, a step out of the corner before the route proper.
  bool starts_with_escape = false;
};

/// Whether a straight leg a -> b may be flown (the planner's segment check).
using LegCheck = std::function<bool(const Eigen::Vector3d&, const Eigen::Vector3d&)>;

/// `obstacles` (may be null): the agent's recent surface points block the
/// slice cells they lie in (within the clearance of the slice height), so the
/// route agrees with the obstacle check every leg must pass before it is flown.
/// `leg_check` (may be empty): the shortening only merges cells into a leg
/// that passes it, so each leg passes the check it will meet when it is flown
/// (the slice is a coarser picture of the same map). A single cell step that
/// fails it is kept: the cells are passable.
FrontierRoute route_to_frontier(const VoxelMap& map, const ViewGainEvaluator& gain,
                                const Waypoint& agent, const FrontierRouteConfig& config,
                                const ObstacleMemory* obstacles = nullptr,
                                const LegCheck& leg_check = {});

}  // namespace fpx::explorer
