#pragma once
// Boolean set operations on polygons with holes, computed exactly with CGAL's
// Polygon_set_2 (Epeck) and returned as doubles (outer CCW, holes CW).

#include <vector>

#include "fpx/geometry/polygon.hpp"

namespace fpx::geometry {

/// a \ b: the parts of `a` outside `b` (may be several pieces, each with holes).
std::vector<PolygonWithHoles> difference(const PolygonWithHoles& a, const PolygonWithHoles& b);

/// a \ (b_1 u ... u b_n).
std::vector<PolygonWithHoles> difference(const PolygonWithHoles& a,
                                         const std::vector<PolygonWithHoles>& b);

/// a n b.
std::vector<PolygonWithHoles> intersection(const PolygonWithHoles& a, const PolygonWithHoles& b);

/// Splits a polygon with holes into hole-free pieces of the same total area by
/// cutting it along a vertical line through each hole (an axis-parallel
/// half-plane pair; exact), for consumers that take simple rings only.
std::vector<Ring> split_holes(const PolygonWithHoles& polygon);

}  // namespace fpx::geometry
