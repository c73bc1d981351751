#pragma once
// Union of area features (solids, openings), each validated and grown by a
// small tolerance first. Features drawn to meet (a wall ending on a window, a
// door edge on a wall face) rarely meet exactly once projected to metres: a
// T-junction misses by 1e-10 m and the Boolean difference leaves a sliver of
// free space that no robot fits and that later algorithms (straight skeleton)
// cannot digest. Growing each feature by t (Minkowski sum with a square of
// side 2t, exact) closes every gap narrower than 2t.

#include <CGAL/Polygon_set_2.h>

#include <string>
#include <vector>

#include "fpx/geometry/cgal_types.hpp"
#include "fpx/geometry/polygon.hpp"

namespace fpx::floorplan {

using CgalPolygonSet = CGAL::Polygon_set_2<geometry::cgal::Kernel>;

/// Union of `polygons`, each grown by `tolerance_m` (0: as drawn). Throws
/// InputError(file, "<what> i: <problem>") for a polygon that is not simple.
CgalPolygonSet grown_union(const std::vector<geometry::PolygonWithHoles>& polygons,
                           double tolerance_m, const std::string& what, const std::string& file);

}  // namespace fpx::floorplan
