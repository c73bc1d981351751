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
  auto number = [&](const std::string& key, double& out, double scale = 1.0) {
    fields.number(key, out, scale);
  };
  auto integer = [&](const std::string& key, int& out) { fields.integer(key, out); };
  constexpr double kDeg = std::numbers::pi / 180.0;
  FuelConfig& f = c.fuel;
  fields.custom("name", [&c](const YAML::Node& n) { c.name = n.as<std::string>(); });
  fields.custom("planner", [](const YAML::Node&) {});  // read by read_planner_kind
  number("v_max_mps", f.v_max_mps);
  number("yaw_rate_max_degps", f.yaw_rate_max_radps, kDeg);
  number("clearance_m", f.clearance_m);
  number("path_margin_m", f.path_margin_m);
  number("vertical_clearance_m", f.vertical_clearance_m);
  number("max_leg_m", f.max_leg_m);
  integer("min_cluster_cells", f.min_cluster_cells);
  number("cluster_max_extent_m", f.cluster_max_extent_m);
  number("sensor_range_m", f.sensor_range_m);
  number("camera_half_fov_deg", f.camera_half_fov_rad, kDeg);
  number("viewpoint_radius_min_m", f.viewpoint_radius_min_m);
  number("viewpoint_radius_max_m", f.viewpoint_radius_max_m);
  number("viewpoint_radius_step_m", f.viewpoint_radius_step_m);
  number("viewpoint_angle_step_deg", f.viewpoint_angle_step_rad, kDeg);
  integer("viewpoints_per_cluster", f.viewpoints_per_cluster);
  integer("min_visible_cells", f.min_visible_cells);
  integer("max_evaluated_cells", f.max_evaluated_cells);
  number("visited_radius_m", f.visited_radius_m);
  integer("tsp_iterations", f.tsp_iterations);
  integer("refined_clusters", f.refined_clusters);
  number("grid_margin_m", f.grid_margin_m);
  integer("fallback_turns", f.fallback_turns);
  number("route_search_radius_m", f.route_search_radius_m);
  number("route_min_gain_m3", f.route_min_gain_m3);
  number("route_leg_m", f.route_leg_m);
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
