#pragma once
// Topology-preserving simplification of polygon boundaries.

#include "fpx/geometry/polygon.hpp"

namespace fpx::geometry {

/// Removes vertices while every removed vertex stays within `tolerance_m` of
/// the simplified boundary (CGAL Polyline_simplification_2, squared-distance
/// cost). Rings never cross each other or themselves. Output vertices are a
/// subset of the input vertices.
PolygonWithHoles simplify(const PolygonWithHoles& polygon, double tolerance_m);

}  // namespace fpx::geometry
