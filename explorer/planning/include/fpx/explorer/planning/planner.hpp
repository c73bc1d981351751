#pragma once
// Exploration planners in the structure of mav_active_3d_planning, typed: a
// trajectory generator grows a tree of view nodes in the agent's own map, a
// gain evaluator scores each node's view, a cost computer its branch, a value
// computer combines them, a selector picks the next segment, an updater
// refreshes the tree near the agent, and a back tracker acts when nothing is
// worth doing. Everything is in the agent's estimated frame; the only ground
// truth a planner may see comes through ReferencePose, and the oracle
// variants (dap, dap-tsp) say so.

#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "fpx/coverage/tour_follower.hpp"
#include "fpx/explorer/mapping/obstacle_memory.hpp"
#include "fpx/explorer/mapping/view_gain.hpp"
#include "fpx/explorer/mapping/voxel_map.hpp"
#include "fpx/explorer/planning/fuel_config.hpp"
#include "fpx/explorer/planning/slam_uncertainty.hpp"
#include "fpx/explorer/sim/kinematics.hpp"

namespace fpx::explorer {

enum class TreeKind : std::uint8_t {
  kRrtRebuild,  ///< RH-NBVP: a fresh RRT from the current pose after every executed segment
  kRrtStar,     ///< AEP / RCP / DAP: persistent RRT*, re-rooted at the reached node, rewired
};
enum class ValueKind : std::uint8_t {
  kGlobalNormalized,     ///< RCP: max over the subtree of sum(gain) / sum(cost) from the root
  kLinear,               ///< gain - cost_weight * cost, best node anywhere
  kExponentialDiscount,  ///< RH-NBVP: gain * exp(-lambda * cost), best node anywhere
  kNearestFrontier,      ///< baseline: the cheapest node whose gain passes min_gain
  /// uap: kGlobalNormalized over w_e gain + mu du_revisit (slam_uncertainty.hpp),
  /// w_e = 1, or active_exploration_share while u_now > active_sigma_m.
  kUncertaintyNormalized,
};
enum class CostKind : std::uint8_t {
  kTime,          ///< flight time at v_max plus the executor's turns in place [s]
  kDrift,         ///< (1 - lambda) c_time + lambda c_pose_err (oracle: reads the true pose)
  kTourDistance,  ///< dap-tsp: (1 - lambda) distance to the next unvisited tour vertex / v_max +
                  ///< lambda c_pose_err
  /// uap: (1 - lambda) c_time + lambda du^2 / q, du^2 the uncertainty the edge
  /// is predicted to add (UncertaintyModel::edge_variance), q that of one
  /// second of well-tracked flight. Reads no truth.
  kUncertainty,
  /// uap-tsp: kTourDistance's tour term with kUncertainty's drift term.
  kTourUncertainty,
};

/// Where the drift cost's reference pose comes from.
enum class ReferenceKind : std::uint8_t {
  kTruePose,   ///< dap, dap-tsp: the true pose (oracle)
  kFloorPlan,  ///< dafp, dafp-tsp: the estimate corrected by floor-plan localization
};

/// Trajectory generator, tree and updater (mav_active_3d_planning's
/// trajectory_generator and updater).
struct TreeConfig {
  TreeKind kind = TreeKind::kRrtStar;  ///< preset key `tree`
  double extension_range_m = 1.5;      ///< max edge length [m]
  /// RRT*: the executed segment may skip ahead along the chosen branch to a
  /// node this far away when the straight line there is free [m].
  double max_segment_m = 4.0;
  double rewire_range_m = 1.6;     ///< RRT* neighbourhood radius [m]
  int rewire_neighbours = 20;      ///< RRT* neighbours considered [-]
  double sampling_radius_m = 5.0;  ///< semilocal sampling around the agent [m]
  double clearance_m = 0.4;        ///< segments keep this from unknown/occupied voxels [m]
  /// Tree edges and shortcuts climb or descend at most this steeply (+0.1 m):
  /// the forward camera (73.7 deg vertical field of view, +-36.9 deg) must see
  /// where the MAV goes. A 56 deg descent of 1.3 m below the view ended 0.19 m
  /// from a shelf the remembered, drifted points put elsewhere (warehouse,
  /// dap-tsp seed 1) [rad].
  double max_slope_rad = 0.52;
  double min_height_m = 0.5;     ///< node height limits [m]
  double max_height_m = 2.5;     ///< [m]
  int expansions_per_s = 20;     ///< planning budget: tree expansions per simulated second [1/s]
  int max_nodes = 400;           ///< tree size cap (oldest far nodes are not kept beyond it) [-]
  double update_radius_m = 5.0;  ///< the updater recomputes gains within this of the agent [m]
};

/// Value computer and the gain thresholds that decide what is worth a move.
struct ValueConfig {
  ValueKind kind = ValueKind::kGlobalNormalized;  ///< preset key `value`
  double discount_lambda = 0.5;                   ///< kExponentialDiscount: lambda [1/s]
  double cost_weight = 0.1;                       ///< kLinear: weight of the cost [m^3/s]
  /// A view is worth visiting above this gain: the global step's goal, the
  /// nearest-frontier value's frontier nodes [m^3] (frontier gains are a few voxels).
  double min_gain_m3 = 0.005;
  /// The tree is followed while its best gain reaches this; below it the back
  /// tracker takes over (AEP's g_zero). A drifting map keeps some gain
  /// everywhere (a wall seen twice a few centimetres apart leaves unknown
  /// voxels beside occupied ones), so with min_gain_m3 here the tree kept
  /// circling explored corridors for such crumbs: rcp, maze, seed 4 left a
  /// 291 m^2 wing unseen (79.6 %). 0.05 (15 voxels of 0.15 m): rcp maze
  /// seeds 1-10 from 89.2 to 92.0 % [m^3].
  double tree_min_gain_m3 = 0.05;
};

/// Cost computer: the time a move takes, plus the drift terms.
struct CostConfig {
  CostKind kind = CostKind::kTime;                     ///< preset key `cost`
  ReferenceKind reference = ReferenceKind::kTruePose;  ///< for kDrift / kTourDistance
  double drift_lambda = 0.5;   ///< kDrift: weight of the pose-error cost [-]
  double drift_beta = 1.0;     ///< kDrift: weight of theta^2 in c_pose_err [m/rad^2]
  double v_max = 1.0;          ///< for the time cost [m/s]
  double yaw_rate_max = 1.57;  ///< for the time cost [rad/s]
};

/// Back tracker: what the planner does when nothing near is worth a move.
struct BackTrackerConfig {
  /// Fly a path through the own map to the nearest view that still sees
  /// unknown space (AEP's global step) before reversing along the flown path.
  /// RH-NBVP has no such step.
  bool global_frontier = true;
  /// Quarter turns in place (new views) before the global step or the
  /// reversal (preset key `back_track_turns`) [-].
  int turns = 2;
  double global_search_radius_m = 60.0;  ///< the global step's search window around the agent [m]
};

/// The time cost's model of the executor (explore() sets both from its
/// MoveExecutorConfig): a move longer than straight_move_max_m turns in place
/// only for the part of a heading change beyond turn_free_half_angle_rad,
/// before and after the flight; a shorter one is a single segment.
struct ExecutorModel {
  double turn_free_half_angle_rad = 0.52;  ///< [rad]
  double straight_move_max_m = 0.5;        ///< [m]
};

/// Which planner a preset builds (preset key `planner`).
enum class PlannerKind : std::uint8_t {
  kTree,  ///< the tree planners below (default)
  kFuel,  ///< FUEL (fuel_planner.hpp): only `fuel` is read
};

/// A planner, one config per component. validate() (planner_validate.hpp)
/// names a bad field by its preset key.
struct PlannerConfig {
  std::string name = "rcp";  ///< preset name, for logs
  PlannerKind kind = PlannerKind::kTree;
  FuelConfig fuel;  ///< kFuel only
  TreeConfig tree;
  ViewGainConfig gain;  ///< gain evaluator: naive or frontier, yaw-optimized
  ValueConfig value;
  CostConfig cost;
  BackTrackerConfig back_tracker;
  ExecutorModel executor_model;
  UncertaintyConfig uncertainty;  ///< kUncertainty* costs and values
  DriftModel drift_model;         ///< the VIO model of those (explore() sets it)
};

/// Whether the planner needs an UncertaintyModel (uap, uap-tsp).
bool uses_uncertainty(const PlannerConfig& config);
/// Whether its cost reads a ReferencePose (the seed's drift costs: dap, dafp and their -tsp).
bool reads_reference(const PlannerConfig& config);

/// The reference pose of drift-aware costs: the true pose (oracle dap) or,
/// later, a floor-plan localization estimate (dafp). Returns the reference
/// position and yaw of the agent now.
struct ReferencePose {
  virtual ~ReferencePose() = default;
  virtual Waypoint now() const = 0;
  virtual bool is_oracle() const = 0;
};

struct PlannerNode {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< [m], agent frame
  double yaw = 0.0;                                    ///< best view yaw [rad]
  double gain = 0.0;                                   ///< [m^3]
  double edge_cost = 0.0;                              ///< cost of the edge from the parent
  double path_cost = 0.0;                              ///< sum of edge costs from the root
  double path_gain = 0.0;   ///< sum of gains from the root (root excluded)
  double revisit_m3 = 0.0;  ///< uap: mu du of closing a loop from here [m^3]
  double value = 0.0;       ///< value computer's score
  int parent = -1;
  std::vector<int> children;
  bool gain_valid = false;
};

struct PlannerStats {
  std::size_t expansions = 0;   ///< samples tried [-]
  std::size_t nodes_added = 0;  ///< [-]
  std::size_t rewirings = 0;    ///< RRT* parent changes [-]
  std::size_t gain_evaluations = 0;
  std::size_t voxels_traced = 0;
  std::size_t segments = 0;          ///< segments executed [-]
  std::size_t backtracks = 0;        ///< rotations or reversals [-]
  std::size_t global_routes = 0;     ///< global-step paths to a frontier [-]
  std::size_t global_searches = 0;   ///< global-step searches (with or without a path) [-]
  std::size_t revisit_moves = 0;     ///< uap: segments flown to close a loop [-]
  std::size_t revisit_closures = 0;  ///< uap: loop closures while such moves were pending [-]
};

class Planner {
 public:
  /// `reference` may be null unless cost is kDrift or kTourDistance (the
  /// drift term); `tour` (the floor-plan tour, agent frame) must be given
  /// for kTourDistance.
  /// `obstacles` (may be null), the agent's short-term obstacle memory:
  /// every segment must also keep the clearance from its points.
  /// `uncertainty` (uses_uncertainty(config) only, kept up to date by the
  /// caller): the agent's SLAM uncertainty.
  Planner(const PlannerConfig& config, std::uint64_t seed,
          std::shared_ptr<const ReferencePose> reference = nullptr,
          std::optional<coverage::TourFollower> tour = std::nullopt,
          const ObstacleMemory* obstacles = nullptr, const UncertaintyModel* uncertainty = nullptr);

