#include "coverage_raster.hpp"

#include <algorithm>
#include <cmath>

namespace fpx::coverage::detail {

GridFrame frame_around(const Eigen::AlignedBox2d& box, double cell_m, int margin_cells) {
  GridFrame f;
  f.cell_m = cell_m;
  f.origin = box.min() - geometry::Point2::Constant(margin_cells * cell_m);
  const geometry::Point2 size = box.max() - box.min();
  f.cols = static_cast<int>(std::ceil(size.x() / cell_m)) + 2 * margin_cells;
  f.rows = static_cast<int>(std::ceil(size.y() / cell_m)) + 2 * margin_cells;
  f.cols = std::max(f.cols, 1);
  f.rows = std::max(f.rows, 1);
  return f;
}

void fill_rings(const GridFrame& frame, const std::vector<const geometry::Ring*>& rings,
                const std::function<void(int row, int col_begin, int col_end)>& run) {
  double ymin = INFINITY, ymax = -INFINITY;
  for (const auto* r : rings)
    for (const auto& p : r->points) {
      ymin = std::min(ymin, p.y());
      ymax = std::max(ymax, p.y());
    }
  if (!(ymin <= ymax)) return;
  const double c = frame.cell_m;
  // Rows whose centre y = oy + (row + 1/2) c lies in [ymin, ymax].
  const int r0 = std::max(0, static_cast<int>(std::ceil((ymin - frame.origin.y()) / c - 0.5)));
  const int r1 =
      std::min(frame.rows - 1, static_cast<int>(std::floor((ymax - frame.origin.y()) / c - 0.5)));
  std::vector<double> xs;
  for (int row = r0; row <= r1; ++row) {
    const double y = frame.origin.y() + (row + 0.5) * c;
    xs.clear();
    for (const auto* r : rings) {
      const auto& pts = r->points;
      for (std::size_t i = 0; i < pts.size(); ++i) {
        const geometry::Point2& p = pts[i];
        const geometry::Point2& q = pts[(i + 1) % pts.size()];
        // Half-open rule: an edge counts when y is in [min y, max y).
        if ((p.y() <= y) != (q.y() <= y))
          xs.push_back(p.x() + (y - p.y()) * (q.x() - p.x()) / (q.y() - p.y()));
      }
    }
    std::sort(xs.begin(), xs.end());
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
      // Columns whose centre x lies in [xs[k], xs[k+1]).
      const int c0 = std::max(0, static_cast<int>(std::ceil((xs[k] - frame.origin.x()) / c - 0.5)));
      const int c1 = std::min(
          frame.cols, static_cast<int>(std::ceil((xs[k + 1] - frame.origin.x()) / c - 0.5)));
      if (c0 < c1) run(row, c0, c1);
    }
  }
}

}  // namespace fpx::coverage::detail
