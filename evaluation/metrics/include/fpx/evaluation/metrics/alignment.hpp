#pragma once
// Aligning an estimated trajectory onto ground truth before computing errors.

#include <Eigen/Core>
#include <string_view>

#include "fpx/geometry/sim3.hpp"
#include "fpx/geometry/trajectory.hpp"

namespace fpx::evaluation {

enum class Alignment {
  none,    ///< identity
  se3,     ///< rotation + translation (Umeyama, scale 1)
  sim3,    ///< rotation + translation + scale (Umeyama)
  posyaw,  ///< rotation about z + translation (rpg_trajectory_evaluation 'posyaw')
};

/// "none", "se3", "sim3" or "posyaw"; throws std::invalid_argument otherwise.
Alignment parse_alignment(std::string_view name);
const char* to_string(Alignment alignment);

/// The transform S minimizing sum_i |p_gt,i - S(p_est,i)|^2 over the chosen
/// family, from the positions of two equal-length (associated) trajectories.
/// Throws geometry::DegenerateAlignment when the positions do not determine it.
geometry::Sim3 estimate_alignment(const geometry::Trajectory& gt, const geometry::Trajectory& est,
                                  Alignment alignment);
/// The same for corresponding point columns: S minimizing sum_i |target_i - S(source_i)|^2.
geometry::Sim3 estimate_alignment(const Eigen::Matrix3Xd& source, const Eigen::Matrix3Xd& target,
                                  Alignment alignment);

/// Every pose moved by S: rotation R_S R, position s R_S p + t_S.
geometry::Trajectory transform(const geometry::Trajectory& trajectory, const geometry::Sim3& s);

}  // namespace fpx::evaluation
