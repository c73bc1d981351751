#include "fpx/explorer/mapping/segment_check.hpp"

namespace fpx::explorer {

bool segment_keeps_clearance(const VoxelMap& map, const ObstacleMemory* obstacles,
                             const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                             double clearance_m) {
  if (!map.segment_free(a, b)) return false;
  const Eigen::Vector3d d = b - a;
  const double length = d.norm();
  if (length > clearance_m) {
    Eigen::Vector3d side = Eigen::Vector3d::UnitZ().cross(d);
    if (side.norm() < 1e-9) side = Eigen::Vector3d::UnitX();
    side = clearance_m * side.normalized();
    const Eigen::Vector3d a_off = a + clearance_m / length * d;
    for (const Eigen::Vector3d& o : {side, Eigen::Vector3d(-side)})
      if (!map.segment_free(a_off + o, b + o)) return false;
  }
  if (length > 1e-9 && !map.segment_free(b, b + clearance_m / length * d)) return false;
  return !obstacles || obstacles->clear(a, b, clearance_m);
}

}  // namespace fpx::explorer
