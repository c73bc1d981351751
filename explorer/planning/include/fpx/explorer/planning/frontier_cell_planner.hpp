#pragma once
// A frontier planner (Yamauchi 1997) with a gain-per-time choice: every
// frontier cell of the agent's map within a radius is worth the number of
// frontier cells near it (its cluster) per second it costs to get there,
//   u = n_cluster / (max(L - standoff, 0) / v + |wrap(heading - yaw)| / omega + t0),
// and the best cell that a clear straight segment reaches is flown to,
// stopping a stand-off short of it and facing it. Cells once chosen are not
// chosen again (a frontier that survives a look from a metre away is an
// artefact of the map). When no cell is reachable in a straight line, the
// global step (AgentView::route_to_frontier) is flown leg by leg; with no
// route either, a quarter turn in place. A baseline, and the C++ twin of
// examples/python/frontier_planner.py: both make the same decisions from the
// same view, so the Python benchmark compares like with like.

#include <cstddef>
#include <deque>
#include <vector>

#include "fpx/explorer/planning/exploration_planner.hpp"

namespace fpx::explorer {

struct FrontierCellPlannerConfig {
  double radius_m = 12.0;         ///< frontier cells are searched within this of the agent [m]
  double clearance_m = 0.4;       ///< moves keep this from known obstacles and unknown space [m]
  double standoff_m = 1.0;        ///< a move ends this short of its frontier cell [m]
  double min_move_m = 0.3;        ///< cells nearer than standoff + this are passed over [m]
  double visited_radius_m = 1.0;  ///< cells this near an earlier target are passed over [m]
  int max_checks = 30;            ///< candidate cells whose segment is checked per decision [-]
  double cluster_radius_m = 1.5;  ///< a cell's gain: the frontier cells within this of it [m]
  double speed_mps = 1.0;         ///< the time model's flight speed (the MAV's v_max) [m/s]
  double yaw_rate_radps = 1.57;   ///< the time model's turn rate [rad/s]
  double move_overhead_s = 1.0;   ///< the time model's cost of a move (the look before it) [s]
  double route_search_radius_m = 60.0;  ///< the global step's search window [m]
  double route_min_gain_m3 = 0.005;     ///< the global step's goal must see this much unknown [m^3]
  double route_leg_m = 1.5;             ///< longest leg of the global step's path [m]
  double turn_rad = 1.5707963267948966;  ///< the turn in place when nothing is reachable [rad]

  /// Throws geometry::InputError naming the field when one is out of range.
  void validate() const;
};

class FrontierCellPlanner final : public ExplorationPlanner {
 public:
  explicit FrontierCellPlanner(const FrontierCellPlannerConfig& config = {});

  Waypoint next(AgentView& view, std::optional<double> max_segment_m) override;
  bool segment_clear(AgentView& view, const Eigen::Vector3d& a, const Eigen::Vector3d& b) override;
  void apply_correction(const geometry::SE3& C) override;
  PlannerStats stats() const override { return stats_; }
  const FrontierCellPlannerConfig& config() const { return config_; }

 private:
  bool near_visited(const Eigen::Vector3d& cell) const;
  // u of every cell (see the header comment).
  std::vector<double> utilities(const std::vector<Eigen::Vector3d>& cells,
                                const Waypoint& agent) const;
  std::optional<Waypoint> best_cell(AgentView& view, std::optional<double> max_segment_m);

  FrontierCellPlannerConfig config_;
  std::vector<Eigen::Vector2d> visited_;  // chosen cells [m], agent frame
  std::deque<Waypoint> queued_;           // the rest of a global route
  PlannerStats stats_;
};

}  // namespace fpx::explorer
