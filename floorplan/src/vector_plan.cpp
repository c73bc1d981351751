#include "fpx/floorplan/vector_plan.hpp"

#include <CGAL/Arrangement_2.h>
#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Polygon_set_2.h>

#include <algorithm>
#include <map>

#include "fpx/geometry/cgal_types.hpp"
#include "fpx/geometry/input_error.hpp"
#include "fpx/geometry/validate.hpp"
#include "grown_union.hpp"

namespace fpx::floorplan {

namespace {

using geometry::InputError;
using Kernel = geometry::cgal::Kernel;
using Point = Kernel::Point_2;
using PolygonSet = CGAL::Polygon_set_2<Kernel>;
using Arrangement = PolygonSet::Arrangement_2;
using Curve = Arrangement::X_monotone_curve_2;
using CgalPolygon = geometry::cgal::Polygon;
using CgalPwh = geometry::cgal::PolygonWithHoles;

std::vector<geometry::Segment2> wall_segments(const VectorInput& input) {
  std::vector<geometry::Segment2> segments;
  for (const Polyline& line : input.walls) {
    const auto& p = line.points;
    for (std::size_t i = 0; i + 1 < p.size(); ++i) segments.push_back({p[i], p[i + 1]});
    if (line.closed && p.size() > 2) segments.push_back({p.back(), p.front()});
  }
  // Zero-length pieces carry no wall.
  std::erase_if(segments, [](const geometry::Segment2& s) { return s.a == s.b; });
  return segments;
}

// A rectangle of width `thickness` around segment ab, extended by half the
// thickness past both ends (a wall of that thickness).
CgalPolygon thick_segment(const Point& a, const Point& b, double thickness) {
  const geometry::Point2 pa = geometry::cgal::to_eigen(a), pb = geometry::cgal::to_eigen(b);
  const geometry::Point2 dir = (pb - pa).normalized() * (0.5 * thickness);
  const geometry::Point2 normal(-dir.y(), dir.x());
  CgalPolygon rect;
  rect.push_back(geometry::cgal::to_cgal(pa - dir - normal));
  rect.push_back(geometry::cgal::to_cgal(pb + dir - normal));
  rect.push_back(geometry::cgal::to_cgal(pb + dir + normal));
  rect.push_back(geometry::cgal::to_cgal(pa - dir + normal));
  return rect;
}

void collect(const PolygonSet& set, std::vector<geometry::PolygonWithHoles>& out) {
  std::vector<CgalPwh> pieces;
  set.polygons_with_holes(std::back_inserter(pieces));
  for (const CgalPwh& piece : pieces) {
    geometry::PolygonWithHoles p = geometry::cgal::to_polygon(piece);
    geometry::normalize_orientation(p);
    if (geometry::area(p) > 0.0) out.push_back(std::move(p));
  }
}

// The region of one bounded face of the wall arrangement, without its
// dangling edges; those are returned in `dangling`.
PolygonSet face_region(Arrangement::Face_const_handle face,
                       std::vector<std::pair<Point, Point>>& dangling) {
  PolygonSet region;
  Arrangement& sub = region.arrangement();
  std::vector<Curve> curves;
  auto add_ccb = [&](Arrangement::Ccb_halfedge_const_circulator first) {
    auto he = first;
    do {
      const bool same_face_both_sides = he->twin()->face() == face;
      // Each dangling edge appears twice in the walk; take it once.
      if (!same_face_both_sides || he->source()->point() < he->target()->point()) {
        curves.push_back(he->curve());
        if (same_face_both_sides)
          dangling.emplace_back(he->source()->point(), he->target()->point());
      }
    } while (++he != first);
  };
  add_ccb(face->outer_ccb());
  for (auto inner = face->inner_ccbs_begin(); inner != face->inner_ccbs_end(); ++inner)
    add_ccb(*inner);
  CGAL::insert(sub, curves.begin(), curves.end());

  // The face of `sub` on the same side of a boundary halfedge is the copy of `face`.
  const auto probe = face->outer_ccb();
  const Point s = probe->source()->point(), t = probe->target()->point();
  for (auto f = sub.faces_begin(); f != sub.faces_end(); ++f) f->set_contained(false);
  for (auto he = sub.halfedges_begin(); he != sub.halfedges_end(); ++he) {
    // Sub-arrangement edges may be split differently; match by containment of direction.
    const Point hs = he->source()->point(), ht = he->target()->point();
    if (CGAL::collinear(s, t, hs) && CGAL::collinear(s, t, ht) &&
        CGAL::collinear_are_ordered_along_line(s, hs, t) &&
        CGAL::collinear_are_ordered_along_line(s, ht, t) &&
        CGAL::compare_distance_to_point(s, hs, ht) == CGAL::SMALLER) {
      he->face()->set_contained(true);
      break;
    }
  }
  region.remove_redundant_edges();
  region.fix_curves_direction();
  return region;
}

std::vector<geometry::PolygonWithHoles> regions_from_walls(
    const std::vector<geometry::Segment2>& walls, const VectorPlanConfig& config,
    const std::string& file) {
  Arrangement arrangement;
  std::vector<Curve> curves;
  curves.reserve(walls.size());
  for (const auto& w : walls)
    curves.emplace_back(
        geometry::cgal::Segment(geometry::cgal::to_cgal(w.a), geometry::cgal::to_cgal(w.b)));
  CGAL::insert(arrangement, curves.begin(), curves.end());

  std::vector<geometry::PolygonWithHoles> regions;
  for (auto face = arrangement.faces_begin(); face != arrangement.faces_end(); ++face) {
    if (face->is_unbounded()) continue;
    std::vector<std::pair<Point, Point>> dangling;
    PolygonSet region = face_region(face, dangling);
    for (const auto& [a, b] : dangling)
      region.difference(thick_segment(a, b, config.dangling_wall_thickness_m));
    collect(region, regions);
  }
  if (regions.empty()) throw InputError(file, "walls enclose no area (no closed room)");
  return regions;
}

}  // namespace

std::vector<geometry::PolygonWithHoles> vector_free_regions(const VectorInput& input,
                                                            const VectorPlanConfig& config,
                                                            const std::string& file) {
  const std::vector<geometry::Segment2> walls = wall_segments(input);
  const bool has_areas = !input.free_areas.empty() || !input.free_polygons.empty();
  if (walls.empty() && !has_areas) throw InputError(file, "no walls and no free areas");
  std::vector<geometry::PolygonWithHoles> regions;
  if (!has_areas) {
    regions = regions_from_walls(walls, config, file);
  } else {
    PolygonSet free;
    for (std::size_t i = 0; i < input.free_areas.size(); ++i) {
      geometry::Ring ring = input.free_areas[i];
      if (!geometry::is_simple(ring))
        throw InputError(file,
                         "free area " + std::to_string(i) + " is self-intersecting or degenerate");
      CgalPolygon polygon = geometry::cgal::to_cgal(ring);
      if (polygon.orientation() == CGAL::CLOCKWISE) polygon.reverse_orientation();
      free.join(polygon);
    }
    for (std::size_t i = 0; i < input.free_polygons.size(); ++i) {
      geometry::PolygonWithHoles polygon = input.free_polygons[i];
      geometry::normalize_orientation(polygon);
      if (auto problem = geometry::find_polygon_problem(polygon))
        throw InputError(file, "free polygon " + std::to_string(i) + ": " + *problem);
      free.join(geometry::cgal::to_cgal(polygon));
    }
    // free = A - ((S + W) - O): openings cut doors through walls and solids.
    PolygonSet blocked;
    for (const auto& w : walls)
      blocked.join(thick_segment(geometry::cgal::to_cgal(w.a), geometry::cgal::to_cgal(w.b),
                                 config.dangling_wall_thickness_m));
    blocked.join(grown_union(input.solids, config.feature_tolerance_m, "solid", file));
    blocked.difference(grown_union(input.openings, config.feature_tolerance_m, "opening", file));
    free.difference(blocked);
    collect(free, regions);
    if (regions.empty()) throw InputError(file, "free areas are empty after cutting the walls");
  }
  std::stable_sort(regions.begin(), regions.end(), [](const auto& a, const auto& b) {
    return geometry::area(a) > geometry::area(b);
  });
  return regions;
}

}  // namespace fpx::floorplan
