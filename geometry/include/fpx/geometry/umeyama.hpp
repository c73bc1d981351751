#pragma once
// Least-squares alignment of corresponding point sets (trajectory alignment).
// All functions find T minimizing sum_i || y_i - T(x_i) ||^2 for columns x_i of
// `source` and y_i of `target`.

#include <Eigen/Core>
#include <stdexcept>
#include <string>

#include "fpx/geometry/sim3.hpp"

namespace fpx::geometry {

/// Thrown when the points do not determine the transform (too few points,
/// all coincident, collinear for a 3D rotation).
class DegenerateAlignment : public std::invalid_argument {
 public:
  explicit DegenerateAlignment(const std::string& what) : std::invalid_argument(what) {}
};

/// Umeyama (1991): T(x) = c R x + t. With `with_scale` false, c = 1 (rigid SE3).
/// Needs >= 3 points that are not collinear; throws DegenerateAlignment otherwise
/// and std::invalid_argument when the sizes differ.
Sim3 umeyama_alignment(const Eigen::Matrix3Xd& source, const Eigen::Matrix3Xd& target,
                       bool with_scale);

/// 4-DoF alignment T(x) = Rz(yaw) x + t (rotation about z only, scale 1), as the
/// 'posyaw' mode of rpg_trajectory_evaluation. Needs >= 2 points whose centred xy
/// projections determine the yaw (not all on one vertical line); throws
/// DegenerateAlignment otherwise.
Sim3 position_yaw_alignment(const Eigen::Matrix3Xd& source, const Eigen::Matrix3Xd& target);

}  // namespace fpx::geometry
