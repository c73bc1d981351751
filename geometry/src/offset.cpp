#include "fpx/geometry/offset.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/Straight_skeleton_builder_2.h>
#include <CGAL/create_offset_polygons_2.h>

#include <cmath>
#include <stdexcept>

#include "fpx/geometry/validate.hpp"

namespace fpx::geometry {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Polygon = CGAL::Polygon_2<K>;
using PolygonHoles = CGAL::Polygon_with_holes_2<K>;
using Skeleton = CGAL::Straight_skeleton_2<K>;
using SkeletonBuilder =
    CGAL::Straight_skeleton_builder_2<CGAL::Straight_skeleton_builder_traits_2<K>, Skeleton>;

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

// The skeleton up to time (offset distance) `radius_m` only, which is all the
// offset needs. Null when CGAL's builder fails, which it does on nearly
// degenerate input (edges of 1e-12 m); CGAL's one-call offset would then
// dereference the null skeleton.
boost::shared_ptr<Skeleton> partial_skeleton(const PolygonWithHoles& region, double radius_m) {
  const boost::optional<K::FT> max_time(radius_m);
  SkeletonBuilder builder(max_time);
  const Polygon outer = to_epick(region.outer);
  builder.enter_contour(outer.vertices_begin(), outer.vertices_end());
  for (const Ring& ring : region.holes) {
    const Polygon hole = to_epick(ring);
    builder.enter_contour(hole.vertices_begin(), hole.vertices_end());
  }
  return builder.construct_skeleton();
}

// True when a vertex or an edge midpoint of `hole` lies strictly inside `outer`.
bool reaches_inside(const Polygon& hole, const Polygon& outer) {
  const std::size_t n = hole.size();
  for (std::size_t i = 0; i < n; ++i) {
    const K::Point_2& a = hole[i];
    const K::Point_2& b = hole[(i + 1) % n];
    if (outer.bounded_side(a) == CGAL::ON_BOUNDED_SIDE ||
        outer.bounded_side(CGAL::midpoint(a, b)) == CGAL::ON_BOUNDED_SIDE)
      return true;
  }
  return false;
}

// The offset contours as regions: counter-clockwise contours are outer rings,
// each clockwise one is a hole of the first outer ring it reaches into. Unlike
// CGAL's arrange_offset_polygons_2, which stops at (and drops) every hole after
// one whose vertices all lie on outer boundaries, a hole that reaches into no
// outer ring is dropped alone: it takes no area from any of them.
std::vector<PolygonHoles> nest(const std::vector<boost::shared_ptr<Polygon>>& contours) {
  std::vector<PolygonHoles> regions;
  for (const auto& c : contours)
    if (c->orientation() == CGAL::COUNTERCLOCKWISE) regions.emplace_back(*c);
  for (const auto& c : contours) {
    if (c->orientation() == CGAL::COUNTERCLOCKWISE) continue;
    for (PolygonHoles& region : regions)
      if (reaches_inside(*c, region.outer_boundary())) {
        region.add_hole(*c);
        break;
      }
  }
  return regions;
}

}  // namespace

std::vector<PolygonWithHoles> shrink(const PolygonWithHoles& region, double radius_m) {
  if (!std::isfinite(radius_m) || radius_m < 0.0)
    throw std::invalid_argument("shrink: radius must be finite and >= 0");
  if (const auto problem = find_polygon_problem(region))
    throw std::invalid_argument("shrink: invalid region: " + *problem);
  if (radius_m == 0.0) return {region};
  const boost::shared_ptr<Skeleton> skeleton = partial_skeleton(region, radius_m);
  if (!skeleton)
    throw std::invalid_argument(
        "shrink: the straight skeleton of the region failed (nearly degenerate edges)");
  const std::vector<PolygonHoles> pieces =
      nest(CGAL::create_offset_polygons_2<Polygon>(radius_m, *skeleton, K()));
  std::vector<PolygonWithHoles> result;
  result.reserve(pieces.size());
  for (const PolygonHoles& piece : pieces) {
    PolygonWithHoles out;
    out.outer = to_ring(piece.outer_boundary());
    for (const Polygon& hole : piece.holes()) out.holes.push_back(to_ring(hole));
    normalize_orientation(out);
    result.push_back(std::move(out));
  }
  return result;
}

}  // namespace fpx::geometry
