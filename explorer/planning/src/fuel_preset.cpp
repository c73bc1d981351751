#include "fuel_preset.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "fpx/geometry/input_error.hpp"
#include "preset_fields.hpp"

namespace fpx::explorer {

namespace {

using geometry::InputError;
// FuelConfig's keys (angles in _deg).
PresetFields fuel_fields(const std::string& path, PlannerConfig& c) {
  PresetFields fields(path);
  constexpr double kDeg = std::numbers::pi / 180.0;
  FuelConfig& f = c.fuel;
  fields.custom("name", [&c](const YAML::Node& n) { c.name = n.as<std::string>(); });
  fields.custom("planner", [](const YAML::Node&) {});  // read by read_planner_kind
  fields.number("clearance_m", f.clearance_m);
  fields.number("path_margin_m", f.path_margin_m);
  fields.number("vertical_clearance_m", f.vertical_clearance_m);
  fields.number("max_leg_m", f.max_leg_m);
  fields.boolean("fly_through_corners", f.fly_through_corners);
  fields.number("corner_deviation_max_m", f.corner_deviation_max_m);
  fields.number("plan_ahead_m", f.plan_ahead_m);
  fields.boolean("single_legs_as_paths", f.single_legs_as_paths);
  fields.number("blind_corner_speed_mps", f.blind_corner_speed_mps);
  fields.number("tracking_dip_fly_on_m", f.tracking_dip_fly_on_m);
  fields.integer("fly_through_min_landmarks", f.fly_through_min_landmarks);
  fields.number("direction_weight_s_per_rad", f.direction_weight_s_per_rad);
  fields.integer("min_cluster_cells", f.min_cluster_cells);
  fields.number("cluster_max_extent_m", f.cluster_max_extent_m);
  fields.number("sensor_range_m", f.sensor_range_m);
  fields.number("camera_half_fov_deg", f.camera_half_fov_rad, kDeg);
  fields.number("viewpoint_radius_min_m", f.viewpoint_radius_min_m);
  fields.number("viewpoint_radius_max_m", f.viewpoint_radius_max_m);
  fields.number("viewpoint_radius_step_m", f.viewpoint_radius_step_m);
  fields.number("viewpoint_angle_step_deg", f.viewpoint_angle_step_rad, kDeg);
  fields.integer("viewpoints_per_cluster", f.viewpoints_per_cluster);
  fields.integer("min_visible_cells", f.min_visible_cells);
  fields.integer("max_evaluated_cells", f.max_evaluated_cells);
  fields.number("visited_radius_m", f.visited_radius_m);
  fields.number("min_viewpoint_distance_m", f.min_viewpoint_distance_m);
  fields.integer("tsp_iterations", f.tsp_iterations);
  fields.integer("refined_clusters", f.refined_clusters);
  fields.number("grid_margin_m", f.grid_margin_m);
  fields.integer("fallback_turns", f.fallback_turns);
  fields.number("route_search_radius_m", f.route_search_radius_m);
  fields.number("route_min_gain_m3", f.route_min_gain_m3);
  fields.number("route_leg_m", f.route_leg_m);
  fields.boolean("rebuild_map_when_stuck", f.rebuild_map_when_stuck);
  fields.boolean("hold_height_above_floor", f.hold_height_above_floor);
  fields.custom("map_fusion", [&path, &f](const YAML::Node& n) {
    f.map_fusion = parse_enum<FuelMapFusion>(
        path, "map_fusion", n.IsScalar() ? n.as<std::string>() : "",
        {{"octomap", FuelMapFusion::kOctoMap}, {"fuel", FuelMapFusion::kFuel}});
  });
  return fields;
}

}  // namespace

PlannerKind read_planner_kind(const YAML::Node& doc, const std::string& path) {
  const YAML::Node kind = doc["planner"];
  if (!kind) return PlannerKind::kTree;
  const std::string value = kind.IsScalar() ? kind.as<std::string>() : "";
  if (value == "tree") return PlannerKind::kTree;
  if (value == "fuel") return PlannerKind::kFuel;
  throw InputError(path, "'planner': unknown value '" + value + "' (valid: fuel, tree)");
}

PlannerConfig read_fuel_preset(const YAML::Node& doc, const std::string& path) {
  PlannerConfig c;
  c.kind = PlannerKind::kFuel;
  fuel_fields(path, c).apply(doc, [&path](const std::string& key) {
    if (key == "tree" || key == "value" || key == "cost" || key == "gain")
      throw InputError(path, "'" + key +
                                 "' is a tree-planner key: a fuel preset names none of tree, "
                                 "value, cost, gain");
  });
  if (!doc["name"])
    throw InputError(path, "missing key 'name' (a fuel preset names: name, planner)");
  try {
    c.fuel.validate();
  } catch (const std::invalid_argument& e) {
    throw InputError(path, e.what());
  }
  return c;
}

}  // namespace fpx::explorer
