#pragma once
// Grid coverage, for comparison with the exact method: the free region is
// rasterized (a cell is free when its centre is in the free region) and, per
// pose, a cell counts as seen when its centre is within range and FOV and the
// integer Bresenham line from the pose's cell to it runs through free cells
// only (as ipa_coverage_planning counts pixels). A wall cell (a blocked cell
// 4-adjacent to a free one) is seen when the line up to it is free, or free
// and then only wall cells (grazing along the wall face it belongs to).

#include <vector>

#include "fpx/coverage/coverage_sampling.hpp"
#include "fpx/coverage/coverage_sensor.hpp"
#include "fpx/floorplan/plan.hpp"

namespace fpx::coverage {

struct GridCoverageConfig {
  CoverageSensor sensor;  // range, FOV, mount yaw (chord error unused)
  double cell_m = 0.05;   // grid cell size [m]
};

struct GridCoverageResult {
  std::size_t free_cells = 0;
  std::size_t seen_cells = 0;
  std::size_t wall_cells = 0;
  std::size_t seen_wall_cells = 0;
  std::size_t poses_outside = 0;  // pose cell not free
  double free_area_m2 = 0.0;      // free_cells * cell^2
  double seen_area_m2 = 0.0;      // seen_cells * cell^2
  double area_fraction = 0.0;     // seen_cells / free_cells
  double wall_fraction = 0.0;     // seen_wall_cells / wall_cells
};

/// Throws std::invalid_argument on a bad config.
GridCoverageResult compute_grid_coverage(const floorplan::Plan& plan,
                                         const std::vector<PoseSample>& samples,
                                         const GridCoverageConfig& config);

}  // namespace fpx::coverage
