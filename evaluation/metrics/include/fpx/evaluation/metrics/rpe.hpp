#pragma once
// Relative pose error (Sturm et al. 2012; evo_rpe with consecutive pairs): the
// error of the motion between poses i and j, E = (Q_i^-1 Q_j)^-1 (P_i^-1 P_j)
// with Q ground truth and P the (aligned) estimate.

#include <cstddef>
#include <utility>
#include <vector>

#include "fpx/evaluation/metrics/alignment.hpp"
#include "fpx/evaluation/metrics/statistics.hpp"
#include "fpx/geometry/sim3.hpp"
#include "fpx/geometry/trajectory.hpp"

namespace fpx::evaluation {

enum class DeltaUnit {
  frames,  ///< pairs (0, d), (d, 2d), ... by index
  metres,  ///< pairs between successive poses where the travelled path reaches d
};

struct RpeConfig {
  double delta = 1.0;                     ///< pair spacing [frames (integer) or m]
  DeltaUnit unit = DeltaUnit::frames;     ///< unit of `delta`
  Alignment alignment = Alignment::none;  ///< applied to the estimate first (rigid ones do not
                                          ///< change the RPE; sim3 rescales it)
};

struct RpeResult {
  std::size_t pairs = 0;                                 ///< relative poses compared
  geometry::Sim3 alignment;                              ///< applied to the estimate
  ErrorStatistics translation;                           ///< |t(E)| [m]
  ErrorStatistics rotation_deg;                          ///< angle(R(E)) [deg]
  std::vector<std::pair<std::size_t, std::size_t>> ids;  ///< (i, j) of every pair
  std::vector<double> translation_errors;                ///< per pair [m]
  std::vector<double> rotation_errors_deg;               ///< per pair [deg]
};

/// Index pairs as evo builds them from the estimate's poses (consecutive, not
/// all pairs). For metres, the path is accumulated from pose 0 and an index is
/// taken (and the path reset) each time it reaches `delta`, so the first pair
/// starts at the first such index, not at 0, exactly as evo does.
std::vector<std::pair<std::size_t, std::size_t>> rpe_pairs(const geometry::Trajectory& trajectory,
                                                           double delta, DeltaUnit unit);

/// `gt` and `est` are already associated (equal length). Throws
/// std::invalid_argument for a bad delta, unequal lengths or when no pair fits,
/// geometry::DegenerateAlignment when the alignment is not determined.
RpeResult compute_rpe(const geometry::Trajectory& gt, const geometry::Trajectory& est,
                      const RpeConfig& config = {});

}  // namespace fpx::evaluation
