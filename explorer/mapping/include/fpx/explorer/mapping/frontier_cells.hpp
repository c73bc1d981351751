#pragma once
// Frontier cells (Yamauchi 1997) on a horizontal slice of the agent's own
// voxel map: known-free voxels with an unknown voxel among their four
// horizontal face neighbours. What a frontier planner steers towards.

#include <Eigen/Core>
#include <vector>

#include "fpx/explorer/mapping/voxel_map.hpp"

namespace fpx::explorer {

/// The voxel centres of the frontier cells in the slice through
/// `centre.z()`, within `radius_m` [m] of `centre` horizontally, in row-major
/// order of the voxel grid (y, then x ascending).
std::vector<Eigen::Vector3d> frontier_cells(const VoxelMap& map, const Eigen::Vector3d& centre,
                                            double radius_m);

}  // namespace fpx::explorer
