#pragma once
// Exact coverage of a plan along a trajectory: range/FOV-limited CGAL
// visibility polygons at every pose sample, unioned exactly (Epeck
// Polygon_set_2). Gives the seen free area, the seen wall length (portions of
// boundary edges that lie on the boundary of some clipped visibility polygon),
// both against time and distance, the unseen regions and a heat map.

#include <cstdint>
#include <functional>
#include <vector>

#include "fpx/coverage/coverage_sampling.hpp"
#include "fpx/coverage/coverage_sensor.hpp"
#include "fpx/floorplan/plan.hpp"

namespace fpx::coverage {

struct CoverageConfig {
  CoverageSensor sensor;             // range, FOV, mount yaw
  double min_unseen_area_m2 = 0.05;  // unseen regions smaller than this are not listed [m^2]
  double heat_cell_m = 0.1;          // heat map cell size [m]; <= 0: no heat map
  double tile_m = 4.0;  // the exact union is kept in square tiles of this size [m] (speed only)
  std::function<void(std::size_t done, std::size_t total)>
      progress;  // called after each sample; may be empty
};

/// Coverage after one pose sample.
struct CoverageSample {
  double t_s = 0.0;            // [s]
  double distance_m = 0.0;     // path length so far [m]
  double area_fraction = 0.0;  // seen free area / free area, cumulative
  double wall_fraction = 0.0;  // seen wall length / wall length, cumulative
  bool inside = true;          // the pose lies in the closed free region (else it saw nothing)
};

struct UnseenRegion {
  geometry::PolygonWithHoles polygon;  // [m]
  double area_m2 = 0.0;
  geometry::Point2 centroid{0.0, 0.0};  // area centroid [m]
};

/// How often each cell centre was seen. Row-major, row 0 at the bottom.
struct HeatMap {
  geometry::Point2 origin{0.0, 0.0};  // lower-left corner of cell (0, 0) [m]
  double cell_m = 0.0;                // [m]
  int cols = 0;
  int rows = 0;
  std::vector<std::uint32_t> counts;  // pose samples that saw the cell centre
  std::vector<std::uint8_t> free;     // 1 when the cell centre lies in the free region
  std::uint32_t max_count() const;
};

struct CoverageResult {
  double free_area_m2 = 0.0;
  double seen_area_m2 = 0.0;
  double area_fraction = 0.0;
  double wall_length_m = 0.0;  // boundary length of the free region (outer + holes) [m]
  double seen_wall_length_m = 0.0;
  double wall_fraction = 0.0;
  double path_length_m = 0.0;
  double duration_s = 0.0;
  std::size_t poses_outside = 0;        // samples outside the free region (they see nothing)
  std::vector<CoverageSample> samples;  // one per pose sample, in order
  std::vector<geometry::PolygonWithHoles> seen;  // the seen region (exact union, rounded) [m]
  std::vector<geometry::Segment2> seen_walls;    // seen portions of the walls [m]
  std::vector<geometry::Segment2> unseen_walls;  // the rest of the walls [m]
  std::vector<UnseenRegion> unseen_regions;      // largest first, >= min_unseen_area_m2
  HeatMap heat;
};

/// Throws std::invalid_argument on a bad config or an invalid plan.
CoverageResult compute_coverage(const floorplan::Plan& plan, const std::vector<PoseSample>& samples,
                                const CoverageConfig& config);

}  // namespace fpx::coverage
