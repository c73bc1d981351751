#pragma once
// Line of sight on occupancy grids with the integer Bresenham line (the seed
// project's method for plan-graph edges and coverage checks).

#include <cstdint>
#include <vector>

namespace fpx::geometry {

/// A grid cell (column x, row y).
struct GridCell {
  int x = 0;  // column [cells]
  int y = 0;  // row [cells]
  friend bool operator==(const GridCell&, const GridCell&) = default;
};

/// A non-owning row-major view of a grid: cell (x, y) is data[y * width + x],
/// nonzero = blocked. Cells outside the grid count as blocked.
struct GridView {
  int width = 0;                       // columns [cells]
  int height = 0;                      // rows [cells]
  const std::uint8_t* data = nullptr;  // width * height bytes, nonzero = blocked
  bool blocked(int x, int y) const {
    return x < 0 || y < 0 || x >= width || y >= height ||
           data[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                static_cast<std::size_t>(x)] != 0;
  }
};

/// All cells of the classic integer Bresenham line from (x0, y0) to (x1, y1),
/// both ends included, in order from the first to the second end:
/// max(|dx|, |dy|) + 1 cells, one per step of the major axis, each within half
/// a cell of the true line on the minor axis. Ties (the true line exactly half
/// way between two cells) are broken the same way whichever end the line is
/// traced from, so bresenham_cells(b, a) is the reverse of bresenham_cells(a, b).
std::vector<GridCell> bresenham_cells(int x0, int y0, int x1, int y1);

/// True when every cell of the Bresenham line from a to b (ends included) is
/// free. Symmetric in a and b.
bool grid_line_of_sight(const GridView& free_mask, GridCell a, GridCell b);

}  // namespace fpx::geometry
