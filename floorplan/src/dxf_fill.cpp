#include "dxf_fill.hpp"

#include <CGAL/Boolean_set_operations_2.h>

#include "fpx/geometry/cgal_types.hpp"
#include "fpx/geometry/input_error.hpp"
#include "fpx/geometry/validate.hpp"
#include "vector_plan_polygons.hpp"

namespace fpx::floorplan::dxf {

Fill even_odd_fill(const std::vector<geometry::Ring>& loops) {
  Fill fill;
  CGAL::Polygon_set_2<geometry::cgal::Kernel> set;
  for (const geometry::Ring& loop : loops) {
    if (!geometry::is_simple(loop)) {
      ++fill.loops_not_simple;
      continue;
    }
    geometry::cgal::Polygon polygon = geometry::cgal::to_cgal(loop);
    if (polygon.orientation() == CGAL::CLOCKWISE) polygon.reverse_orientation();
    set.symmetric_difference(polygon);
  }
  try {
    exact::append_pieces(set, fill.polygons, "");
  } catch (const geometry::InputError&) {  // not representable in doubles: left out
    fill.polygons.clear();
    fill.dropped = true;
  }
  return fill;
}

}  // namespace fpx::floorplan::dxf