  /// Grows the tree by `expansions` samples around `agent` in `map`.
  void expand(const VoxelMap& map, const Waypoint& agent, int expansions);
  /// Recomputes gains near the agent and all values; then picks the next
  /// waypoint to fly to (agent frame), or a back-tracking move. An RRT*
  /// shortcut reaches at most `max_segment_m` (default: the config's) [m].
  Waypoint next(const VoxelMap& map, const Waypoint& agent,
                std::optional<double> max_segment_m = std::nullopt);

  /// The SLAM estimate jumped by C (a loop closure: T_W_B_est' = C T_W_B_est):
  /// the tree, the flown path and the global route move with it.
  void apply_correction(const geometry::SE3& C);

  const std::vector<PlannerNode>& nodes() const { return nodes_; }
  /// Replaces the tree (node 0 the root; parents, children and edge costs
  /// given); path sums are recomputed. For tests and warm starts.
  void set_tree(std::vector<PlannerNode> nodes);
  const PlannerStats& stats() const { return stats_; }
  const PlannerConfig& config() const { return config_; }

  /// Whether the segment a -> b keeps the clearance in the map and from the
  /// obstacle memory (what every planned segment is checked against).
  /// The escape step of a global route (FrontierRoute::starts_with_escape)
  /// is checked against the obstacle memory alone.
  bool segment_clear(const VoxelMap& map, const Eigen::Vector3d& a,
                     const Eigen::Vector3d& b) const {
    return free_segment(map, a, b) ||
           (escape_target_ && (*escape_target_ - b).norm() < 1e-9 && escape_clear(a, b));
  }
  /// The edge cost between two poses (time, plus the drift terms) [-].
  double edge_cost(const Waypoint& from, const Waypoint& to) const;
  /// Values of every node given the gains and costs (the value computer).
  void compute_values();
  /// uap: every node's revisit value from the uncertainty model now, and the
  /// path sums with it (next() does this before the values).
  void refresh_revisits();
  /// The node the selector would move towards: the root child on the way to
  /// the best-valued node (-1 when the tree has no child).
  int best_child() const;

