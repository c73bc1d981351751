#pragma once
// The clearance check every planned move passes before it is flown: the
// segment and two copies offset sideways by the clearance run through known
// free voxels of the agent's own map, the end keeps the clearance ahead, and
// no point of the short-term obstacle memory lies within the clearance.

#include <Eigen/Core>

#include "fpx/explorer/mapping/obstacle_memory.hpp"
#include "fpx/explorer/mapping/voxel_map.hpp"

namespace fpx::explorer {

/// Whether a -> b keeps `clearance_m` [m] in `map` (unknown counts as blocked)
/// and from `obstacles` (may be null). The side copies start one clearance
/// along the segment, so an agent already near a wall may move away from it.
bool segment_keeps_clearance(const VoxelMap& map, const ObstacleMemory* obstacles,
                             const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                             double clearance_m);

}  // namespace fpx::explorer
