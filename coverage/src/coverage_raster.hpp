#pragma once
// Scanline fill of rings on a regular grid: which cell centres lie inside the
// even-odd union of a set of rings (a polygon with holes, or the disjoint
// pieces of one visibility polygon).

#include <functional>
#include <vector>

#include "fpx/geometry/polygon.hpp"

namespace fpx::coverage::detail {

struct GridFrame {
  geometry::Point2 origin{0.0, 0.0};  // lower-left corner of cell (0, 0) [m]
  double cell_m = 0.1;                // [m]
  int cols = 0;
  int rows = 0;
  geometry::Point2 centre(int col, int row) const {
    return {origin.x() + (col + 0.5) * cell_m, origin.y() + (row + 0.5) * cell_m};
  }
};

/// A frame covering `box` plus `margin_cells` cells on every side.
GridFrame frame_around(const Eigen::AlignedBox2d& box, double cell_m, int margin_cells);

/// Calls run(row, col_begin, col_end) for each maximal run of cells whose
/// centre is inside (even-odd rule; a centre exactly on an edge may go either way).
void fill_rings(const GridFrame& frame, const std::vector<const geometry::Ring*>& rings,
                const std::function<void(int row, int col_begin, int col_end)>& run);

}  // namespace fpx::coverage::detail
