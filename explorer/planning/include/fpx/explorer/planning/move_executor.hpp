#pragma once
// The executor of a planner's moves: it asks the planner for the next
// waypoint when the MAV is idle, turns to face a long move, waits for a depth
// image along it, checks the move again against what it now sees, flies it
// (yawing towards the node's view as far as the camera still sees ahead) and
// turns to the node's view yaw.

#include <cstddef>
#include <optional>
#include <vector>

#include "fpx/explorer/planning/exploration_planner.hpp"
#include "fpx/explorer/sim/kinematics.hpp"

namespace fpx::explorer {

class FlightSimulator;

struct MoveExecutorConfig {
  /// Before a move of more than `turn_min_distance_m`, the MAV turns to face
  /// it, waits for one depth image, checks the move again against what it
  /// now sees, flies facing forward, then turns to the node's view yaw. A
  /// camera that looks where the MAV goes is what keeps a drifting agent off
  /// walls its map has in the wrong place.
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
  /// Fly through the corners of a planner's route (CornerPath) instead of
  /// stopping at the end of every leg: once a well-tracked move has passed
  /// its check, the legs the planner planned after it (legs_ahead) are flown
  /// with it in one path, and the MAV turns to the view yaw at the end.
  /// false: rest to rest, one leg at a time.
  bool fly_through_corners = false;
  std::size_t fly_through_max_legs = 8;  ///< legs of one fly-through path at most [-], >= 2
  /// A fly-through path brakes when the VIO tracks fewer landmarks than this
  /// (nearly blind: the walls it remembers drift by decimetres within
  /// seconds); from rest the moves are those of a poorly tracked agent [-].
  std::size_t fly_through_min_landmarks = 12;
  /// Below fly_through_min_landmarks, fly on along the leg in flight (checked
  /// with every depth image as always) until the estimate is this far from
  /// where tracking dipped or the path enters the next leg, then brake;
  /// tracking that recovers first flies on as before. 0: brake at once [m].
  double tracking_dip_fly_on_m = 0.0;
  /// With fly_through_corners: once a well-tracked MAV is within this plus
  /// its braking distance at v_max of the path's end, the planner is asked
  /// for the next move from that end (AgentView's planned pose) and the path
  /// is extended through it instead of stopping there (FUEL replans before
  /// the end of its trajectory). <= 0: every path ends at rest [m].
  double plan_ahead_m = 0.0;
  /// With fly_through_corners and plan_ahead_m: a well-tracked move of a
  /// single leg longer than turn_min_distance_m is flown as a one-leg path,
  /// so that the next move can be planned ahead of its end and flown on
  /// (FUEL replans before its trajectory ends). Like every path it brakes at
  /// a tracking dip, where the rest-to-rest leg it replaces flies on to its
  /// end; false: single legs are flown rest to rest [-].
  bool single_legs_as_paths = false;
  CornerPathConfig corners;  ///< the corner blends of a fly-through path

