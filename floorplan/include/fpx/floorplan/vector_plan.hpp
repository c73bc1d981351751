#pragma once
// Vector inputs -> free regions.
//
// Walls go into a CGAL arrangement of segments (intersections computed
// exactly) after their ends are snapped together (snap_distance_m); pieces
// shorter than 1e-9 m are rounding noise and dropped. Every bounded face is a
// candidate free region. Edges with the
// same face on both sides (a partition wall ending inside a room, a floating
// wall) cannot bound a polygon: they are removed from the face's boundary and
// subtracted again as thin rectangles, so they still block sight and motion.
// Solids less openings are cut from every face: free = F - (S - O).
// Explicit free areas (HouseExpo verts, GeoJSON polygons) are unioned and
// cut by the walls (as thin rectangles) and solids less openings:
// free = A - ((S + W) - O).
//
// Every polygon that reaches a Boolean operation is valid by construction:
// input coordinates are checked (finite, within 1e9 m), input polygons are
// checked with geometry::find_polygon_problem, wall rectangles are built with
// exact corners (always simple, whatever the wall's length), and exact results
// return to doubles through a check that repairs rounding artefacts.

#include <string>
#include <vector>

#include "fpx/floorplan/vector_input.hpp"
#include "fpx/geometry/polygon.hpp"

namespace fpx::floorplan {

struct VectorPlanConfig {
  /// Thickness given to walls with free space on both sides, in [1e-6, 100] [m].
  double dangling_wall_thickness_m = 0.05;
  /// Wall ends closer than this meet, and a wall end this close to another wall
  /// splits it there (CAD coordinates that should coincide differ by rounding after
  /// block transforms or where arcs meet lines); in [0, 0.01], 0 = off [m].
  double snap_distance_m = 1e-6;
  /// Solids and openings are grown by this before the Boolean operations, so features
  /// drawn to meet but rounded apart leave no sliver; in [0, 0.01], 0 = as drawn [m].
  /// GeoJSON imports use GeoJsonConfig::feature_tolerance_m.
  double feature_tolerance_m = 0.0;
};

/// Free regions, largest first; each passes geometry::find_polygon_problem.
/// Throws InputError(file, ...) when there are no walls and no free areas, when
/// a coordinate is not finite or farther than 1e9 m from the origin, when a free
/// area, solid or opening is not a valid polygon, when the walls enclose no area
/// or nothing is left free, or when a region cannot be represented in doubles
/// (walls closer than the rounding of their coordinates).
std::vector<geometry::PolygonWithHoles> vector_free_regions(const VectorInput& input,
                                                            const VectorPlanConfig& config,
                                                            const std::string& file);

}  // namespace fpx::floorplan
