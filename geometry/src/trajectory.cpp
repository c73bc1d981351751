#include "fpx/geometry/trajectory.hpp"

namespace fpx::geometry {

Eigen::Matrix3Xd Trajectory::positions() const {
  Eigen::Matrix3Xd p(3, static_cast<Eigen::Index>(poses.size()));
  for (std::size_t i = 0; i < poses.size(); ++i)
    p.col(static_cast<Eigen::Index>(i)) = poses[i].translation;
  return p;
}

}  // namespace fpx::geometry
