#pragma once
// A horizontal slice of the agent's voxel map at the flight height, as a grid
// of passable cells (the rule of frontier_route.hpp: known free at z and
// vertical_clearance above and below, nothing blocked or unknown within the
// clearance, the obstacle memory's points blocked), with the path searches of
// the FUEL planner on it: line of sight, a Dijkstra distance field and the
// shortest path length between two points (8-connected, octile steps).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <vector>

#include "fpx/explorer/mapping/obstacle_memory.hpp"
#include "fpx/explorer/mapping/voxel_map.hpp"

namespace fpx::explorer {

struct PathGridConfig {
  double clearance_m = 0.4;           ///< passable cells keep this from blocked/unknown ones [m]
  double vertical_clearance_m = 0.3;  ///< and are free this far above and below [m]
};

/// Distances from one source over the passable cells [m]; infinity: unreachable.
struct DistanceField {
  std::vector<float> distance_m;
  std::vector<std::int32_t> parent;  ///< -1: not reached; the source is its own parent
};

class PathGrid {
 public:
  /// The cells of the voxels whose centres lie in `bounds` (agent frame [m]) at height z [m].
  PathGrid(const VoxelMap& map, const ObstacleMemory* obstacles, const Eigen::AlignedBox2d& bounds,
           double z_m, const PathGridConfig& config);

  double z() const { return z_; }
  bool passable(const Eigen::Vector2d& p) const;
  /// Every cell the segment a -> b touches is passable.
  bool line_of_sight(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;
  /// The centre of the passable cell nearest p within radius_m, if any.
  std::optional<Eigen::Vector2d> nearest_passable(const Eigen::Vector2d& p, double radius_m) const;
  /// Dijkstra from p's cell (none reached when it is not passable).
  DistanceField distances_from(const Eigen::Vector2d& p) const;
  /// The field's distance to p [m] (infinity: unreachable or outside the grid).
  double distance(const DistanceField& field, const Eigen::Vector2d& p) const;
  /// The cell centres from the field's source to p (empty: unreachable).
  std::vector<Eigen::Vector2d> path(const DistanceField& field, const Eigen::Vector2d& p) const;
  /// Straight-line length when in line of sight, else the grid path length (A*) [m].
  double path_length(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;

 private:
  std::optional<std::int32_t> index(const Eigen::Vector2d& p) const;
  Eigen::Vector2d centre(std::int32_t k) const;
  void mark_passable(const VoxelMap& map, const ObstacleMemory* obstacles);

  double h_;
  double z_;
  long ix0_, iy0_;
  int nx_, ny_;
  PathGridConfig config_;
  std::vector<std::uint8_t> passable_;
};

}  // namespace fpx::explorer