  /// How far off the move the camera may point during a well-tracked
  /// flight: the look-ahead cone when yawing while flying, else none [rad].
  double flight_cone_rad() const { return yaw_while_flying ? look_ahead_half_angle_rad : 0.0; }
};

/// Continuous flight, fuel's by default: fly-through paths cutting corners by
/// at most corner_deviation_max_m, the next move planned plan_ahead_m (plus
/// the braking distance) before a path's end, blind corners at most
/// blind_corner_speed_mps (tuned on maze seeds 101-120: bench/results/explore.md).
struct ContinuousFlightConfig {
  double corner_deviation_max_m = 0.1;         ///< [m], > 0
  double plan_ahead_m = 2.0;                   ///< [m], >= 0
  double blind_corner_speed_mps = 0.45;        ///< braking distance 10 cm at 1 m/s^2 [m/s], >= 0
  double tracking_dip_fly_on_m = 0.0;          ///< MoveExecutorConfig's [m], >= 0
  std::size_t fly_through_min_landmarks = 12;  ///< MoveExecutorConfig's [-]
  bool single_legs_as_paths = false;           ///< MoveExecutorConfig's [-]
};

/// `config` flying continuously.
MoveExecutorConfig with_continuous_flight(MoveExecutorConfig config,
                                          const ContinuousFlightConfig& flight);

/// Why the executor's flights came to rest over a run, and how often a path
/// flew on instead: where the stops of a run come from [-].
struct ExecutorStats {
  std::size_t rest_to_rest_moves = 0;  ///< moves (not in place) flown rest to rest, one leg each
  std::size_t moves_in_place = 0;      ///< the planner's move was a turn or a hover in place
  std::size_t refused_after_turn = 0;  ///< the camera, turned to face a move, showed it blocked
  std::size_t paths_ended = 0;         ///< fly-through paths ended with nothing planned ahead
  /// ... whose next move was planned ahead but is flown after the stop (a
  /// short step, or a path that could not be extended).
  std::size_t paths_ended_before_planned_move = 0;
  std::size_t tracking_brakes = 0;  ///< braked: the VIO tracked too few landmarks
  std::size_t blocked_brakes = 0;   ///< braked: a leg checked on the way was blocked
  std::size_t path_extensions = 0;  ///< paths extended on the way, flown on without a stop
};

class MoveExecutor {
 public:
  explicit MoveExecutor(const MoveExecutorConfig& config) : config_(config) {}
  /// One step while the MAV is idle: asks `planner` for a move or carries
  /// the current one on (turn, look, fly, turn to the view) through `sim`.
  void step(FlightSimulator& sim, AgentView& view, ExplorationPlanner& planner);
  /// While a fly-through path is in flight, with every new depth image: the
  /// leg flown, the one after it and every leg starting within the distance
  /// the MAV covers until the next image plus its braking distance (both at
  /// v_max) are checked again (planner.segment_clear) and the MAV brakes
  /// when one is blocked, then plans again at rest. It
  /// also brakes when the VIO tracks fewer than fly_through_min_landmarks (at
  /// once, or up to tracking_dip_fly_on_m later within the leg in flight).
  void monitor(FlightSimulator& sim, AgentView& view, ExplorationPlanner& planner);
  /// A loop closure moved the estimate (T_W_B_est' = C T_W_B_est): the
  /// fly-through path in flight and the moves planned ahead move with it.
  void apply_correction(const geometry::SE3& C);
  const ExecutorStats& stats() const { return stats_; }

 private:
  void plan(FlightSimulator& sim, AgentView& view, ExplorationPlanner& planner);
  // Flies goal_ (facing `yaw` on the way), with the legs after it when
  // flying through corners; true when it became a path.
  bool fly(FlightSimulator& sim, AgentView& view, ExplorationPlanner& planner, double yaw);
  // Near the path's end: the next move from there, flown on without a stop.
  void plan_ahead(FlightSimulator& sim, AgentView& view, ExplorationPlanner& planner);
  // Whether a path in flight flies on at the VIO's present landmark count.
  bool tracking_allows_flying_on(const FlightSimulator& sim, const AgentView& view);
  // Brakes the path in flight; the next step plans again at rest.
  void brake_and_replan(FlightSimulator& sim);
  // Counts the end of the move or path just flown.
  void count_arrival();
  // The unit direction the path in flight ends in; zero without one.
  Eigen::Vector3d path_end_direction() const;

  enum class Phase { kPlan, kTurned, kLooking, kFlying };
  MoveExecutorConfig config_;
  Phase phase_ = Phase::kPlan;
  Waypoint goal_;
  double heading_ = 0.0;      // yaw of the flight [rad]
  double flight_cone_ = 0.0;  // how far off the move the camera may point [rad]
  bool well_tracked_ = false;
  std::vector<Waypoint> path_;  // the fly-through path in flight (agent frame), else empty
  bool braking_ = false;
  struct TrackingDip {
    std::size_t leg;            // the leg in flight when tracking dipped
    Eigen::Vector3d p_W_start;  // the estimate there (agent world frame) [m]
  };
  std::optional<TrackingDip> dip_;
  bool planned_ahead_ = false;     // this path's end was planned past already
  std::vector<Waypoint> pending_;  // planned ahead but not flown on: the next move, legs after it
  Eigen::Vector3d move_start_ = Eigen::Vector3d::Zero();  // where the move in flight began
  ExecutorStats stats_;
  double look_until_ = 0.0;  // hover until this simulated time [s]
};

}  // namespace fpx::explorer
