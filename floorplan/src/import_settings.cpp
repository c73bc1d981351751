#include "fpx/floorplan/import_settings.hpp"

#include <cmath>
#include <stdexcept>

#include "fpx/floorplan/feature_role.hpp"
#include "fpx/geometry/input_error.hpp"

namespace fpx::floorplan {

using geometry::InputError;

ImportConfig ImportSettings::config() const {
  ImportConfig config;
  const auto format_value = parse_input_format(format);
  if (!format_value) throw InputError(input, "unknown --format '" + format + "'");
  config.format = *format_value;
  if (resolution != 0.0) config.image_resolution_m = resolution;
  if (!origin.empty()) {
    config.image_metadata.origin = {origin[0], origin[1], origin.size() > 2 ? origin[2] : 0.0};
  }
  config.image_metadata.negate = negate;
  if (!std::isfinite(occupied_thresh) || !std::isfinite(free_thresh) || occupied_thresh < 0 ||
      occupied_thresh > 1 || free_thresh < 0 || free_thresh > 1)
    throw InputError(input, "thresholds must lie in [0, 1]");
  config.image_metadata.occupied_thresh = occupied_thresh;
  config.image_metadata.free_thresh = free_thresh;
  if (mode == "trinary")
    config.image_metadata.mode = MapMode::kTrinary;
  else if (mode == "scale")
    config.image_metadata.mode = MapMode::kScale;
  else if (mode == "raw")
    config.image_metadata.mode = MapMode::kRaw;
  else
    throw InputError(input, "--mode must be trinary, scale or raw");
  if (unknown != "occupied" && unknown != "free")
    throw InputError(input, "--unknown must be occupied or free");
  config.grid.unknown_is_free = unknown == "free";
  if (occupied_min < 0 || occupied_min > 101)
    throw InputError(input, "--occupied-min must be in 0..101");
  config.grid.occupied_min_value = occupied_min;
  if (!std::isfinite(simplify) || simplify < 0) throw InputError(input, "--simplify must be >= 0");
  config.grid.simplify_tolerance_m = simplify;
  if (!std::isfinite(min_passage_width) || min_passage_width < 0)
    throw InputError(input, "--min-passage-width must be >= 0");
  config.grid.min_passage_width_m = min_passage_width;
  config.limits.max_pixels = max_pixels;
  for (const std::string& rule : roles) {
    try {
      config.geojson.role_rules.push_back(parse_role_rule(rule));
    } catch (const std::invalid_argument& e) {
      throw InputError(input, std::string("--role ") + e.what());
    }
  }
  if (!level.empty()) config.geojson.level = level;
  if (dxf_layers == "auto")
    config.dxf.layer_policy = DxfLayerPolicy::kAuto;
  else if (dxf_layers == "all")
    config.dxf.layer_policy = DxfLayerPolicy::kAll;
  else
    throw InputError(input, "--dxf-layers must be auto or all, not '" + dxf_layers + "'");
  config.dxf.layers = layers;
  config.dxf.units = units;
  if (!std::isfinite(dangling_wall_thickness) || dangling_wall_thickness <= 0)
    throw InputError(input, "--dangling-wall-thickness must be positive");
  config.vector.dangling_wall_thickness_m = dangling_wall_thickness;
  if (!std::isfinite(min_region_width) || min_region_width < 0)
    throw InputError(input, "--min-region-width must be >= 0");
  config.min_other_region_width_m = min_region_width;
  if (!start.empty()) {
    if (!std::isfinite(start[0]) || !std::isfinite(start[1]))
      throw InputError(input, "--start must be finite");
    config.start = geometry::Point2(start[0], start[1]);
  }
  return config;
}

Plan ImportSettings::import() const { return import_plan(input, config()); }

EnvironmentPlan ImportSettings::import_environment() const {
  return floorplan::import_environment(input, config());
}

}  // namespace fpx::floorplan
