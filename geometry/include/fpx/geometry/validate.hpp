#pragma once
// Validity of polygons with holes, decided with CGAL's exact predicates.

#include <optional>
#include <string>

#include "fpx/geometry/polygon.hpp"

namespace fpx::geometry {

/// Returns nullopt when `polygon` is a valid CGAL Polygon_with_holes_2 (simple
/// CCW outer ring, simple CW holes strictly inside it, holes pairwise
/// interior-disjoint), else a short description of the first problem found.
std::optional<std::string> find_polygon_problem(const PolygonWithHoles& polygon);

/// True when the ring has finite coordinates, at least 3 vertices and no
/// self-intersection (exact predicates).
bool is_simple(const Ring& ring);

/// Exact point-in-polygon: true when `p` lies in the closed region (boundary included).
bool contains(const PolygonWithHoles& polygon, const Point2& p);

}  // namespace fpx::geometry
