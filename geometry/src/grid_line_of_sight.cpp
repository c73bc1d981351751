#include "fpx/geometry/grid_line_of_sight.hpp"

#include <algorithm>
#include <cstdlib>
#include <tuple>

namespace fpx::geometry {

namespace {

// Classic all-octant integer Bresenham with error term
// err = dx - |dy| (twice the signed distance scaled by 2 dx dy, kept integer).
// Always traced from the lexicographically smaller end so that ties are broken
// identically for (a, b) and (b, a); `visit(x, y)` returns false to stop.
template <class Visit>
bool trace(int x0, int y0, int x1, int y1, Visit&& visit) {
  const bool reversed = std::tie(x1, y1) < std::tie(x0, y0);
  if (reversed) {
    std::swap(x0, x1);
    std::swap(y0, y1);
  }
  const int dx = std::abs(x1 - x0);
  const int dy = -std::abs(y1 - y0);
  const int sx = x0 < x1 ? 1 : -1;
  const int sy = y0 < y1 ? 1 : -1;
  int err = dx + dy;
  for (int x = x0, y = y0;;) {
    if (!visit(x, y)) return false;
    if (x == x1 && y == y1) return true;
    const int e2 = 2 * err;
    if (e2 >= dy) {
      err += dy;
      x += sx;
    }
    if (e2 <= dx) {
      err += dx;
      y += sy;
    }
  }
}

}  // namespace

std::vector<GridCell> bresenham_cells(int x0, int y0, int x1, int y1) {
  std::vector<GridCell> cells;
  cells.reserve(static_cast<std::size_t>(std::max(std::abs(x1 - x0), std::abs(y1 - y0))) + 1);
  trace(x0, y0, x1, y1, [&](int x, int y) {
    cells.push_back({x, y});
    return true;
  });
  if (std::tie(x1, y1) < std::tie(x0, y0)) std::reverse(cells.begin(), cells.end());
  return cells;
}

bool grid_line_of_sight(const GridView& free_mask, GridCell a, GridCell b) {
  return trace(a.x, a.y, b.x, b.y, [&](int x, int y) { return !free_mask.blocked(x, y); });
}

}  // namespace fpx::geometry
