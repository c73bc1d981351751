#pragma once
// The GeoJSON reader's intermediate form: one item per feature, still in file
// coordinates, with its role; assemble() turns the items into a VectorInput.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "fpx/floorplan/geojson_reader.hpp"
#include "fpx/floorplan/vector_input.hpp"
#include "indoor_conventions.hpp"
#include "indoor_levels.hpp"

namespace fpx::floorplan::geojson {

using RawRing = std::vector<geometry::Point2>;  // as in the file, closing position dropped

struct RawPolygon {
  std::vector<RawRing> rings;  // [0] outer, then holes
};

struct RawItem {
  indoor::Classification role;
  indoor::LevelTag level;
  std::vector<RawPolygon> polygons;
  std::vector<std::vector<geometry::Point2>> lines;
  std::vector<geometry::Point2> points;
  std::optional<double> height_m;  // "height_m" property [m]
  std::string label;
  std::string layer;
  std::string path;  // "features[12]", for messages
};

using ToMetres = std::function<geometry::Point2(geometry::Point2)>;

/// The items' geometry by role, in metres; `roles_note` lists the roles found.
VectorInput assemble(const std::vector<RawItem>& items, const ToMetres& to_m,
                     const GeoJsonConfig& config);

/// "roles: type=wall (WRLD) -> obstacle 43, ..." over the items, in order of first appearance.
std::string roles_note(const std::vector<RawItem>& items);

}  // namespace fpx::floorplan::geojson
