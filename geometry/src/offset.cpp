#include "fpx/geometry/offset.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/create_offset_polygons_from_polygon_with_holes_2.h>

#include <cmath>
#include <stdexcept>

#include "fpx/geometry/validate.hpp"

namespace fpx::geometry {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Polygon = CGAL::Polygon_2<K>;
using PolygonHoles = CGAL::Polygon_with_holes_2<K>;

Polygon to_epick(const Ring& ring) {
  Polygon polygon;
  for (const Point2& p : ring.points) polygon.push_back(K::Point_2(p.x(), p.y()));
  return polygon;
}

Ring to_ring(const Polygon& polygon) {
  Ring ring;
  for (const K::Point_2& p : polygon.vertices()) ring.points.emplace_back(p.x(), p.y());
  return ring;
}

}  // namespace

std::vector<PolygonWithHoles> shrink(const PolygonWithHoles& region, double radius_m) {
  if (!std::isfinite(radius_m) || radius_m < 0.0)
    throw std::invalid_argument("shrink: radius must be finite and >= 0");
  if (const auto problem = find_polygon_problem(region))
    throw std::invalid_argument("shrink: invalid region: " + *problem);
  if (radius_m == 0.0) return {region};
  PolygonHoles input(to_epick(region.outer));
  for (const Ring& hole : region.holes) input.add_hole(to_epick(hole));
  const auto offsets =
      CGAL::create_interior_skeleton_and_offset_polygons_with_holes_2(radius_m, input);
  std::vector<PolygonWithHoles> result;
  result.reserve(offsets.size());
  for (const auto& piece : offsets) {
    PolygonWithHoles out;
    out.outer = to_ring(piece->outer_boundary());
    for (const Polygon& hole : piece->holes()) out.holes.push_back(to_ring(hole));
    normalize_orientation(out);
    result.push_back(std::move(out));
  }
  return result;
}

}  // namespace fpx::geometry
