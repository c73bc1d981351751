#pragma once
// FUEL (Zhou et al. 2021, "FUEL: Fast UAV Exploration using Incremental
// Frontier Structure and Hierarchical Planning"), adapted to fpx's agent: it
// flies at one height and plans on a slice of its own voxel map.
//
// Per decision: the frontier information structure (frontier_clusters.hpp)
// is updated in the region the map changed in since the last decision (the
// agent's path since then, widened by the depth range); the global tour
// through the best reachable viewpoint of every cluster is solved as an open
// TSP from the agent (fuel_tour.hpp) with FUEL's time lower bound
//   t(a, b) = max(L(a, b) / v_max, |wrap(yaw_b - yaw_a)| / yaw_rate_max)
// (L the path length on the slice: straight when in line of sight, else the
// grid's shortest path; cluster-to-cluster lengths are cached per pair, as
// FUEL keeps its cost matrix); the viewpoints of the first refined_clusters
// clusters are refined together (layered graph); the path to the first one
// is cut into long straight legs, each passing the segment check from where
// the agent will be, and flown one after the other. It replans when the
// route is flown, when the target cluster disappears from the structure,
// when a leg is refused, or when the agent did not fly the legs handed out
// (a path braked on the way). With no reachable viewpoint: quarter turns in
// place, then a request to rebuild the map (rebuild_map_when_stuck) and the
// global frontier route (AgentView::route_to_frontier).

#include <deque>
#include <map>
#include <optional>
#include <utility>

#include "fpx/explorer/planning/exploration_planner.hpp"
#include "fpx/explorer/planning/frontier_clusters.hpp"
#include "fpx/explorer/planning/fuel_config.hpp"
#include "fpx/explorer/planning/path_grid.hpp"

namespace fpx::explorer {

class FuelPlanner final : public ExplorationPlanner {
 public:
  /// Throws std::invalid_argument (FuelConfig::validate,
  /// KinematicsConfig::validate) for a bad config. `mav`: the MAV's limits, the tour's time model
  /// (explore() passes the simulator's).
  explicit FuelPlanner(const FuelConfig& config = {}, const KinematicsConfig& mav = {});

  void think(AgentView& view) override;
  Waypoint next(AgentView& view, std::optional<double> max_segment_m) override;
  bool segment_clear(AgentView& view, const Eigen::Vector3d& a, const Eigen::Vector3d& b) override;
  /// The next route from the end of the one in flight once its target
  /// cluster is gone from the frontier (its view taken on the way in).
  std::optional<Waypoint> next_ahead(AgentView& view) override;
  std::vector<Waypoint> legs_ahead(AgentView& view, const Waypoint& from,
                                   std::size_t max_legs) override;
  void apply_correction(const geometry::SE3& C) override;
  PlannerStats stats() const override { return stats_; }
  const FrontierClusters& frontier() const { return clusters_; }
  const FuelConfig& config() const { return config_; }

 private:
  struct Target {
    std::uint64_t cluster = 0;
    Waypoint viewpoint;
    int refusals = 0;            // legs refused on the way to it
    bool route_refused = false;  // the current route ended in a refusal
  };
  // A cached path length between two clusters' representative viewpoints.
  struct PairLength {
    Eigen::Vector2d a, b;
    double length_m = 0.0;
  };

  // The next move before its check (a leg of the route, planned anew if need be).
  Waypoint next_move(AgentView& view, const Waypoint& agent, std::optional<double> max_segment_m);
  void note_position(const Waypoint& agent);
  void update_frontier(AgentView& view);
  void hold_height(AgentView& view, const Waypoint& agent);
  void mark_known_map_changed(const AgentView& view);
  void finish_target();
  bool plan(AgentView& view, const Waypoint& agent);
  // The cell path cut into long straight legs that pass the segment check.
  std::vector<Waypoint> legs(AgentView& view, const PathGrid& grid, const Waypoint& agent,
                             const std::optional<Eigen::Vector2d>& escape,
                             const std::vector<Eigen::Vector2d>& cells, double goal_yaw) const;
  Waypoint fallback(AgentView& view, const Waypoint& agent);
  Waypoint pop_leg(const Waypoint& agent, std::optional<double> max_segment_m);
  // Every move handed to the executor: counted, and its end remembered (handed_out_).
  Waypoint hand_out(const Waypoint& move);
  // Caches the path lengths between the tour's viewpoints that are new or moved.
  void fill_pair_lengths(const PathGrid& grid, const std::vector<const FrontierCluster*>& nodes,
                         const std::vector<Waypoint>& views);
  double pair_length(const FrontierCluster& a, const FrontierCluster& b) const;

  FuelConfig config_;
  KinematicsConfig mav_;
  FrontierClusters clusters_;
  std::optional<double> flight_z_;            // the slice height [m], agent frame
  std::optional<double> height_above_floor_;  // flight_z_ over the first floor seen [m]
  Eigen::AlignedBox2d changed_;               // the agent's path since the last update [m]
  Eigen::AlignedBox2d mapped_;                // every region the frontier updates looked at [m]
  std::size_t map_rebuilds_ = 0;              // AgentView::map_rebuilds() at the last update
  std::deque<Waypoint> route_;                // legs still to fly, next first
  std::optional<Target> target_;
  std::optional<Eigen::Vector3d> escape_target_;  // a first leg out of a wall's clearance
  std::optional<Eigen::Vector3d> handed_out_;     // where the last leg handed out ends
  std::map<std::pair<std::uint64_t, std::uint64_t>, PairLength> pair_lengths_;
  int turns_left_ = 0;
  PlannerStats stats_;
};

}  // namespace fpx::explorer
