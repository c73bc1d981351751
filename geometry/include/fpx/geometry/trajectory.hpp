#pragma once
// A timestamped sequence of poses (body to world), as read from TUM, KITTI or
// EuRoC files or produced by a simulation run.

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "fpx/geometry/se3.hpp"

namespace fpx::geometry {

struct Trajectory {
  std::vector<double> stamps;  ///< [s]; readers guarantee strictly increasing
  std::vector<SE3> poses;      ///< body-to-world poses, one per stamp

  std::size_t size() const { return poses.size(); }
  bool empty() const { return poses.empty(); }
  void push_back(double stamp, const SE3& pose) {
    stamps.push_back(stamp);
    poses.push_back(pose);
  }
  /// Positions as the columns of a 3 x N matrix [m].
  Eigen::Matrix3Xd positions() const;
};

}  // namespace fpx::geometry
