#include "fpx/geometry/validate.hpp"

#include <CGAL/Boolean_set_operations_2.h>

#include <cmath>

#include "fpx/geometry/cgal_types.hpp"

namespace fpx::geometry {

namespace {
bool finite(const Ring& ring) {
  for (const Point2& p : ring.points)
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) return false;
  return true;
}
}  // namespace

bool is_simple(const Ring& ring) {
  if (ring.points.size() < 3 || !finite(ring)) return false;
  return cgal::to_cgal(ring).is_simple();
}

std::optional<std::string> find_polygon_problem(const PolygonWithHoles& polygon) {
  if (!finite(polygon.outer)) return "outer ring has a non-finite coordinate";
  if (polygon.outer.points.size() < 3) return "outer ring has fewer than 3 vertices";
  const cgal::Polygon outer = cgal::to_cgal(polygon.outer);
  if (!outer.is_simple()) return "outer ring is self-intersecting";
  if (outer.orientation() != CGAL::COUNTERCLOCKWISE) return "outer ring is not counter-clockwise";
  for (std::size_t i = 0; i < polygon.holes.size(); ++i) {
    const Ring& hole = polygon.holes[i];
    const std::string name = "hole " + std::to_string(i);
    if (!finite(hole)) return name + " has a non-finite coordinate";
    if (hole.points.size() < 3) return name + " has fewer than 3 vertices";
    const cgal::Polygon h = cgal::to_cgal(hole);
    if (!h.is_simple()) return name + " is self-intersecting";
    if (h.orientation() != CGAL::CLOCKWISE) return name + " is not clockwise";
  }
  // Holes inside the outer ring and pairwise disjoint: CGAL's own validation.
  if (!CGAL::is_valid_polygon_with_holes(cgal::to_cgal(polygon), CGAL::Gps_segment_traits_2<cgal::Kernel>()))
    return "holes overlap each other or the outer boundary";
  return std::nullopt;
}

bool contains(const PolygonWithHoles& polygon, const Point2& p) {
  const cgal::Point q = cgal::to_cgal(p);
  if (cgal::to_cgal(polygon.outer).bounded_side(q) == CGAL::ON_UNBOUNDED_SIDE) return false;
  for (const Ring& hole : polygon.holes)
    if (cgal::to_cgal(hole).bounded_side(q) == CGAL::ON_BOUNDED_SIDE) return false;
  return true;
}

}  // namespace fpx::geometry
