#include "fpx/evaluation/metrics/ate.hpp"

#include <numbers>
#include <stdexcept>

namespace fpx::evaluation {

AteResult compute_ate(const geometry::Trajectory& gt, const geometry::Trajectory& est,
                      const AteConfig& config) {
  if (gt.size() != est.size())
    throw std::invalid_argument("ATE needs associated trajectories of equal length");
  if (gt.empty()) throw std::invalid_argument("ATE of empty trajectories");

  AteResult r;
  r.pairs = gt.size();
  r.alignment = estimate_alignment(gt, est, config.alignment);
  r.translation_errors.reserve(r.pairs);
  r.rotation_errors_deg.reserve(r.pairs);
  constexpr double kDeg = 180.0 / std::numbers::pi;
  for (std::size_t i = 0; i < r.pairs; ++i) {
    const geometry::SE3 aligned = r.alignment * est.poses[i];
    // e_t = |p_gt - (c R p_est + t)|, e_R = angle(R_gt^T R R_est).
    r.translation_errors.push_back((gt.poses[i].translation - aligned.translation).norm());
    r.rotation_errors_deg.push_back(
        geometry::rotation_angle(gt.poses[i].rotation.conjugate() * aligned.rotation) * kDeg);
  }
  r.translation = compute_statistics(r.translation_errors);
  r.rotation_deg = compute_statistics(r.rotation_errors_deg);
  return r;
}

}  // namespace fpx::evaluation
