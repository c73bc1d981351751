#pragma once
// An occupancy grid as ROS map_server delivers it: row-major, the LOWER-LEFT
// cell first, values 0 (free) .. 100 (occupied), -1 unknown.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace fpx::floorplan {

struct OccupancyGrid {
  int width = 0;               ///< cells along x
  int height = 0;              ///< cells along y
  double resolution_m = 0.05;  ///< cell size [m]
  Eigen::Vector3d origin{0.0, 0.0,
                         0.0};    ///< pose of the lower-left cell's corner: x [m], y [m], yaw [rad]
  std::vector<std::int8_t> data;  ///< width*height values, row 0 is the bottom row

  static constexpr std::int8_t kFree = 0;
  static constexpr std::int8_t kOccupied = 100;
  static constexpr std::int8_t kUnknown = -1;

  std::int8_t at(int x, int y) const { return data[std::size_t(y) * width + x]; }
  std::int8_t& at(int x, int y) { return data[std::size_t(y) * width + x]; }
  /// World coordinates of grid-corner coordinates (u, v) in cells (u = x index, v = y index).
  Eigen::Vector2d corner_to_world(double u, double v) const;
  /// World coordinates of the centre of cell (x, y).
  Eigen::Vector2d cell_center(int x, int y) const { return corner_to_world(x + 0.5, y + 0.5); }
  /// Cell holding world point p, or (-1,-1) when outside.
  Eigen::Vector2i world_to_cell(const Eigen::Vector2d& p) const;
  std::size_t count(std::int8_t value) const;
};

}  // namespace fpx::floorplan
