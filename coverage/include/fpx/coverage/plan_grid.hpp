#pragma once
// The plan rasterized to an occupancy grid with a wall clearance (the seed
// project's representation for its random-sample plan graph).

#include <cstdint>
#include <vector>

#include "fpx/floorplan/plan.hpp"
#include "fpx/geometry/grid_line_of_sight.hpp"

namespace fpx::coverage {

struct PlanGridConfig {
  double resolution_m = 0.1;  ///< cell size [m]
  /// Cells whose centre is closer than this to a wall (any boundary edge of the
  /// plan's free region) are blocked [m].
  double clearance_m = 0.3;
  /// Obstacle footprints (plan.obstacles) are blocked too, with the same
  /// clearance; false leaves them free but marked in `obstacle` (a MAV flies over).
  bool block_obstacles = true;
};

/// Row-major grid; cell (x, y) has its centre at origin + resolution * (x + 0.5, y + 0.5).
struct PlanGrid {
  geometry::Point2 origin{0.0, 0.0};   ///< lower-left corner of cell (0, 0) [m]
  double resolution_m = 0.1;           ///< cell size [m]
  int width = 0;                       ///< columns [cells]
  int height = 0;                      ///< rows [cells]
  std::vector<std::uint8_t> blocked;   ///< 1 = outside free space, too close to a wall, or obstacle
  std::vector<std::uint8_t> obstacle;  ///< 1 = centre inside an obstacle footprint

  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(x);
  }
  bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  /// The cell containing p (may be outside the grid).
  geometry::GridCell cell_of(const geometry::Point2& p) const;
  geometry::Point2 center(const geometry::GridCell& c) const;
  geometry::GridView view() const { return {width, height, blocked.data()}; }
  std::size_t free_cells() const;
};

/// Rasterizes `plan.free` (cell centres, even-odd rule over all rings) and
/// blocks cells within `clearance_m` of a boundary edge (exact point-segment
/// distance). Throws std::invalid_argument on a non-positive resolution.
PlanGrid rasterize_plan(const floorplan::Plan& plan, const PlanGridConfig& config = {});

}  // namespace fpx::coverage
