#pragma once
// The cells of a square grid that a segment crosses, in order: the 2D grid
// traversal of Amanatides & Woo (1987). Each cell is visited once, a cell
// step per border crossed, without sampling.

#include <Eigen/Core>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace fpx::geometry {

/// Calls visit(column, row) for every cell of the grid with lower corner
/// `origin` and square cells of `cell_m` [m] that the segment a -> b crosses,
/// from a's cell to b's, until visit returns false. Cell (c, r) covers
/// [origin + (c, r) cell_m, origin + (c + 1, r + 1) cell_m). Through a grid
/// corner the walk steps along x first, so it visits one of the two diagonal
/// neighbours. Returns false when visit stopped the walk.
template <class Visit>
bool walk_grid_segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                       const Eigen::Vector2d& origin, double cell_m, Visit&& visit) {
  // In cell units: p(t) = fa + t (fb - fa), t in [0, 1].
  const Eigen::Vector2d fa = (a - origin) / cell_m, fb = (b - origin) / cell_m;
  int c = static_cast<int>(std::floor(fa.x())), r = static_cast<int>(std::floor(fa.y()));
  const int c_end = static_cast<int>(std::floor(fb.x()));
  const int r_end = static_cast<int>(std::floor(fb.y()));
  const double dx = fb.x() - fa.x(), dy = fb.y() - fa.y();
  constexpr double kNever = std::numeric_limits<double>::infinity();
  const int step_c = dx > 0.0 ? 1 : -1, step_r = dy > 0.0 ? 1 : -1;
  // t of the next vertical (horizontal) border, and t per cell along x (y).
  double t_c = dx != 0.0 ? ((c + (dx > 0.0 ? 1 : 0)) - fa.x()) / dx : kNever;
  double t_r = dy != 0.0 ? ((r + (dy > 0.0 ? 1 : 0)) - fa.y()) / dy : kNever;
  const double dt_c = dx != 0.0 ? 1.0 / std::abs(dx) : kNever;
  const double dt_r = dy != 0.0 ? 1.0 / std::abs(dy) : kNever;
  // The step count fixes the end cell whatever the rounding of the t's.
  int steps_c = std::abs(c_end - c), steps_r = std::abs(r_end - r);
  if (!visit(c, r)) return false;
  while (steps_c + steps_r > 0) {
    if (steps_r == 0 || (steps_c > 0 && t_c <= t_r)) {
      c += step_c;
      t_c += dt_c;
      --steps_c;
    } else {
      r += step_r;
      t_r += dt_r;
      --steps_r;
    }
    if (!visit(c, r)) return false;
  }
  return true;
}

}  // namespace fpx::geometry
