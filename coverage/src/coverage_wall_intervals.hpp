#pragma once
// Seen portions of the walls. A wall point is seen by a pose when it lies on
// the boundary of that pose's clipped visibility polygon: the polygon edges
// that run along a wall segment mark the interval [t0, t1] of that segment
// (t = arc length from its first end). Each wall keeps a sorted list of
// disjoint seen intervals, so the seen length is exact up to double rounding.

#include <utility>
#include <vector>

#include "fpx/geometry/polygon.hpp"

namespace fpx::coverage::detail {

class WallIntervals {
 public:
  explicit WallIntervals(std::vector<geometry::Segment2> walls);

  /// Indices of the walls within `range` of `viewpoint` (candidates for one pose).
  std::vector<std::size_t> near(const geometry::Point2& viewpoint, double range) const;

  /// Marks the wall portions covered by edges of `piece` among `candidates`;
  /// returns the newly seen length [m].
  double add(const geometry::Ring& piece, const std::vector<std::size_t>& candidates);

  double total_length() const { return total_; }
  double seen_length() const { return seen_; }
  std::vector<geometry::Segment2> seen_segments() const;
  /// The complement: wall portions no pose saw.
  std::vector<geometry::Segment2> unseen_segments() const;

 private:
  double mark(std::size_t wall, double t0, double t1);

  struct Wall {
    geometry::Segment2 segment;
    geometry::Point2 direction;  // unit
    double length = 0.0;
    std::vector<std::pair<double, double>> seen;  // sorted, disjoint [m along the wall]
  };
  std::vector<Wall> walls_;
  double total_ = 0.0;
  double seen_ = 0.0;
};

}  // namespace fpx::coverage::detail
