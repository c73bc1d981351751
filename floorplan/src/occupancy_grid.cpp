#include "fpx/floorplan/occupancy_grid.hpp"

#include <algorithm>
#include <cmath>

namespace fpx::floorplan {

Eigen::Vector2d OccupancyGrid::corner_to_world(double u, double v) const {
  // map_server: origin is the pose of the lower-left corner; yaw rotates the map about it.
  const double c = std::cos(origin.z()), s = std::sin(origin.z());
  const double x = u * resolution_m, y = v * resolution_m;
  return {origin.x() + c * x - s * y, origin.y() + s * x + c * y};
}

Eigen::Vector2i OccupancyGrid::world_to_cell(const Eigen::Vector2d& p) const {
  const double c = std::cos(origin.z()), s = std::sin(origin.z());
  const double dx = p.x() - origin.x(), dy = p.y() - origin.y();
  const double u = (c * dx + s * dy) / resolution_m, v = (-s * dx + c * dy) / resolution_m;
  const int x = int(std::floor(u)), y = int(std::floor(v));
  if (x < 0 || y < 0 || x >= width || y >= height) return {-1, -1};
  return {x, y};
}

std::size_t OccupancyGrid::count(std::int8_t value) const {
  return std::size_t(std::count(data.begin(), data.end(), value));
}

}  // namespace fpx::floorplan
