#pragma once
// One entry point for every supported floor-plan format.

#include <optional>
#include <string>

#include "fpx/floorplan/dxf_reader.hpp"
#include "fpx/floorplan/environment.hpp"
#include "fpx/floorplan/geojson_reader.hpp"
#include "fpx/floorplan/grid_vectorize.hpp"
#include "fpx/floorplan/plan.hpp"
#include "fpx/floorplan/ros_map.hpp"
#include "fpx/floorplan/vector_plan.hpp"

namespace fpx::floorplan {

enum class InputFormat { kAuto, kRos, kImage, kHouseExpo, kDxf, kGeoJson, kPlan };

/// "auto", "ros", "image", "houseexpo", "dxf", "geojson", "plan"; nullopt otherwise.
std::optional<InputFormat> parse_input_format(const std::string& name);
const char* to_string(InputFormat format);

/// Everything an import may need; the defaults import any format.
struct ImportConfig {
  InputFormat format = InputFormat::kAuto;  ///< kAuto: by extension and content
  /// Bare images: cell size [m/px]; required for images (no default is safe).
  std::optional<double> image_resolution_m;
  /// Bare images: thresholds, negate, mode and origin as in a map_server YAML.
  MapMetadata image_metadata;
  ImageLimits limits;
  GridVectorizeConfig grid;
  DxfConfig dxf;
  GeoJsonConfig geojson;
  VectorPlanConfig vector;
  /// The plan is the free region containing this point [m]; default: the file's own
  /// start (DXF/GeoJSON) or else the largest region.
  std::optional<geometry::Point2> start;
  /// Other regions narrower than this are dropped (see RegionSelection) [m].
  double min_other_region_width_m = 0.3;
};

/// Detects the format of `path` (extension, then content for .json).
InputFormat detect_format(const std::string& path);

/// Imports any supported file into a plan. Throws InputError on bad input.
Plan import_plan(const std::string& path, const ImportConfig& config = {});

/// A plan with the environment it lives in.
struct EnvironmentPlan {
  Environment environment;
  Plan plan;  ///< with the environment's obstacles
};

/// An environment name ("maze"), an environment YAML, or any plan file (which
/// then gets the default environment: 3 m walls, textured, start and flight
/// bounds from the plan).
EnvironmentPlan import_environment(const std::string& path_or_name,
                                   const ImportConfig& config = {});

}  // namespace fpx::floorplan
