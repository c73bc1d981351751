#pragma once
// One exploration run: a planner drives the simulation core for a simulated
// duration. The planner sees the agent's estimate and map only (and, for the
// labelled oracle presets, the true pose through ReferencePose).

#include <functional>
#include <string>
#include <vector>

#include "fpx/explorer/floorplan_reference.hpp"
#include "fpx/explorer/planner.hpp"
#include "fpx/explorer/simulation.hpp"

namespace fpx::explorer {

struct ExploreConfig {
  SimulationConfig simulation;
  PlannerConfig planner;
  double duration_s = 1800.0;    ///< simulated [s]
  double observed_cell_m = 0.1;  ///< observed-area grid [m]
  /// Execution: before a move of more than `turn_min_distance_m`, the MAV
  /// turns to face it, waits for one depth image, checks the move again
  /// against what it now sees, flies facing forward, then turns to the
  /// node's view yaw. A camera that looks where the MAV goes is what keeps a
  /// drifting agent off walls its map has in the wrong place.
  bool face_the_move = true;
  /// After a move, turn in place to the node's view yaw (the view its gain was
  /// computed for); false: plan the next move facing the way the MAV came.
  bool turn_to_view_yaw = true;
  /// Yaw while flying: turn in place only until the move lies inside the
  /// look-ahead cone, and turn towards the node's view yaw during the flight
  /// as far as the move stays inside the cone (the camera keeps seeing the
  /// way ahead; the turn costs no extra time when the flight is longer).
  /// false: face the move exactly, fly straight ahead.
  bool yaw_while_flying = true;
  /// A well-tracked flight: the VIO tracks at least this many landmarks (the
  /// estimator knows its own feature count). Below it the MAV does not yaw
  /// while flying (where texture is sparse a yawing flight drifts more and
  /// loses features), faces every move longer than
  /// turn_min_distance_few_landmarks_m, and takes RRT* shortcuts of at most
  /// max_segment_few_landmarks_m. 12 (2.4x the divergence limit)
  /// measured best for the yaw: warehouse 0 contacts and 3 of 10 rcp/aep runs
  /// diverged (8 of 10 ungated); maze rcp/aep 92.2/92.9 % (20: 89.5/90.4 %) [-].
  std::size_t well_tracked_min_landmarks = 12;
  double turn_min_distance_m = 0.5;  ///< shorter moves are flown without facing them [m]
  /// turn_min_distance_m while the VIO tracks few landmarks. The drift of a
  /// blind spell (noise x21 with 0-1 landmarks) moves the remembered walls
  /// by decimetres within seconds; only a depth image along the move places
  /// the wall ahead right, so short moves are faced too (a 0.2 m unfaced
  /// move 50 deg off the camera axis hit a wall: warehouse, frontier seed 4) [m].
  double turn_min_distance_few_landmarks_m = 0.05;
  /// The longest RRT* shortcut while the VIO tracks few landmarks (the
  /// config's max_segment_m otherwise): a blind metre drifts ~0.2 m (a 2.7 m
  /// shortcut with 2 landmarks drifted 0.7 m and then grazed a shelf's
  /// corner: warehouse, dafp seed 1) [m].
  double max_segment_few_landmarks_m = 1.5;
  /// No turn when the move already lies within this of the camera axis [rad].
  double look_ahead_half_angle_rad = 0.52;
};

struct ExploreResult {
  SimulationResult simulation;
  PlannerStats planner;
  /// Per simulated second: fraction of the plan's free area observed [-].
  std::vector<double> observed_fraction;
  /// Per simulated second: fraction of the plan's wall length observed [-].
  std::vector<double> observed_wall_fraction;
  /// Floor-plan reference (dafp, dafp-tsp): its pose at every depth image
  /// (x, y, yaw corrected; z, roll, pitch of the estimate), and the true and
  /// estimated poses of the same instants (evaluation only).
  evaluation::Trajectory floorplan_estimate, floorplan_truth, floorplan_odometry;
  FloorPlanReferenceStats floorplan_stats;
};

/// (simulated seconds, observed fraction).
using ExploreProgress = std::function<void(double, double)>;

ExploreResult explore(const World& world, const ExploreConfig& config, std::uint64_t seed,
                      const ExploreProgress& progress = {});

/// Reads a planner preset YAML (keys of PlannerConfig, enums by name, angles
/// in _deg); unknown keys are errors that list the valid ones (InputError).
PlannerConfig read_planner_preset(const std::string& path);
/// A built-in preset name (assets/planners/<name>.yaml) or a YAML path.
PlannerConfig load_planner_preset(const std::string& name_or_path);

}  // namespace fpx::explorer
