#pragma once
// Absolute trajectory error (Sturm et al. 2012; evo_ape): align the estimate
// onto ground truth, then compare associated poses one by one.

#include <cstddef>
#include <vector>

#include "fpx/evaluation/metrics/alignment.hpp"
#include "fpx/evaluation/metrics/statistics.hpp"
#include "fpx/geometry/sim3.hpp"
#include "fpx/geometry/trajectory.hpp"

namespace fpx::evaluation {

struct AteConfig {
  Alignment alignment = Alignment::se3;  ///< family aligning the estimate onto ground truth
};

struct AteResult {
  std::size_t pairs = 0;                    ///< associated poses compared
  geometry::Sim3 alignment;                 ///< applied to the estimate
  ErrorStatistics translation;              ///< |p_gt - (c R p_est + t)| [m]
  ErrorStatistics rotation_deg;             ///< angle(R_gt^T R R_est) [deg]
  std::vector<double> translation_errors;   ///< per pair [m]
  std::vector<double> rotation_errors_deg;  ///< per pair [deg]
};

/// `gt` and `est` are already associated (equal length, pose i with pose i).
/// Throws std::invalid_argument when empty or of different length, and
/// geometry::DegenerateAlignment when the alignment is not determined.
AteResult compute_ate(const geometry::Trajectory& gt, const geometry::Trajectory& est,
                      const AteConfig& config = {});

}  // namespace fpx::evaluation
