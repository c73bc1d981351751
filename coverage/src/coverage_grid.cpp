#include "fpx/coverage/coverage_grid.hpp"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "coverage_raster.hpp"

namespace fpx::coverage {

namespace {

enum Cell : std::uint8_t { kBlocked = 0, kFree = 1, kWall = 2 };

// Integer Bresenham from a to b over the cells before b. Free targets need
// every cell free. A wall target may also be reached along its own wall face:
// once the line enters wall cells it must stay in wall cells (a line grazing
// a wall runs along the row of wall cells before the cell it aims at; leaving
// them for free space again would mean it crossed an obstacle corner).
bool line_reaches(const std::vector<std::uint8_t>& cells, int cols, int x0, int y0, int x1, int y1,
                  bool wall_target) {
  const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
  const int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
  int err = dx + dy;
  int x = x0, y = y0;
  bool on_wall = false;
  while (x != x1 || y != y1) {
    const std::uint8_t c = cells[static_cast<std::size_t>(y) * cols + x];
    if (c == kBlocked || (c == kFree && on_wall) || (c == kWall && !wall_target)) return false;
    on_wall = c == kWall;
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
  return true;
}

}  // namespace

GridCoverageResult compute_grid_coverage(const floorplan::Plan& plan,
                                         const std::vector<PoseSample>& samples,
                                         const GridCoverageConfig& config) {
  check_coverage_sensor(config.sensor);
  if (!(config.cell_m > 0.0)) throw std::invalid_argument("grid cell size must be > 0");
  const detail::GridFrame f =
      detail::frame_around(geometry::bounding_box(plan.free), config.cell_m, 2);
  const std::size_t n = static_cast<std::size_t>(f.cols) * f.rows;
  std::vector<std::uint8_t> free(n, 0), wall(n, 0), seen(n, 0), cells(n, kBlocked);
  std::vector<const geometry::Ring*> rings{&plan.free.outer};
  for (const auto& h : plan.free.holes) rings.push_back(&h);
  detail::fill_rings(f, rings, [&](int row, int c0, int c1) {
    std::fill_n(free.begin() + static_cast<std::ptrdiff_t>(row) * f.cols + c0, c1 - c0, 1);
  });
  GridCoverageResult result;
  for (int y = 1; y + 1 < f.rows; ++y)
    for (int x = 1; x + 1 < f.cols; ++x) {
      const std::size_t k = static_cast<std::size_t>(y) * f.cols + x;
      if (free[k]) {
        ++result.free_cells;
        continue;
      }
      wall[k] = free[k - 1] || free[k + 1] || free[k - f.cols] || free[k + f.cols];
      result.wall_cells += wall[k];
    }

  for (std::size_t k = 0; k < n; ++k) cells[k] = free[k] ? kFree : wall[k] ? kWall : kBlocked;
  const double range = config.sensor.range_m;
  const double half_fov = 0.5 * config.sensor.fov_rad;
  const bool all_around = config.sensor.fov_rad >= 2.0 * std::numbers::pi;
  const int reach = static_cast<int>(std::ceil(range / f.cell_m)) + 1;
  for (const PoseSample& s : samples) {
    const int px = static_cast<int>(std::floor((s.position.x() - f.origin.x()) / f.cell_m));
    const int py = static_cast<int>(std::floor((s.position.y() - f.origin.y()) / f.cell_m));
    if (px < 0 || py < 0 || px >= f.cols || py >= f.rows ||
        !free[static_cast<std::size_t>(py) * f.cols + px]) {
      ++result.poses_outside;
      continue;
    }
    const double heading = s.yaw_rad + config.sensor.mount_yaw_rad;
    for (int y = std::max(0, py - reach); y <= std::min(f.rows - 1, py + reach); ++y)
      for (int x = std::max(0, px - reach); x <= std::min(f.cols - 1, px + reach); ++x) {
        const std::size_t k = static_cast<std::size_t>(y) * f.cols + x;
        if (seen[k] || (!free[k] && !wall[k])) continue;
        const geometry::Point2 d = f.centre(x, y) - s.position;
        if (d.norm() > range) continue;
        if (!all_around && (x != px || y != py) &&
            std::abs(std::remainder(std::atan2(d.y(), d.x()) - heading, 2.0 * std::numbers::pi)) >
                half_fov)
          continue;
        if (line_reaches(cells, f.cols, px, py, x, y, wall[k])) seen[k] = 1;
      }
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (!seen[k]) continue;
    if (free[k]) ++result.seen_cells;
    if (wall[k]) ++result.seen_wall_cells;
  }
  const double cell_area = f.cell_m * f.cell_m;
  result.free_area_m2 = result.free_cells * cell_area;
  result.seen_area_m2 = result.seen_cells * cell_area;
  result.area_fraction =
      result.free_cells ? static_cast<double>(result.seen_cells) / result.free_cells : 0.0;
  result.wall_fraction =
      result.wall_cells ? static_cast<double>(result.seen_wall_cells) / result.wall_cells : 0.0;
  return result;
}

}  // namespace fpx::coverage
