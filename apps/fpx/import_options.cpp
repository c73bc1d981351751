#include "import_options.hpp"

#include <cmath>

#include "fpx/geometry/input_error.hpp"

namespace fpx::cli {

using geometry::InputError;

void add_import_options(CLI::App& c, ImportOptions& o, const std::string& plan_name) {
  c.add_option(plan_name, o.input,
               "Floor plan or environment: maze|warehouse, an environment YAML, a ROS map YAML, "
               "image (PNG/PGM/BMP), HouseExpo JSON, DXF, GeoJSON or fpx plan JSON")
      ->required();
  c.add_option("--format", o.format,
               "Input format: auto|ros|image|houseexpo|dxf|geojson|plan (default: by extension)");
  auto* raster = "Raster input";
  c.add_option("--resolution", o.resolution, "Bare images: metres per pixel (required for images)")
      ->group(raster);
  c.add_option("--origin", o.origin,
               "Bare images: pose of the lower-left pixel corner x,y[,yaw] [m, m, rad]")
      ->delimiter(',')
      ->expected(2, 3)
      ->group(raster);
  c.add_flag("--negate", o.negate, "Bare images: dark pixels are free (map_server negate: 1)")
      ->group(raster);
  c.add_option("--occupied-thresh", o.occupied_thresh,
               "Bare images: p above this is occupied (default 0.65)")
      ->group(raster);
  c.add_option("--free-thresh", o.free_thresh, "Bare images: p below this is free (default 0.196)")
      ->group(raster);
  c.add_option("--mode", o.mode, "Bare images: trinary|scale|raw (default trinary)")->group(raster);
  c.add_option("--unknown", o.unknown, "Unknown cells are: occupied (default) or free")
      ->group(raster);
  c.add_option("--occupied-min", o.occupied_min,
               "Cells with value >= this (0..100) are obstacles (default 50)")
      ->group(raster);
  c.add_option("--simplify", o.simplify,
               "Boundary simplification tolerance [m] (default 0.05; 0 = exact cell edges)")
      ->group(raster);
  c.add_option("--min-passage-width", o.min_passage_width,
               "Close free passages narrower than this before tracing (opening with a disc) [m] "
               "(default 0 = off; e.g. 0.2 removes SLAM slits inside clutter)")
      ->group(raster);
  c.add_option("--max-pixels", o.max_pixels,
               "Refuse images with more pixels than this (default 200000000)")
      ->group(raster);
  auto* vector = "Vector input";
  c.add_option("--layer", o.layers, "DXF: keep only these layers (repeatable; default all)")
      ->group(vector);
  c.add_option("--dxf-layers", o.dxf_layers,
               "DXF without --layer: auto (AIA/NCS wall layers, else layers named like walls, "
               "else all; the choice is in the notes) or all (every layer; hatches are outlines "
               "only) (default auto)")
      ->group(vector);
  c.add_option("--units", o.units, "DXF: drawing units m|cm|mm|in|ft, overriding $INSUNITS")
      ->group(vector);
  c.add_option("--role", o.roles,
               "GeoJSON: KEY=VALUE:free|wall|obstacle|opening|start|ignore, a role for the "
               "features whose property KEY is VALUE (* = any), before fpx:role and the WRLD, "
               "IMDF and OSM indoor tables (repeatable; `fpx info` lists the roles found)")
      ->group(vector);
  c.add_option("--level", o.level,
               "GeoJSON: the level to import from a multi-level file (IMDF level name, short "
               "name, ordinal or id; OSM level value); a file with several lists them")
      ->group(vector);
  c.add_option("--dangling-wall-thickness", o.dangling_wall_thickness,
               "Thickness given to walls with free space on both sides [m] (default 0.05)")
      ->group(vector);
  c.add_option("--min-region-width", o.min_region_width,
               "Drop other free regions narrower than this [m] (default 0.3; 0 keeps all)");
  c.add_option("--start", o.start,
               "The plan is the free region containing x,y [m] (default: largest region)")
      ->delimiter(',')
      ->expected(2);
}

floorplan::ImportConfig ImportOptions::config() const {
  floorplan::ImportConfig config;
  const auto format_value = floorplan::parse_input_format(format);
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
    config.image_metadata.mode = floorplan::MapMode::kTrinary;
  else if (mode == "scale")
    config.image_metadata.mode = floorplan::MapMode::kScale;
  else if (mode == "raw")
    config.image_metadata.mode = floorplan::MapMode::kRaw;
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
      config.geojson.role_rules.push_back(floorplan::parse_role_rule(rule));
    } catch (const std::invalid_argument& e) {
      throw InputError(input, std::string("--role ") + e.what());
    }
  }
  if (!level.empty()) config.geojson.level = level;
  if (dxf_layers == "auto")
    config.dxf.layer_policy = floorplan::DxfLayerPolicy::kAuto;
  else if (dxf_layers == "all")
    config.dxf.layer_policy = floorplan::DxfLayerPolicy::kAll;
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

floorplan::Plan ImportOptions::import() const { return floorplan::import_plan(input, config()); }

floorplan::EnvironmentPlan ImportOptions::import_environment() const {
  return floorplan::import_environment(input, config());
}

}  // namespace fpx::cli
