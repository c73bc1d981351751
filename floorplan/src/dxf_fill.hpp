#pragma once
// Private to the DXF reader: the area a HATCH (or SOLID) fills, as polygons.

#include <vector>

#include "fpx/geometry/polygon.hpp"

namespace fpx::floorplan::dxf {

struct Fill {
  std::vector<geometry::PolygonWithHoles> polygons;  ///< each passes find_polygon_problem
  int loops_not_simple = 0;  ///< loops left out: self-intersecting or degenerate
  bool dropped = false;      ///< the fill is not representable in doubles and left out
};

/// The even-odd fill of closed loops [m]: the exact symmetric difference of the
/// loops that are simple polygons (islands become holes, an island in an island
/// is filled again).
Fill even_odd_fill(const std::vector<geometry::Ring>& loops);

}  // namespace fpx::floorplan::dxf
