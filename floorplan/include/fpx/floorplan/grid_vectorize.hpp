#pragma once
// Occupancy grid -> free-space polygons with holes.
//
// The boundary follows cell edges exactly (not cell centres), so an
// unsimplified region has the area of its free cells: where two free cells
// touch only at a corner, both stay, and the corner is cut by a chamfer of
// 1e-3 cells so no ring touches itself or another (area error 1e-6 cells per
// contact). OpenCV's
// contour tracing with hierarchy finds the outer boundaries and holes; the
// simplification then replaces runs of staircase vertices by chords on their
// free side only (obstacles may grow by up to the tolerance, never shrink: no
// occupied cell is ever inside the free region).

#include <cstddef>
#include <vector>

#include "fpx/floorplan/occupancy_grid.hpp"
#include "fpx/geometry/polygon.hpp"

namespace fpx::floorplan {

struct GridVectorizeConfig {
  bool unknown_is_free = false;        ///< unknown cells (-1) count as free; default: obstacles
  int occupied_min_value = 50;         ///< cells with value >= this are obstacles [0..100]
  double simplify_tolerance_m = 0.05;  ///< max boundary deviation after simplification, free side
                                       ///< only [m]; 0 keeps cell edges
  /// Free passages narrower than this are closed before tracing: a
  /// morphological opening of the free cells with a disc of this diameter
  /// (a disc kernel of round(d / resolution) cells, at least 2).
  /// Removes the slits and one-cell strips that SLAM maps leave inside
  /// clutter and along the map border, which no sensor can look into. [m]; 0 = off
  double min_passage_width_m = 0.0;
};

struct GridRegions {
  std::vector<geometry::PolygonWithHoles>
      regions;                           ///< every free region (4-connected), largest first
  std::size_t free_cells = 0;            ///< cells classified free before vectorization
  std::size_t diagonal_contacts = 0;     ///< corners where free cells touch only diagonally
  std::size_t narrow_cells_removed = 0;  ///< free cells closed by min_passage_width_m
};

/// Throws InputError(grid_file, ...) when the grid has no free cell.
GridRegions vectorize_grid(const OccupancyGrid& grid, const GridVectorizeConfig& config,
                           const std::string& grid_file);

}  // namespace fpx::floorplan
