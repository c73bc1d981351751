#pragma once
// Vector inputs -> free regions.
//
// Walls go into a CGAL arrangement of segments (intersections computed
// exactly); every bounded face is a candidate free region. Edges with the
// same face on both sides (a partition wall ending inside a room, a floating
// wall) cannot bound a polygon: they are removed from the face's boundary and
// subtracted again as thin rectangles, so they still block sight and motion.
// Explicit free areas (HouseExpo verts, GeoJSON polygons) are unioned and
// cut by any walls drawn inside them.

#include <string>
#include <vector>

#include "fpx/floorplan/vector_input.hpp"
#include "fpx/geometry/polygon.hpp"

namespace fpx::floorplan {

struct VectorPlanConfig {
  double dangling_wall_thickness_m =
      0.05;  ///< thickness given to walls with free space on both sides [m]
  /// Solids and openings are grown by this before the Boolean operations, so features
  /// drawn to meet but rounded apart leave no sliver (grown_union.hpp) [m]
  double feature_tolerance_m = 1e-4;
};

/// Free regions, largest first. Throws InputError(file, ...) when there are no
/// walls and no free areas, when a free area is self-intersecting, or when
/// the walls enclose no area.
std::vector<geometry::PolygonWithHoles> vector_free_regions(const VectorInput& input,
                                                            const VectorPlanConfig& config,
                                                            const std::string& file);

}  // namespace fpx::floorplan
