#include "fpx/geometry/boolean.hpp"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Polygon_set_2.h>

#include "fpx/geometry/cgal_types.hpp"

namespace fpx::geometry {

namespace {

using PolygonSet = CGAL::Polygon_set_2<cgal::Kernel>;

std::vector<PolygonWithHoles> pieces(const PolygonSet& set) {
  std::vector<cgal::PolygonWithHoles> exact;
  set.polygons_with_holes(std::back_inserter(exact));
  std::vector<PolygonWithHoles> out;
  for (const cgal::PolygonWithHoles& piece : exact) {
    PolygonWithHoles p = cgal::to_polygon(piece);
    normalize_orientation(p);
    if (area(p) > 0.0) out.push_back(std::move(p));
  }
  return out;
}

PolygonSet to_set(const PolygonWithHoles& polygon) {
  PolygonWithHoles p = polygon;
  normalize_orientation(p);
  return PolygonSet(cgal::to_cgal(p));
}

// The box [x0, x1] x [y0, y1] as a CCW polygon.
PolygonWithHoles box(double x0, double x1, double y0, double y1) {
  return {Ring{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}}, {}};
}

}  // namespace

std::vector<PolygonWithHoles> difference(const PolygonWithHoles& a, const PolygonWithHoles& b) {
  return difference(a, std::vector<PolygonWithHoles>{b});
}

std::vector<PolygonWithHoles> difference(const PolygonWithHoles& a,
                                         const std::vector<PolygonWithHoles>& b) {
  PolygonSet set = to_set(a);
  for (const PolygonWithHoles& p : b) set.difference(to_set(p));
  return pieces(set);
}

std::vector<PolygonWithHoles> intersection(const PolygonWithHoles& a, const PolygonWithHoles& b) {
  PolygonSet set = to_set(a);
  set.intersection(to_set(b));
  return pieces(set);
}

std::vector<Ring> split_holes(const PolygonWithHoles& polygon) {
  if (polygon.holes.empty()) return {polygon.outer};
  // A vertical line through the middle of the first hole's bounding box
  // crosses that hole, so neither half keeps it as a hole; the recursion ends
  // because every piece has fewer holes than its parent.
  const Eigen::AlignedBox2d outer = bounding_box(polygon);
  Eigen::AlignedBox2d hole;
  for (const Point2& p : polygon.holes.front().points) hole.extend(p);
  const double x = 0.5 * (hole.min().x() + hole.max().x());
  const double y0 = outer.min().y() - 1.0, y1 = outer.max().y() + 1.0;
  std::vector<Ring> out;
  for (const PolygonWithHoles& half :
       {box(outer.min().x() - 1.0, x, y0, y1), box(x, outer.max().x() + 1.0, y0, y1)})
    for (const PolygonWithHoles& piece : intersection(polygon, half))
      for (Ring& ring : split_holes(piece)) out.push_back(std::move(ring));
  return out;
}

}  // namespace fpx::geometry
