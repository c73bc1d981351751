#include "fpx/evaluation/metrics/planar_error.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace fpx::evaluation {

namespace {

double yaw(const geometry::SE3& T) {
  const Eigen::Matrix3d R = T.rotation_matrix();
  return std::atan2(R(1, 0), R(0, 0));
}

}  // namespace

PlanarError planar_error(const geometry::Trajectory& truth, const geometry::Trajectory& estimate) {
  if (truth.size() != estimate.size() || truth.empty())
    throw std::invalid_argument("planar error: the trajectories must have the same, non-zero size");
  std::vector<double> t(truth.size()), r(truth.size());
  for (std::size_t k = 0; k < truth.size(); ++k) {
    t[k] = (truth.poses[k].translation.head<2>() - estimate.poses[k].translation.head<2>()).norm();
    r[k] = std::abs(std::remainder(yaw(estimate.poses[k]) - yaw(truth.poses[k]),
                                   2.0 * std::numbers::pi)) *
           180.0 / std::numbers::pi;
  }
  return {compute_statistics(t), compute_statistics(r)};
}

}  // namespace fpx::evaluation
