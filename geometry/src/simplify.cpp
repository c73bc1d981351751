#include "fpx/geometry/simplify.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/Polyline_simplification_2/simplify.h>

namespace fpx::geometry {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using CgalPolygon = CGAL::Polygon_2<K>;
using CgalPolygonWithHoles = CGAL::Polygon_with_holes_2<K>;
namespace PS = CGAL::Polyline_simplification_2;

CgalPolygon to_epick(const Ring& ring) {
  CgalPolygon p;
  for (const Point2& v : ring.points) p.push_back(K::Point_2(v.x(), v.y()));
  return p;
}
Ring from_epick(const CgalPolygon& p) {
  Ring ring;
  for (const K::Point_2& v : p.vertices()) ring.points.emplace_back(v.x(), v.y());
  return ring;
}
}  // namespace

PolygonWithHoles simplify(const PolygonWithHoles& polygon, double tolerance_m) {
  if (tolerance_m <= 0.0) return polygon;
  CgalPolygonWithHoles input(to_epick(polygon.outer));
  for (const Ring& hole : polygon.holes) input.add_hole(to_epick(hole));
  // Squared_distance_cost measures the squared distance between removed
  // vertices and the new edge, so the stop threshold is tolerance^2.
  const CgalPolygonWithHoles output = PS::simplify(
      input, PS::Squared_distance_cost(), PS::Stop_above_cost_threshold(tolerance_m * tolerance_m));
  PolygonWithHoles result;
  result.outer = from_epick(output.outer_boundary());
  for (const CgalPolygon& hole : output.holes()) result.holes.push_back(from_epick(hole));
  normalize_orientation(result);
  return result;
}

}  // namespace fpx::geometry
