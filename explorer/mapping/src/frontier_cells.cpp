#include "fpx/explorer/mapping/frontier_cells.hpp"

#include <cmath>

namespace fpx::explorer {

std::vector<Eigen::Vector3d> frontier_cells(const VoxelMap& map, const Eigen::Vector3d& centre,
                                            double radius_m) {
  const double res = map.config().resolution_m;
  // OctoMap's voxel centres lie at (k + 1/2) res.
  const auto index = [res](double v) { return static_cast<long>(std::floor(v / res)); };
  const auto centre_of = [res](long k) { return (static_cast<double>(k) + 0.5) * res; };
  const double z = centre_of(index(centre.z()));
  const long x0 = index(centre.x() - radius_m), x1 = index(centre.x() + radius_m);
  const long y0 = index(centre.y() - radius_m), y1 = index(centre.y() + radius_m);
  std::vector<Eigen::Vector3d> out;
  for (long iy = y0; iy <= y1; ++iy) {
    for (long ix = x0; ix <= x1; ++ix) {
      const Eigen::Vector3d p(centre_of(ix), centre_of(iy), z);
      if ((p - centre).head<2>().norm() > radius_m) continue;
      if (map.state(p) != VoxelState::kFree) continue;
      for (const Eigen::Vector3d& step : {Eigen::Vector3d(res, 0, 0), Eigen::Vector3d(-res, 0, 0),
                                          Eigen::Vector3d(0, res, 0), Eigen::Vector3d(0, -res, 0)})
        if (map.state(p + step) == VoxelState::kUnknown) {
          out.push_back(p);
          break;
        }
    }
  }
  return out;
}

}  // namespace fpx::explorer
