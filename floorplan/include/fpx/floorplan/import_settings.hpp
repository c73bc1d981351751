#pragma once
// Import settings by name, as a user gives them (the CLI's import options, the
// Python module's keyword arguments): strings and numbers checked and turned
// into an ImportConfig in one place.

#include <cstdint>
#include <string>
#include <vector>

#include "fpx/floorplan/import.hpp"

namespace fpx::floorplan {

struct ImportSettings {
  std::string input;                 ///< the file, or an environment name (maze)
  std::string format = "auto";       ///< auto|ros|image|houseexpo|dxf|geojson|plan
  double resolution = 0.0;           ///< bare images [m/px]; 0: not given
  std::vector<double> origin;        ///< bare images: x, y [m], yaw [rad] of the lower-left pixel
  std::vector<double> start;         ///< x, y [m]: the plan is the region holding it
  bool negate = false;               ///< map_server's negate
  double occupied_thresh = 0.65;     ///< map_server's thresholds [-]
  double free_thresh = 0.196;        ///< [-]
  std::string mode = "trinary";      ///< trinary|scale|raw (map_server)
  std::string unknown = "occupied";  ///< unknown cells: occupied|free
  int occupied_min = 50;             ///< occupancy values from this up are occupied [0..101]
  double simplify = 0.05;            ///< polygon simplification tolerance [m]
  double min_passage_width = 0.0;    ///< narrower passages are closed [m]
  std::uint64_t max_pixels = 200'000'000;  ///< larger images are refused [px]
  std::vector<std::string> layers;         ///< DXF wall layers; empty: by dxf_layers
  std::string units;                      ///< DXF drawing units m|cm|mm|in|ft, overriding $INSUNITS
  std::string dxf_layers = "auto";        ///< DXF layer policy when no --layer is given: auto|all
  double dangling_wall_thickness = 0.05;  ///< vector walls without area get this [m]
  double min_region_width = 0.3;          ///< narrower other regions are dropped [m]
  std::vector<std::string> roles;         ///< GeoJSON KEY=VALUE:ROLE rules
  std::string level;                      ///< GeoJSON level name or ordinal; empty: the only one

  /// The validated configuration; throws InputError(input, ...) on bad values.
  ImportConfig config() const;
  Plan import() const;
  /// The plan with its environment (defaults for a plain plan file).
  EnvironmentPlan import_environment() const;
};

}  // namespace fpx::floorplan