 private:
  void reset_root(const Waypoint& agent);
  // A popped leg of the global route, to fly; the last one roots a fresh tree at its end.
  Waypoint route_leg(const Waypoint& leg);
  bool free_segment(const VoxelMap& map, const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;
  // The most a step d may climb or descend: tan(max_slope) |d_xy| [m].
  double max_rise_m(const Eigen::Vector3d& d) const { return tan_max_slope_ * d.head<2>().norm(); }
  // free_segment, and no steeper than max_slope (tree edges, shortcuts).
  bool edge_free(const VoxelMap& map, const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;
  bool escape_clear(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;
  void evaluate_gain(const VoxelMap& map, int node);
  // The gain a node adds to its path: its view gain, and for uap the
  // exploration weight and the revisit value.
  double node_gain(const PlannerNode& n) const;
  double exploration_weight() const;
  // uap: the share of revisit moves that closed a loop, learnt with a
  // uniform prior, (closures + 1) / (moves + 2): it scales the revisit value.
  double revisit_success() const;
  // uap: a node's revisit value, and its yaw where closing a loop is worth more.
  void set_revisit(PlannerNode& n, double exploration_weight) const;
  // Values that are subtree maxima of path gain / path cost.
  bool subtree_valued() const {
    return config_.value.kind == ValueKind::kGlobalNormalized ||
           config_.value.kind == ValueKind::kUncertaintyNormalized;
  }
  bool has_tour_term() const {
    return config_.cost.kind == CostKind::kTourDistance ||
           config_.cost.kind == CostKind::kTourUncertainty;
  }
  void update_path_sums(int node);
  void reroot(int new_root);
  Waypoint back_track(const VoxelMap& map, const Waypoint& agent);
  int shortcut(const VoxelMap& map, const Waypoint& agent, int child, double max_segment_m) const;

  PlannerConfig config_;
  std::mt19937_64 rng_;
  std::shared_ptr<const ReferencePose> reference_;
  const ObstacleMemory* obstacles_ = nullptr;
  std::unique_ptr<ViewGainEvaluator> gain_;
  const VoxelMap* gain_map_ = nullptr;
  std::vector<PlannerNode> nodes_;  // node 0 is the root
  std::vector<Waypoint> executed_;  // for reversing when stuck
  // The agent's estimate at the last expand() or next(): the drift cost's
  // x_est, taken at the instant of reference_->now().
  std::optional<Waypoint> estimate_now_;
  std::vector<Waypoint> route_;  // the global step's remaining path (next waypoint last)
  std::optional<coverage::TourFollower> tour_;    // dap-tsp: the floor-plan tour
  std::optional<Eigen::Vector3d> escape_target_;  // the escape step last returned
  const UncertaintyModel* uncertainty_ = nullptr;
  // uap: places a move went to for a loop closure since the last closure.
  std::vector<Eigen::Vector2d> tried_;
  int rotations_left_ = 0;  // set from config_.back_track_turns in the constructor
  double tan_max_slope_;    // tan(config_.max_slope_rad), once
  PlannerStats stats_;
};

}  // namespace fpx::explorer
