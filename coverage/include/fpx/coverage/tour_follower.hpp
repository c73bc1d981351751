#pragma once
// Follows a tour of vertices (e.g. a coverage route's viewpoints) for a
// planner: which vertex to head for next, with re-targeting when the agent
// strays or reaches vertices out of order.

#include <cstddef>
#include <optional>
#include <vector>

#include "fpx/geometry/polygon.hpp"

namespace fpx::coverage {

struct TourFollowerConfig {
  double reach_radius_m = 1.5;        ///< a vertex within this distance counts as visited [m]
  double retarget_distance_m = 10.0;  ///< farther than this from the target: nearest unvisited [m]
};

class TourFollower {
 public:
  /// Starts at the first vertex of `tour`.
  explicit TourFollower(std::vector<geometry::Point2> tour, const TourFollowerConfig& config = {});

  /// Marks every unvisited vertex within reach_radius_m of `position` visited,
  /// then picks the target: the current one while it is unvisited and within
  /// retarget_distance_m; else, when it was reached, the next unvisited vertex
  /// in tour order unless that one is farther than retarget_distance_m; in all
  /// other cases the nearest unvisited vertex (ties to the lower index).
  /// Returns the target, or nullopt when done().
  std::optional<geometry::Point2> update(const geometry::Point2& position);

  /// Distance from `point` to the current target [m]; 0 when done().
  double distance_to_target(const geometry::Point2& point) const;

  bool done() const { return remaining_ == 0; }
  /// Index of the current target in the tour; nullopt when done().
  std::optional<std::size_t> target_index() const;
  std::optional<geometry::Point2> target() const;
  bool visited(std::size_t index) const { return visited_.at(index); }
  std::size_t remaining() const { return remaining_; }
  const std::vector<geometry::Point2>& tour() const { return tour_; }

 private:
  std::size_t nearest_unvisited(const geometry::Point2& position) const;

  std::vector<geometry::Point2> tour_;
  TourFollowerConfig config_;
  std::vector<bool> visited_;
  std::size_t target_ = 0;
  std::size_t remaining_ = 0;
};

}  // namespace fpx::coverage
