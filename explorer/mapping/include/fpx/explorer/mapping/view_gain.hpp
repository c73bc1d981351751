#pragma once
// Information gain of a view from the agent's own voxel map (mav_active_3d_
// planning's gain evaluators): the unknown voxels a camera at a position would
// see, with the yaw chosen as the best of `yaw_sections` directions.
//
// Rays (every `ray_spacing_rad` in azimuth and elevation, elevation within
// the vertical fov) are cast all around; each 360 / yaw_sections deg section
// keeps the set of distinct voxels its rays reach before the first occupied
// voxel. A view spans `sections_per_view` consecutive sections (3 x 30 deg =
// the 90 deg camera); its gain is the sum over its sections (a voxel on a
// section boundary may count twice), and the best window gives the yaw.

#include <cstdint>
#include <numbers>
#include <vector>

#include "fpx/explorer/mapping/voxel_map.hpp"

namespace fpx::explorer {

enum class GainKind : std::uint8_t {
  kNaive,     ///< every unknown voxel in view
  kFrontier,  ///< unknown voxels with an occupied face neighbour (unseen surface)
};

struct ViewGainConfig {
  GainKind kind = GainKind::kNaive;
  double vertical_fov_rad = 73.7 * std::numbers::pi / 180.0;  ///< full vertical fov [rad]
  double max_range_m = 5.0;                                   ///< ray length [m]
  double ray_spacing_rad = 6.0 * std::numbers::pi / 180.0;    ///< ray downsampling [rad]
  int yaw_sections = 12;      ///< sections all around (12: 30 deg each) [-]
  int sections_per_view = 3;  ///< sections one view spans (3 x 30 = 90 deg fov) [-]
};

/// Throws std::invalid_argument naming the first field out of range by its
/// preset key (e.g. "yaw_sections must be >= 1").
void validate(const ViewGainConfig& config);

struct ViewGain {
  double gain_m3 = 0.0;     ///< volume of the counted voxels of the best window [m^3]
  double yaw_rad = 0.0;     ///< heading of the best window's centre [rad]
  std::size_t voxels = 0;   ///< counted voxels of the best window [-]
  std::size_t visited = 0;  ///< voxels traversed by all rays (cost measure) [-]
};

class ViewGainEvaluator {
 public:
  /// `map` must outlive the evaluator. Throws std::invalid_argument for
  /// sections_per_view outside [1, yaw_sections] or non-positive spacings.
  ViewGainEvaluator(const VoxelMap& map, const ViewGainConfig& config);
  ViewGain evaluate(const Eigen::Vector3d& position) const;
  const ViewGainConfig& config() const { return config_; }

 private:
  const VoxelMap* map_;
  ViewGainConfig config_;
  std::vector<std::vector<Eigen::Vector3d>> directions_;  // unit rays per section
  mutable std::vector<std::uint64_t> keys_;
};

}  // namespace fpx::explorer
