#include "fpx/evaluation/metrics/rpe.hpp"

#include <charconv>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace fpx::evaluation {
namespace {

std::string shortest(double v) {
  char buf[64];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

}  // namespace

std::vector<std::pair<std::size_t, std::size_t>> rpe_pairs(const geometry::Trajectory& trajectory,
                                                           double delta, DeltaUnit unit) {
  std::vector<std::size_t> ids;
  if (unit == DeltaUnit::frames) {
    if (!(delta >= 1.0) || delta != std::floor(delta) || delta > 1e15)
      throw std::invalid_argument("RPE delta in frames must be a positive integer");
    const auto step = static_cast<std::size_t>(delta);
    for (std::size_t i = 0; i < trajectory.size(); i += step) ids.push_back(i);
  } else {
    if (!(delta > 0.0) || !std::isfinite(delta))
      throw std::invalid_argument("RPE delta in metres must be a positive number");
    // evo's consecutive path pairs: accumulate the path, take an index and
    // restart whenever it reaches delta.
    double path = 0.0;
    for (std::size_t i = 0; i < trajectory.size(); ++i) {
      if (i > 0)
        path += (trajectory.poses[i].translation - trajectory.poses[i - 1].translation).norm();
      if (path >= delta) {
        ids.push_back(i);
        path = 0.0;
      }
    }
  }
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t k = 1; k < ids.size(); ++k) pairs.emplace_back(ids[k - 1], ids[k]);
  return pairs;
}

RpeResult compute_rpe(const geometry::Trajectory& gt, const geometry::Trajectory& est,
                      const RpeConfig& config) {
  if (gt.size() != est.size())
    throw std::invalid_argument("RPE needs associated trajectories of equal length");
  RpeResult r;
  r.alignment = estimate_alignment(gt, est, config.alignment);
  const geometry::Trajectory aligned = transform(est, r.alignment);
  r.ids = rpe_pairs(aligned, config.delta, config.unit);
  if (r.ids.empty())
    throw std::invalid_argument("RPE delta " + shortest(config.delta) +
                                (config.unit == DeltaUnit::frames ? " frames" : " m") +
                                " gives no pose pair among " + std::to_string(est.size()) +
                                " poses");
  r.pairs = r.ids.size();
  constexpr double kDeg = 180.0 / std::numbers::pi;
  for (const auto& [i, j] : r.ids) {
    // E = (Q_i^-1 Q_j)^-1 (P_i^-1 P_j): ground-truth motion undone from the estimated one.
    const geometry::SE3 q_rel = gt.poses[i].inverse() * gt.poses[j];
    const geometry::SE3 p_rel = aligned.poses[i].inverse() * aligned.poses[j];
    const geometry::SE3 e = q_rel.inverse() * p_rel;
    r.translation_errors.push_back(e.translation.norm());
    r.rotation_errors_deg.push_back(geometry::rotation_angle(e.rotation) * kDeg);
  }
  r.translation = compute_statistics(r.translation_errors);
  r.rotation_deg = compute_statistics(r.rotation_errors_deg);
  return r;
}

}  // namespace fpx::evaluation
