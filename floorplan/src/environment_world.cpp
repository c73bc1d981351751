// The `world:` section of an environment YAML: exactly one of plan, mesh,
// as_built (see environment.hpp).

#include <numbers>

#include "environment_fields.hpp"
#include "fpx/floorplan/ros_map.hpp"
#include "fpx/geometry/input_error.hpp"

namespace fpx::floorplan {

namespace {

using geometry::InputError;

void range(const YAML::Node& node, const Fields& f, const std::string& key, double& lo,
           double& hi) {
  if (!node.IsSequence() || node.size() != 2)
    throw InputError(f.file, "as_built: '" + key + "' must be [min, max]");
  lo = f.number(node[0], key);
  hi = f.number(node[1], key);
}

AsBuiltConfig read_as_built(const YAML::Node& node, const Fields& f) {
  if (!node.IsMap()) throw InputError(f.file, "world: as_built: expected a mapping of keys");
  f.only(node,
         {"wall_offset_sigma_m", "rotation_sigma_deg", "scale_sigma", "clutter_density_per_m2",
          "clutter_size_m", "clutter_height_m", "clutter_start_clearance_m", "clutter_passage_m",
          "missing_partition_probability"},
         "world: as_built: ");
  AsBuiltConfig c;
  const auto set = [&](const char* key, double& field, double unit = 1.0) {
    if (node[key]) field = f.number(node[key], key) * unit;
  };
  set("wall_offset_sigma_m", c.wall_offset_sigma_m);
  set("rotation_sigma_deg", c.rotation_sigma_rad, std::numbers::pi / 180.0);
  set("scale_sigma", c.scale_sigma);
  set("clutter_density_per_m2", c.clutter_density_per_m2);
  set("clutter_start_clearance_m", c.clutter_start_clearance_m);
  set("clutter_passage_m", c.clutter_passage_m);
  set("missing_partition_probability", c.missing_partition_probability);
  if (node["clutter_size_m"])
    range(node["clutter_size_m"], f, "clutter_size_m", c.clutter_size_min_m, c.clutter_size_max_m);
  if (node["clutter_height_m"])
    range(node["clutter_height_m"], f, "clutter_height_m", c.clutter_height_min_m,
          c.clutter_height_max_m);
  c.validate(f.file);
  return c;
}

WorldPlanSource read_world_plan(const YAML::Node& node, const Fields& f) {
  WorldPlanSource w;
  w.plan_path = resolve_image_path(f.file, node["plan"].as<std::string>(""));
  if (node["obstacle_height_m"])
    w.obstacle_height_m = f.number(node["obstacle_height_m"], "obstacle_height_m");
  if (!(w.obstacle_height_m > 0.0))
    throw InputError(f.file, "world: 'obstacle_height_m' must be positive");
  if (node["resolution_m"]) {
    w.resolution_m = f.number(node["resolution_m"], "resolution_m");
    if (!(*w.resolution_m > 0.0))
      throw InputError(f.file, "world: 'resolution_m' must be positive");
  }
  return w;
}

}  // namespace

WorldSource read_world_section(const YAML::Node& node, const Fields& f) {
  if (!node.IsMap())
    throw InputError(f.file, "world: expected a mapping with one of plan, mesh, as_built");
  f.only(node, {"plan", "obstacle_height_m", "resolution_m", "mesh", "as_built"}, "world: ");
  const int sources =
      int(bool(node["plan"])) + int(bool(node["mesh"])) + int(bool(node["as_built"]));
  if (sources != 1)
    throw InputError(f.file, "world: needs exactly one of plan, mesh, as_built (found " +
                                 std::to_string(sources) + ")");
  if (!node["plan"] && (node["obstacle_height_m"] || node["resolution_m"]))
    throw InputError(f.file, "world: obstacle_height_m and resolution_m go with plan only");
  if (node["plan"]) return read_world_plan(node, f);
  if (node["mesh"])
    return WorldMeshSource{resolve_image_path(f.file, node["mesh"].as<std::string>(""))};
  return read_as_built(node["as_built"], f);
}

}  // namespace fpx::floorplan
