#include "fpx/coverage/coverage_sampling.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fpx::coverage {

std::vector<PoseSample> sample_trajectory(const Trajectory& trajectory,
                                          const SamplingConfig& config) {
  if (!(config.step_m > 0.0) || !(config.step_rad > 0.0))
    throw std::invalid_argument("sampling steps must be > 0");
  std::vector<PoseSample> samples;
  if (trajectory.poses.empty()) return samples;
  const TimedPose2& first = trajectory.poses.front();
  samples.push_back({first.t_s, 0.0, first.position, first.yaw_rad});
  double distance = 0.0;
  for (std::size_t i = 0; i + 1 < trajectory.poses.size(); ++i) {
    const TimedPose2& a = trajectory.poses[i];
    const TimedPose2& b = trajectory.poses[i + 1];
    const double length = (b.position - a.position).norm();
    const double turn = std::remainder(b.yaw_rad - a.yaw_rad, 2.0 * std::numbers::pi);
    const double parts = std::max(
        {std::ceil(length / config.step_m), std::ceil(std::abs(turn) / config.step_rad), 1.0});
    const int k = static_cast<int>(std::min(parts, 1e7));
    for (int j = 1; j <= k; ++j) {
      const double s = static_cast<double>(j) / k;
      PoseSample sample;
      sample.t_s = a.t_s + s * (b.t_s - a.t_s);
      sample.distance_m = distance + s * length;
      sample.position = a.position + s * (b.position - a.position);
      sample.yaw_rad = a.yaw_rad + s * turn;
      samples.push_back(sample);
    }
    distance += length;
  }
  return samples;
}

}  // namespace fpx::coverage
