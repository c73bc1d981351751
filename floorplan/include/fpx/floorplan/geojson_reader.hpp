#pragma once
// GeoJSON (RFC 7946) reader: FeatureCollection, Feature, GeometryCollection
// or a bare geometry, into a VectorInput in metres.
//
// What each geometry becomes, by the feature's "fpx:role" property:
//   (none) or "free"  Polygon/MultiPolygon -> free space. A polygon without
//                     holes goes to free_areas; one with holes (inner rings:
//                     courtyards, columns) to free_polygons, holes kept.
//   (none) or "wall"  LineString/MultiLineString -> walls; with "wall" a
//                     Polygon's rings become closed wall polylines.
//   "obstacle"        Polygon/MultiPolygon -> obstacles (outer rings), with
//                     height "height_m" (number, metres) or the default.
//   "start"           Point -> the start.
//   "ignore"          skipped. Points without a role are skipped (warned).
// Labels come from the "name" (or "label") property, wall layers from "layer".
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
  /// Height of an obstacle feature without "height_m". [m]
  double default_obstacle_height_m = 1.0;
  /// Warn when lon/lat data spans more than this (a building plan should not). [m]
  double max_plausible_extent_m = 20000.0;
};

/// Reads a GeoJSON file. Throws fpx::geometry::InputError(path, ...) on
/// malformed JSON, wrong member types, rings with fewer than 4 positions or
/// not closed, non-finite numbers, lon/lat out of range, or nothing usable
/// (no free area and no wall).
VectorInput read_geojson(const std::string& path, const GeoJsonConfig& config = {});

/// As read_geojson, on JSON text in memory; `source` names it in errors.
VectorInput parse_geojson(std::string_view text, const std::string& source,
                          const GeoJsonConfig& config = {});

}  // namespace fpx::floorplan
