#include "fpx/explorer/mapping/view_gain.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fpx::explorer {

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

}  // namespace

void validate(const ViewGainConfig& c) {
  require(c.yaw_sections >= 1, "yaw_sections must be >= 1");
  require(c.sections_per_view >= 1 && c.sections_per_view <= c.yaw_sections,
          "sections_per_view must lie in [1, yaw_sections]");
  require(c.ray_spacing_rad > 0.0, "ray_spacing_deg must be > 0");
  require(c.max_range_m > 0.0, "gain_range_m must be > 0");
  require(c.vertical_fov_rad > 0.0, "vertical_fov_deg must be > 0");
}

ViewGainEvaluator::ViewGainEvaluator(const VoxelMap& map, const ViewGainConfig& config)
    : map_(&map), config_(config) {
  validate(config);
  const double width = 2.0 * std::numbers::pi / config.yaw_sections;
  const int per_section =
      std::max(1, static_cast<int>(std::lround(width / config.ray_spacing_rad)));
  const int rows =
      std::max(1, static_cast<int>(std::lround(config.vertical_fov_rad / config.ray_spacing_rad)));
  directions_.resize(static_cast<std::size_t>(config.yaw_sections));
  for (int s = 0; s < config.yaw_sections; ++s)
    for (int i = 0; i < per_section; ++i) {
      const double azimuth = (s + (i + 0.5) / per_section) * width;
      for (int j = 0; j < rows; ++j) {
        const double elevation = ((j + 0.5) / rows - 0.5) * config.vertical_fov_rad;
        directions_[static_cast<std::size_t>(s)].emplace_back(
            std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
            std::sin(elevation));
      }
    }
}

ViewGain ViewGainEvaluator::evaluate(const Eigen::Vector3d& position) const {
  const int n = config_.yaw_sections;
  const bool frontier = config_.kind == GainKind::kFrontier;
  std::vector<std::size_t> count(static_cast<std::size_t>(n), 0);
  ViewGain out;
  for (int s = 0; s < n; ++s) {
    keys_.clear();
    for (const Eigen::Vector3d& d : directions_[static_cast<std::size_t>(s)])
      out.visited +=
          map_->trace_unknown(position, position + config_.max_range_m * d, frontier, keys_);
    std::sort(keys_.begin(), keys_.end());
    count[static_cast<std::size_t>(s)] =
        static_cast<std::size_t>(std::unique(keys_.begin(), keys_.end()) - keys_.begin());
  }
  // Best window of sections_per_view consecutive sections (ties: the first).
  std::size_t best = 0;
  int best_start = 0;
  for (int start = 0; start < n; ++start) {
    std::size_t sum = 0;
    for (int k = 0; k < config_.sections_per_view; ++k)
      sum += count[static_cast<std::size_t>((start + k) % n)];
    if (sum > best) {
      best = sum;
      best_start = start;
    }
  }
  const double width = 2.0 * std::numbers::pi / n;
  const double r = map_->config().resolution_m;
  out.voxels = best;
  out.gain_m3 = static_cast<double>(best) * r * r * r;
  out.yaw_rad = std::remainder((best_start + 0.5 * config_.sections_per_view) * width,
                               2.0 * std::numbers::pi);
  return out;
}

}  // namespace fpx::explorer
