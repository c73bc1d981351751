#include "fpx/geometry/cgal_types.hpp"

namespace fpx::geometry::cgal {

Polygon to_cgal(const Ring& ring) {
  Polygon polygon;
  for (const Point2& p : ring.points) polygon.push_back(to_cgal(p));
  return polygon;
}

PolygonWithHoles to_cgal(const fpx::geometry::PolygonWithHoles& polygon) {
  PolygonWithHoles result(to_cgal(polygon.outer));
  for (const Ring& hole : polygon.holes) result.add_hole(to_cgal(hole));
  return result;
}

Ring to_ring(const Polygon& polygon) {
  Ring ring;
  ring.points.reserve(polygon.size());
  for (const Point& p : polygon.vertices()) ring.points.push_back(to_eigen(p));
  return ring;
}

fpx::geometry::PolygonWithHoles to_polygon(const PolygonWithHoles& polygon) {
  fpx::geometry::PolygonWithHoles result;
  result.outer = to_ring(polygon.outer_boundary());
  for (const Polygon& hole : polygon.holes()) result.holes.push_back(to_ring(hole));
  return result;
}

}  // namespace fpx::geometry::cgal
