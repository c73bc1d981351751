#pragma once
// The planner framework of explore(): what a planner may read (AgentView, the
// agent's own knowledge only) and what it is asked (ExplorationPlanner). The
// built-in tree planners (Planner) and planners written elsewhere (Python)
// drive the same executor through this interface.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "fpx/explorer/mapping/obstacle_memory.hpp"
#include "fpx/explorer/mapping/voxel_map.hpp"
#include "fpx/explorer/planning/frontier_route.hpp"
#include "fpx/explorer/planning/planner.hpp"
#include "fpx/explorer/sim/kinematics.hpp"
#include "fpx/explorer/sim/pose_graph.hpp"
#include "fpx/geometry/se3.hpp"

namespace fpx::explorer {

class FlightSimulator;

/// The agent's view of itself: its estimate, its own map and its SLAM state.
/// Nothing of the true world or the true pose is reachable from here.
class AgentView {
 public:
  explicit AgentView(FlightSimulator& sim) : sim_(&sim) {}
  /// The view of an agent planning its next move while it flies to `planned`
  /// (the end of its path, agent frame): estimate() and T_W_B() are that
  /// pose, flight_direction() is `direction` (the path's last leg, a unit
  /// vector); the map, the SLAM state and the time are the present ones.
  AgentView(FlightSimulator& sim, const Waypoint& planned, const Eigen::Vector3d& direction)
      : sim_(&sim), planned_(planned), direction_(direction) {}

  double time_s() const;        ///< simulated time [s]
  geometry::SE3 T_W_B() const;  ///< the online SLAM estimate of the body pose (or the planned one)
  Waypoint estimate() const;    ///< its position and yaw
  /// The unit direction the MAV moves in at estimate(): that of the path's
  /// last leg for a planned pose (the MAV flies on through it); zero for the
  /// present pose, where the executor asks for moves only at rest [-].
  Eigen::Vector3d flight_direction() const { return direction_; }
  const geometry::SE3& T_O_B() const;       ///< the raw odometry pose (never corrected)
  const VoxelMap& map() const;              ///< the agent's OctoMap (queued scans inserted)
  const ObstacleMemory& obstacles() const;  ///< recent surface points
  std::size_t tracked_landmarks() const;    ///< landmarks the VIO tracks now [-]
  std::vector<MappedLandmark> mapped_landmarks() const;  ///< sorted by id
  std::size_t keyframe_count() const;                    ///< keyframes of the SLAM map [-]
  /// How often the map was built again from its scans after the pose graph
  /// moved them (MapReintegrationConfig): state derived from the map is stale
  /// when this changes [-].
  std::size_t map_rebuilds() const;
  /// Asks for such a rebuild (FlightSimulator::request_map_rebuild); false
  /// when there is nothing to rebuild.
  bool request_map_rebuild();
  /// Keyframe positions, pose-graph edges (believed stds) and mapped landmarks.
  SlamSnapshot slam_snapshot() const;
  /// Frontier cells in the slice at the agent's height within `radius_m` [m].
  std::vector<Eigen::Vector3d> frontier_cells(double radius_m) const;
  /// Whether the move a -> b keeps `clearance_m` in the map and from the
  /// obstacle memory (segment_keeps_clearance).
  bool segment_clear(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double clearance_m) const;
  /// A path through the agent's map to the nearest view that still sees
  /// unknown space (the tree planners' global step, frontier_route.hpp), every
  /// leg passing segment_clear with config.clearance_m; empty waypoints: none.
  FrontierRoute route_to_frontier(const FrontierRouteConfig& config,
                                  const ViewGainConfig& gain = {}) const;

 private:
  FlightSimulator* sim_;
  std::optional<Waypoint> planned_;
  Eigen::Vector3d direction_ = Eigen::Vector3d::Zero();
};

/// Moves waypoints planned in the estimated frame with the estimate when a
/// loop closure corrects it (T_W_B_est' = C T_W_B_est): p' = C p, yaw' = yaw + yaw(C).
template <typename Waypoints>
void apply_correction(const geometry::SE3& C, Waypoints& waypoints) {
  const double dyaw = yaw_of(C.rotation_matrix());
  for (Waypoint& w : waypoints) {
    w.position = C * w.position;
    w.yaw += dyaw;
  }
}

/// An exploration planner as explore() drives it. Every waypoint is in the
/// agent's estimated frame.
class ExplorationPlanner {
 public:
  virtual ~ExplorationPlanner() = default;
  /// Once per simulated second, before the executor asks for a move: the
  /// planning budget (the tree planners grow their tree here).
  virtual void think(AgentView& view) {}
  /// The next waypoint to fly to. `max_segment_m`: the executor asks for
  /// moves of at most this length while the VIO tracks few landmarks [m].
  virtual Waypoint next(AgentView& view, std::optional<double> max_segment_m) = 0;
  /// The executor checks a move again after turning to look along it; false
  /// cancels it and asks next() again.
  virtual bool segment_clear(AgentView& view, const Eigen::Vector3d& a,
                             const Eigen::Vector3d& b) = 0;
  /// The next move from the end of the path in flight (`view`'s planned
  /// pose), asked shortly before the MAV gets there so that it can fly on
  /// without stopping; none: it stops there and next() is asked at rest
  /// (e.g. while the view it flies to has not been taken). Default: none.
  virtual std::optional<Waypoint> next_ahead(AgentView& view) { return std::nullopt; }
  /// The legs planned after the move next() returned, for an executor that
  /// flies through their corners: at most `max_legs`, each having passed the
  /// planner's segment check from the end of the one before (`from` first).
  /// They are handed over: next() does not return them again. Default: none.
  virtual std::vector<Waypoint> legs_ahead(AgentView& view, const Waypoint& from,
                                           std::size_t max_legs) {
    return {};
  }
  /// A loop closure moved the estimate: T_W_B_est' = C T_W_B_est.
  virtual void apply_correction(const geometry::SE3& C) {}
  virtual PlannerStats stats() const { return {}; }
};

}  // namespace fpx::explorer
