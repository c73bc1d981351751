#include "fpx/geometry/validate.hpp"

#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_sweep_2_algorithms.h>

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
  if (polygon.holes.empty()) return std::nullopt;
  // Rings must not cross, overlap or touch an edge's interior: one sweep over
  // all edges (shared vertices are allowed, as in CGAL's Polygon_with_holes_2).
  std::vector<cgal::Kernel::Segment_2> edges;
  for (const Segment2& s : boundary_segments(polygon))
    edges.emplace_back(cgal::to_cgal(s.a), cgal::to_cgal(s.b));
  std::vector<cgal::Kernel::Point_2> crossings;
  CGAL::compute_intersection_points(edges.begin(), edges.end(), std::back_inserter(crossings),
                                    false);
  if (!crossings.empty())
    return "rings intersect each other (a hole crosses or touches another ring)";
  // Rings are now disjoint, so one interior point decides containment: the
  // midpoint of a hole's first edge must be inside the outer ring and outside
  // every other hole (exact predicates; bounding boxes prune the pairs).
  using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
  auto to_epick = [](const Ring& ring) {
    CGAL::Polygon_2<Epick> p;
    for (const Point2& v : ring.points) p.push_back(Epick::Point_2(v.x(), v.y()));
    return p;
  };
  const CGAL::Polygon_2<Epick> outer_epick = to_epick(polygon.outer);
  std::vector<CGAL::Polygon_2<Epick>> holes;
  std::vector<Eigen::AlignedBox2d> boxes;
  for (const Ring& hole : polygon.holes) {
    holes.push_back(to_epick(hole));
    boxes.push_back(bounding_box({hole, {}}));
  }
  for (std::size_t i = 0; i < holes.size(); ++i) {
    const Point2 probe = 0.5 * (polygon.holes[i].points[0] + polygon.holes[i].points[1]);
    const Epick::Point_2 q(probe.x(), probe.y());
    if (outer_epick.bounded_side(q) != CGAL::ON_BOUNDED_SIDE)
      return "hole " + std::to_string(i) + " is outside the outer ring";
    for (std::size_t j = 0; j < holes.size(); ++j) {
      if (i == j || !boxes[j].contains(probe)) continue;
      if (holes[j].bounded_side(q) == CGAL::ON_BOUNDED_SIDE)
        return "hole " + std::to_string(i) + " lies inside hole " + std::to_string(j);
    }
  }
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
