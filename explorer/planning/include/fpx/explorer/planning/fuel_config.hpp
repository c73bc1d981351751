#pragma once
// The configuration of the FUEL planner (Zhou et al. 2021; fuel_planner.hpp):
// the frontier information structure, the viewpoints, the global tour, the
// local refinement and the flight. Preset keys are the field names.

#include "fpx/explorer/mapping/voxel_map.hpp"

namespace fpx::explorer {

/// The sensor model the agent's occupancy map fuses depth with while fuel
/// flies (log-odds updates, clamping and the occupied threshold).
enum class FuelMapFusion {
  kOctoMap,  ///< the agent's map as every other planner has it (OctoMap's defaults)
  /// FUEL's own map (SDFMap; fuel_planner/exploration_manager/launch/
  /// algorithm.xml): p_hit 0.65, p_miss 0.35, clamped to [0.12, 0.90],
  /// occupied above 0.80. A saturated occupied voxel is free again after 2
  /// scans through it (OctoMap's: 9); a new surface is occupied after 3 hits.
  kFuel,
};

/// `voxels` with the fusion's probabilities (resolution, range and bounds kept).
VoxelMapConfig with_map_fusion(VoxelMapConfig voxels, FuelMapFusion fusion);

struct FuelConfig {
  // The flight (its time model takes the MAV's limits: FuelPlanner's KinematicsConfig).
  double clearance_m = 0.4;  ///< every leg and viewpoint keeps this from obstacles [m]
  /// Paths and viewpoints keep this much more on the grid than the leg check
  /// asks, so a shortest path does not hug the limit and its legs can be
  /// merged into long straight ones that pass the check [m].
  double path_margin_m = 0.15;
  double vertical_clearance_m = 0.3;  ///< a passable cell is also free this far above/below [m]
  double max_leg_m = 4.0;             ///< longest straight leg handed to the executor [m]
  /// Minimum-time flight: continuous flight (MoveExecutor's fly-through
  /// paths and planning ahead, ContinuousFlightConfig); false: rest to rest.
  bool fly_through_corners = true;
  double corner_deviation_max_m = 0.1;  ///< a corner's cut, within path_margin_m [m], > 0
  /// The next route is planned from the end of the one in flight when the
  /// MAV is this far plus its braking distance from it, and flown on without
  /// a stop (FUEL's replanning before the trajectory ends) [m]; 0: stop.
  double plan_ahead_m = 2.0;
  /// A well-tracked single leg over 0.5 m is flown as a one-leg path, so that
  /// the next route is planned ahead of its end and flown on
  /// (MoveExecutorConfig's single_legs_as_paths); false: rest to rest [-].
  bool single_legs_as_paths = false;
  /// Corners into a leg no depth image has looked along yet are flown this
  /// slowly at most, to stop within 10 cm when the first image shows it blocked [m/s].
  double blind_corner_speed_mps = 0.45;
  /// When the VIO tracks few landmarks on the way: fly on along the leg in
  /// flight at most this far, then brake (MoveExecutorConfig's) [m], >= 0.
  double tracking_dip_fly_on_m = 0.0;
  /// A path in flight brakes when the VIO tracks fewer landmarks than this
  /// (MoveExecutorConfig's fly_through_min_landmarks) [-], >= 0.
  int fly_through_min_landmarks = 12;

  // The frontier information structure.
  int min_cluster_cells = 10;         ///< smaller frontier clusters are ignored [-]
  double cluster_max_extent_m = 2.0;  ///< a cluster with a cell farther from its mean is split [m]
  double sensor_range_m = 4.5;        ///< a viewpoint sees cells this near; the changed region's
                                      ///< reach around the agent's path [m]
  double camera_half_fov_rad = 0.7;   ///< a viewpoint sees cells this far off its yaw [rad]

  // Candidate viewpoints on rings around a cluster's mean.
  double viewpoint_radius_min_m = 1.0;                   ///< innermost ring [m]
  double viewpoint_radius_max_m = 3.5;                   ///< outermost ring [m]
  double viewpoint_radius_step_m = 0.5;                  ///< ring spacing [m]
  double viewpoint_angle_step_rad = 0.2617993877991494;  ///< spacing on a ring (15 deg) [rad]
  int viewpoints_per_cluster = 5;  ///< candidates kept per cluster, best first [-]
  int min_visible_cells = 5;       ///< a viewpoint must see this many of its cluster's cells [-]
  int max_evaluated_cells = 40;    ///< cells per cluster a viewpoint is scored on [-]
  double visited_radius_m =
      1.0;  ///< new clusters this near a reached target's cluster: dropped [m]
  /// The tour and the refinement use a cluster's viewpoints at least this far
  /// from the agent, or all of them when every one is nearer (FUEL's
  /// min_candidate_dist, 0.75 m there): a tour planned at a viewpoint whose
  /// cluster was split does not send the MAV to where it stands [m], >= 0.
  double min_viewpoint_distance_m = 0.0;

  // The tour and the local refinement.
  /// FUEL's motion consistency (w_c of eq. 4): each second per radian the
  /// first move turns the flight's direction, acos(v0^ . (p_k - p0)^), costs
  /// this much more on the tour's first edge and the refinement's; a MAV at
  /// rest has no direction to keep. FUEL's own value is 1.5; off here: on
  /// maze seeds 141-180 it left 4 of 40 runs short of 90 % (bench/results/
  /// explore.md, "At 1ee4548") [s/rad], >= 0.
  double direction_weight_s_per_rad = 0.0;
  int tsp_iterations = 200;  ///< double-bridge kicks of the global tour's TSP [-]
  int refined_clusters = 3;  ///< clusters of the tour whose viewpoints are refined together [-]
  /// The path grid spans the space the agent can have mapped (its path
  /// widened by the depth range), the agent and the viewpoints, plus this [m].
  double grid_margin_m = 3.0;

  // When no cluster has a reachable viewpoint.
  int fallback_turns = 4;               ///< quarter turns in place before the global search [-]
  double route_search_radius_m = 60.0;  ///< the global frontier search's window [m]
  double route_min_gain_m3 = 0.005;     ///< its goal must see this much unknown [m^3]
  double route_leg_m = 3.0;             ///< its longest leg [m]
  /// After the quarter turns, ask for the map to be built again from the kept
  /// depth images at their corrected poses (AgentView::request_map_rebuild;
  /// explore() then keeps them, rebuilding only on such a request): a map
  /// whose walls stand at poses the loop closures have since corrected can
  /// cut the agent off from every viewpoint (maze seeds 141-180: -37 s to
  /// 90 %, bench/results/explore.md "At c84012c") [-].
  bool rebuild_map_when_stuck = true;
  /// Fly at the start's height above the floor the depth images show
  /// (floor_height over the obstacle memory, within 3 m) instead of at the
  /// start's height in the estimate, whose vertical drift can take the MAV
  /// down until its map puts the floor inside the slice's vertical
  /// clearance (warehouse seeds 8 and 18 froze so). The height follows the
  /// floor once it is 0.1 m off [-].
  bool hold_height_above_floor = false;
  /// The map's fusion while fuel flies (FuelMapFusion) [-].
  FuelMapFusion map_fusion = FuelMapFusion::kOctoMap;

  /// Throws std::invalid_argument naming the first field out of range.
  void validate() const;
};

}  // namespace fpx::explorer
