#pragma once
// Private to the GeoJSON reader: what the legacy "crs" member (GeoJSON 2008)
// says about the coordinates.

#include <nlohmann/json_fwd.hpp>
#include <string>

namespace fpx::floorplan::geojson {

enum class Frame { lonlat, web_mercator, metric };

struct CrsInfo {
  Frame frame = Frame::lonlat;
  std::string name;  ///< the crs name as written, empty when there is no "crs" member
};

/// Reads the top-level "crs" member; throws std::runtime_error when it is
/// malformed or names something we cannot interpret.
CrsInfo interpret_crs(const nlohmann::json& root);

}  // namespace fpx::floorplan::geojson
