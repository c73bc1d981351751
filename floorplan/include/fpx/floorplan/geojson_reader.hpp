#pragma once
// GeoJSON (RFC 7946) reader: FeatureCollection, Feature, GeometryCollection
// or a bare geometry, into a VectorInput in metres.
//
// Every feature gets a role (feature_role.hpp), decided in this order:
//   1. the user's rules (GeoJsonConfig::role_rules, `--role KEY=VALUE:ROLE`);
//   2. an "fpx:role" property;
//   3. the indoor-map conventions: WRLD (properties.type), Apple IMDF (the
//      Feature's feature_type, a unit's category), OpenStreetMap Simple Indoor
//      Tagging (indoor=*, door=*); see indoor_conventions.hpp for the tables;
//   4. plain: polygons are free space, lines are walls.
// What a role does with each geometry:
//   free      polygons -> free space (holes kept). When the file has an envelope
//             (WRLD building_outline, IMDF level, OSM indoor=level) the envelope
//             is the free space and other free features only label rooms.
//   wall      lines -> walls; polygon rings -> closed wall lines.
//   obstacle  polygons -> solids cut from the free space; with a "height_m"
//             property, a footprint of that height standing in the free space
//             instead (a shelf). Lines -> walls.
//   opening   polygons -> openings (doors cut back through walls and solids);
//             lines are widened to opening_line_depth_m, points to door_width_m squares.
//   start     a single Point -> the start.
//   ignore    skipped (its geometry is not even read).
// Multi-level files (IMDF levels, OSM level=*) need GeoJsonConfig::level.
// The roles found, with counts, are listed in VectorInput::warnings.
// Labels come from "name" (or "label"), wall layers from "layer".
//
// Coordinates: RFC 7946 positions are WGS84 longitude, latitude (CRS84) and
// are projected with LocalTangentPlane (geojson_projection.hpp) around the
// centre of the data's bounding box, or a configured origin. A legacy
// (2008) "crs" member naming a geographic CRS (CRS84, EPSG:4326, 4258, 4269,
// ...) keeps that; EPSG:3857 (Web Mercator) is unprojected to lon/lat first
// (its units are not ground metres); any other EPSG code is taken as a
// projected CRS in metres. `coordinates` in the config overrides all this.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fpx/floorplan/feature_role.hpp"
#include "fpx/floorplan/vector_input.hpp"

namespace fpx::floorplan {

enum class GeoJsonCoordinates {
  automatic,  ///< RFC 7946 lon/lat unless a legacy "crs" member says otherwise
  lonlat,     ///< WGS84 longitude/latitude in degrees, whatever "crs" says
  metric,     ///< numbers are already metres (times metric_scale) in a local frame
};

struct GeoJsonConfig {
  GeoJsonCoordinates coordinates = GeoJsonCoordinates::automatic;  ///< how to read positions
  /// Projection origin (longitude, latitude) [deg]; unset = centre of the data's bounding box.
  std::optional<geometry::Point2> origin_lonlat_deg;
  /// Metres per coordinate unit in metric mode (e.g. 0.3048 for a CRS in feet). [m/unit]
  double metric_scale = 1.0;
  /// Role rules tried before fpx:role and the conventions, first match wins.
  std::vector<RoleRule> role_rules;
  /// The level to import from a multi-level file: a name, short name, ordinal or id.
  std::optional<std::string> level;
  /// Side of the square opening made of a Point door (OSM door nodes). [m]
  double door_width_m = 0.9;
  /// Depth across a LineString opening (IMDF openings lie along the wall). [m]
  double opening_line_depth_m = 0.6;
  /// Solids and openings are grown by this when the plan is built
  /// (VectorPlanConfig::feature_tolerance_m): lon/lat features drawn to meet miss each
  /// other by ~1e-10 m once projected, and would leave slivers. [m]
  double feature_tolerance_m = 1e-4;
  /// Warn when lon/lat data spans more than this (a building plan should not). [m]
  double max_plausible_extent_m = 20000.0;
};

/// Reads a GeoJSON file. Throws fpx::geometry::InputError(path, ...) on
/// malformed JSON, wrong member types, rings with fewer than 4 positions or
/// not closed, non-finite numbers, lon/lat out of range, an unknown fpx:role,
/// several levels and none chosen (the message lists them), or nothing usable
/// (no free area and no wall).
VectorInput read_geojson(const std::string& path, const GeoJsonConfig& config = {});

/// An Apple IMDF archive unpacked into a directory: every *.geojson in it (level,
/// unit, opening, fixture, ...) is read as one collection; a feature without a
/// "feature_type" member gets its file's name. Same errors as read_geojson.
VectorInput read_imdf_directory(const std::string& directory, const GeoJsonConfig& config = {});

/// True when `path` is a directory holding an IMDF level.geojson or unit.geojson.
bool is_imdf_directory(const std::string& path);

/// As read_geojson, on JSON text in memory; `source` names it in errors.
VectorInput parse_geojson(std::string_view text, const std::string& source,
                          const GeoJsonConfig& config = {});

}  // namespace fpx::floorplan
