#pragma once
// Evaluation side: how much of the plan's free area the camera has observed.
// The plan is rasterized (cell centres inside the free region); each depth
// ray marks every cell its horizontal projection crosses (a grid traversal,
// geometry/grid_ray.hpp) from the camera up to its hit (or the camera range
// when it has no return); a return above the floor marks the wall cell it
// lands on (wall cells: blocked cells next to a free one), which gives the
// observed fraction of the wall length. Ground truth in, a coverage curve
// out; no agent reads it.

#include <cstdint>
#include <vector>

#include "fpx/floorplan/plan.hpp"
#include "fpx/render/depth_camera.hpp"

namespace fpx::explorer {

class ObservedArea {
 public:
  /// `cell_m` > 0; `stride` keeps every stride-th pixel in u and v.
  ObservedArea(const floorplan::Plan& plan, double cell_m = 0.1, int stride = 2);
  void add_scan(const geometry::SE3& T_W_C, const render::DepthImage& image,
                const render::DepthCamera& camera);
  double fraction() const;       ///< observed free cells / free cells [-]
  double wall_fraction() const;  ///< observed wall cells / wall cells [-]
  std::size_t free_cells() const { return free_cells_; }
  std::size_t wall_cells() const { return wall_cells_; }

 private:
  Eigen::Vector2d origin_;
  double cell_;
  int stride_;
  int cols_ = 0, rows_ = 0;
  enum : std::uint8_t { kBlocked, kFreeUnseen, kFreeSeen, kWallUnseen, kWallSeen };
  static constexpr double kFloorBand = 0.1;  // returns below this height are floor [m]
  std::vector<std::uint8_t> state_;
  std::size_t free_cells_ = 0, seen_cells_ = 0, wall_cells_ = 0, seen_wall_cells_ = 0;
};

}  // namespace fpx::explorer
