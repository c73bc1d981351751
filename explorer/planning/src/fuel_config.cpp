#include "fpx/explorer/planning/fuel_config.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace fpx::explorer {

namespace {

void require(bool ok, const std::string& field, const char* rule) {
  if (!ok) throw std::invalid_argument(field + " must be " + rule);
}
bool positive(double v) { return v > 0.0 && std::isfinite(v); }
bool non_negative(double v) { return v >= 0.0 && std::isfinite(v); }

}  // namespace

VoxelMapConfig with_map_fusion(VoxelMapConfig voxels, FuelMapFusion fusion) {
  if (fusion == FuelMapFusion::kFuel) {
    voxels.prob_hit = 0.65;
    voxels.prob_miss = 0.35;
    voxels.clamping_min = 0.12;
    voxels.clamping_max = 0.90;
    voxels.occupancy_threshold = 0.80;
  }
  return voxels;
}

void FuelConfig::validate() const {
  require(non_negative(clearance_m), "clearance_m", "a finite number >= 0");
  require(non_negative(path_margin_m), "path_margin_m", "a finite number >= 0");
  require(non_negative(vertical_clearance_m), "vertical_clearance_m", "a finite number >= 0");
  require(positive(max_leg_m), "max_leg_m", "a finite number > 0");
  require(positive(corner_deviation_max_m), "corner_deviation_max_m", "a finite number > 0");
  require(non_negative(plan_ahead_m), "plan_ahead_m", "a finite number >= 0");
  require(non_negative(blind_corner_speed_mps), "blind_corner_speed_mps", "a finite number >= 0");
  require(non_negative(tracking_dip_fly_on_m), "tracking_dip_fly_on_m", "a finite number >= 0");
  require(fly_through_min_landmarks >= 0, "fly_through_min_landmarks", ">= 0");
  require(non_negative(direction_weight_s_per_rad), "direction_weight_s_per_rad",
          "a finite number >= 0");
  require(min_cluster_cells >= 1, "min_cluster_cells", ">= 1");
  require(positive(cluster_max_extent_m), "cluster_max_extent_m", "a finite number > 0");
  require(positive(sensor_range_m), "sensor_range_m", "a finite number > 0");
  require(positive(camera_half_fov_rad) && camera_half_fov_rad <= std::numbers::pi,
          "camera_half_fov_rad", "in (0, pi]");
  require(positive(viewpoint_radius_min_m), "viewpoint_radius_min_m", "a finite number > 0");
  require(std::isfinite(viewpoint_radius_max_m) && viewpoint_radius_max_m >= viewpoint_radius_min_m,
          "viewpoint_radius_max_m", ">= viewpoint_radius_min_m");
  require(positive(viewpoint_radius_step_m), "viewpoint_radius_step_m", "a finite number > 0");
  require(positive(viewpoint_angle_step_rad) && viewpoint_angle_step_rad <= std::numbers::pi,
          "viewpoint_angle_step_rad", "in (0, pi]");
  require(viewpoints_per_cluster >= 1, "viewpoints_per_cluster", ">= 1");
  require(min_visible_cells >= 1, "min_visible_cells", ">= 1");
  require(max_evaluated_cells >= 1, "max_evaluated_cells", ">= 1");
  require(non_negative(visited_radius_m), "visited_radius_m", "a finite number >= 0");
  require(non_negative(min_viewpoint_distance_m), "min_viewpoint_distance_m",
          "a finite number >= 0");
  require(tsp_iterations >= 0, "tsp_iterations", ">= 0");
  require(refined_clusters >= 1, "refined_clusters", ">= 1");
  require(non_negative(grid_margin_m), "grid_margin_m", "a finite number >= 0");
  require(fallback_turns >= 0, "fallback_turns", ">= 0");
  require(positive(route_search_radius_m), "route_search_radius_m", "a finite number > 0");
  require(non_negative(route_min_gain_m3), "route_min_gain_m3", "a finite number >= 0");
  require(positive(route_leg_m), "route_leg_m", "a finite number > 0");
}

}  // namespace fpx::explorer
