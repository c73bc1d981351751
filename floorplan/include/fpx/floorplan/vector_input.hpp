#pragma once
// What every vector reader (DXF, GeoJSON, HouseExpo) produces: walls as
// polylines and/or free-space areas, in metres in a local metric frame.
// vectorize_vector_input() (vector_plan.hpp) turns it into a plan.

#include <optional>
#include <string>
#include <vector>

#include "fpx/geometry/polygon.hpp"

namespace fpx::floorplan {

struct Polyline {
  std::vector<geometry::Point2> points;  ///< [m]
  bool closed = false;                   ///< true: the last point connects back to the first
  std::string layer;                     ///< source layer / property, for filtering and reporting
};

/// An obstacle footprint with its own height (e.g. a warehouse shelf).
struct ObstacleFootprint {
  geometry::Ring footprint;  ///< [m], any orientation
  double height_m = 1.0;     ///< top of the obstacle above the floor [m]
  std::string label;
};

/// A labelled axis-aligned box, e.g. HouseExpo's room_category entries.
struct LabelledBox {
  std::string label;
  geometry::Point2 min{0.0, 0.0};  ///< [m]
  geometry::Point2 max{0.0, 0.0};  ///< [m]
  geometry::Ring outline;  ///< the room's outline where the file draws one [m]; may be empty
};

struct VectorInput {
  std::vector<Polyline> walls;             ///< wall curves (arcs already discretized)
  std::vector<geometry::Ring> free_areas;  ///< explicit free-space polygons (rooms); unioned
  /// Free-space polygons that have holes (e.g. a GeoJSON Polygon with inner rings: a
  /// courtyard, a solid column). Each one's free space is outer minus its holes; the
  /// result is unioned with free_areas. Hole-free polygons go to free_areas instead.
  std::vector<geometry::PolygonWithHoles> free_polygons;
  /// Full-height solids drawn as areas (wall polygons, columns, shafts, filled HATCH
  /// walls, inaccessible space): cut from the free space.
  std::vector<geometry::PolygonWithHoles> solids;
  /// Openings (doors): where walls and solids are cut away again. An opening only
  /// restores space inside the free areas (or rooms): free = A - ((S + W) - O).
  std::vector<geometry::PolygonWithHoles> openings;
  std::vector<ObstacleFootprint>
      obstacles;                          ///< footprints with heights, standing in the free space
  std::vector<LabelledBox> rooms;         ///< room labels (informative)
  std::optional<geometry::Point2> start;  ///< a start point given by the file itself [m]
  std::string units_note;                 ///< e.g. "$INSUNITS=4 (mm)"
  std::vector<std::string> warnings;      ///< what the reader skipped or assumed
};

}  // namespace fpx::floorplan
