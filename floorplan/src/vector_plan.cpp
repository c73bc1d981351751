#include "fpx/floorplan/vector_plan.hpp"

#include <CGAL/Arrangement_2.h>
#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/minkowski_sum_2.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "fpx/geometry/cgal_types.hpp"
#include "fpx/geometry/input_error.hpp"
#include "fpx/geometry/validate.hpp"
#include "vector_plan_polygons.hpp"
#include "vector_plan_snap.hpp"

namespace fpx::floorplan {

namespace {

using exact::Point;
using exact::PolygonSet;
using geometry::InputError;
using Kernel = exact::Kernel;
using Arrangement = PolygonSet::Arrangement_2;
using Curve = Arrangement::X_monotone_curve_2;
using CgalPolygon = geometry::cgal::Polygon;
using CgalPwh = geometry::cgal::PolygonWithHoles;

// Every input coordinate must be finite and within this distance of the origin:
// beyond it the areas overflow and the drawing's units are surely wrong [m].
constexpr double kMaxCoordinate_m = 1e9;

void check_point(const geometry::Point2& p, const std::string& what, const std::string& file) {
  if (std::isfinite(p.x()) && std::isfinite(p.y()) && std::abs(p.x()) <= kMaxCoordinate_m &&
      std::abs(p.y()) <= kMaxCoordinate_m)
    return;
  std::ostringstream s;
  s << what << " has the point (" << p.x() << ", " << p.y() << ")";
  if (std::isfinite(p.x()) && std::isfinite(p.y()))
    s << ", farther than " << kMaxCoordinate_m << " m from the origin (wrong units?)";
  else
    s << ", which is not finite";
  throw InputError(file, s.str());
}

void check_ring(const geometry::Ring& ring, const std::string& what, const std::string& file) {
  for (const geometry::Point2& p : ring.points) check_point(p, what, file);
}

void check_polygons(const std::vector<geometry::PolygonWithHoles>& polygons,
                    const std::string& what, const std::string& file) {
  for (std::size_t i = 0; i < polygons.size(); ++i) {
    check_ring(polygons[i].outer, what + " " + std::to_string(i), file);
    for (const geometry::Ring& hole : polygons[i].holes)
      check_ring(hole, what + " " + std::to_string(i), file);
  }
}

// Rejects what exact arithmetic cannot take (NaN, infinity) or should not (absurd
// coordinates) before any of it becomes a CGAL number.
void check_input(const VectorInput& input, const VectorPlanConfig& config,
                 const std::string& file) {
  const double t = config.dangling_wall_thickness_m;
  if (!std::isfinite(t) || t < 1e-6 || t > 100.0)
    throw InputError(file, "dangling wall thickness must lie in [1e-6, 100] m");
  const double snap = config.snap_distance_m;
  if (!std::isfinite(snap) || snap < 0.0 || snap > 0.01)
    throw InputError(file, "wall snap distance must lie in [0, 0.01] m");
  const double grow = config.feature_tolerance_m;
  if (!std::isfinite(grow) || grow < 0.0 || grow > 0.01)
    throw InputError(file, "feature tolerance must lie in [0, 0.01] m");
  for (std::size_t i = 0; i < input.walls.size(); ++i)
    for (const geometry::Point2& p : input.walls[i].points)
      check_point(p, "wall " + std::to_string(i) + " (layer '" + input.walls[i].layer + "')", file);
  for (std::size_t i = 0; i < input.free_areas.size(); ++i)
    check_ring(input.free_areas[i], "free area " + std::to_string(i), file);
  check_polygons(input.free_polygons, "free polygon", file);
  check_polygons(input.solids, "solid", file);
  check_polygons(input.openings, "opening", file);
}

std::vector<geometry::Segment2> wall_segments(const VectorInput& input) {
  std::vector<geometry::Segment2> segments;
  for (const Polyline& line : input.walls) {
    const auto& p = line.points;
    for (std::size_t i = 0; i + 1 < p.size(); ++i) segments.push_back({p[i], p[i + 1]});
    if (line.closed && p.size() > 2) segments.push_back({p.back(), p.front()});
  }
  return segments;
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

// Polygons checked (simple rings, holes inside) before CGAL sees them, each grown by
// `tolerance_m` (Minkowski sum with a square of side 2t, exact). Features drawn to meet
// (a wall ending on a window, a door edge on a wall face) rarely meet exactly once
// projected to metres: a T-junction misses by 1e-10 m, and the Boolean difference would
// leave a sliver that no robot fits and later stages (the erosion, visibility) cannot digest.
std::vector<CgalPwh> validated(const std::vector<geometry::PolygonWithHoles>& polygons,
                               double tolerance_m, const std::string& what,
                               const std::string& file) {
  CgalPolygon square;
  const double t = tolerance_m;
  for (const auto& [x, y] : {std::pair{-t, -t}, {t, -t}, {t, t}, {-t, t}})
    square.push_back(Point(x, y));
  std::vector<CgalPwh> out;
  out.reserve(polygons.size());
  for (std::size_t i = 0; i < polygons.size(); ++i) {
    geometry::PolygonWithHoles polygon = polygons[i];
    geometry::normalize_orientation(polygon);
    if (auto problem = geometry::find_polygon_problem(polygon))
      throw InputError(file, what + " " + std::to_string(i) + ": " + *problem);
    const CgalPwh exact_polygon = geometry::cgal::to_cgal(polygon);
    out.push_back(t > 0.0 ? CGAL::minkowski_sum_2(exact_polygon, square) : exact_polygon);
  }
  return out;
}

PolygonSet union_of(const std::vector<CgalPwh>& polygons) {
  PolygonSet set;
  if (!polygons.empty()) set.join(polygons.begin(), polygons.end());
  return set;
}

/// Solids less openings, as pieces with bounding boxes so that each room
/// subtracts only the pieces it overlaps.
struct Cut {
  std::vector<CgalPwh> pieces;
  std::vector<CGAL::Bbox_2> boxes;

  void subtract_from(PolygonSet& region, const CGAL::Bbox_2& box) const {
    std::vector<CgalPwh> near;
    for (std::size_t i = 0; i < pieces.size(); ++i)
      if (CGAL::do_overlap(boxes[i], box)) near.push_back(pieces[i]);
    if (!near.empty()) region.difference(union_of(near));
  }
};

Cut solids_less_openings(const VectorInput& input, const VectorPlanConfig& config,
                         const std::string& file) {
  PolygonSet set = union_of(validated(input.solids, config.feature_tolerance_m, "solid", file));
  if (!input.openings.empty())
    set.difference(
        union_of(validated(input.openings, config.feature_tolerance_m, "opening", file)));
  Cut cut;
  set.polygons_with_holes(std::back_inserter(cut.pieces));
  for (const CgalPwh& piece : cut.pieces) cut.boxes.push_back(piece.outer_boundary().bbox());
  return cut;
}

CGAL::Bbox_2 face_box(Arrangement::Face_const_handle face) {
  CGAL::Bbox_2 box;
  auto he = face->outer_ccb();
  const auto first = he;
  do box += he->source()->point().bbox();
  while (++he != first);
  return box;
}

std::vector<geometry::PolygonWithHoles> regions_from_walls(
    const std::vector<geometry::Segment2>& walls, const Cut& cut, const VectorPlanConfig& config,
    const std::string& file) {
  Arrangement arrangement;
  std::vector<Curve> curves;
  curves.reserve(walls.size());
  for (const auto& w : walls)
    curves.emplace_back(
        geometry::cgal::Segment(geometry::cgal::to_cgal(w.a), geometry::cgal::to_cgal(w.b)));
  CGAL::insert(arrangement, curves.begin(), curves.end());

  std::vector<geometry::PolygonWithHoles> regions;
  bool enclosed = false;
  for (auto face = arrangement.faces_begin(); face != arrangement.faces_end(); ++face) {
    if (face->is_unbounded()) continue;
    enclosed = true;
    std::vector<std::pair<Point, Point>> dangling;
    PolygonSet region = face_region(face, dangling);
    std::vector<CgalPolygon> rects;
    rects.reserve(dangling.size());
    for (const auto& [a, b] : dangling) {
      // A piece shorter than rounding noise (a wall overshooting another by an ulp) is no wall.
      if (CGAL::squared_distance(a, b) < snap::kNoiseLength_m * snap::kNoiseLength_m) continue;
      rects.push_back(exact::thick_segment(a, b, config.dangling_wall_thickness_m));
    }
    if (!rects.empty()) {
      PolygonSet blocked;
      blocked.join(rects.begin(), rects.end());
      region.difference(blocked);
    }
    cut.subtract_from(region, face_box(face));
    exact::append_pieces(region, regions, file);
  }
  if (!enclosed) throw InputError(file, "walls enclose no area (no closed room)");
  if (regions.empty()) throw InputError(file, "walls and solids leave no free area");
  return regions;
}

PolygonSet free_area_union(const VectorInput& input, const std::string& file) {
  std::vector<CgalPwh> areas;
  for (std::size_t i = 0; i < input.free_areas.size(); ++i) {
    const geometry::Ring& ring = input.free_areas[i];
    if (!geometry::is_simple(ring))
      throw InputError(file,
                       "free area " + std::to_string(i) + " is self-intersecting or degenerate");
    CgalPolygon polygon = geometry::cgal::to_cgal(ring);
    if (polygon.orientation() == CGAL::CLOCKWISE) polygon.reverse_orientation();
    areas.emplace_back(polygon);
  }
  const std::vector<CgalPwh> polygons = validated(input.free_polygons, 0.0, "free polygon", file);
  areas.insert(areas.end(), polygons.begin(), polygons.end());
  return union_of(areas);
}

// free = A - ((S + W) - O): openings cut doors through walls and solids.
std::vector<geometry::PolygonWithHoles> regions_from_areas(
    const VectorInput& input, const std::vector<geometry::Segment2>& walls,
    const VectorPlanConfig& config, const std::string& file) {
  PolygonSet free = free_area_union(input, file);
  std::vector<CgalPwh> blocking =
      validated(input.solids, config.feature_tolerance_m, "solid", file);
  for (const auto& w : walls)
    blocking.emplace_back(exact::thick_segment(geometry::cgal::to_cgal(w.a),
                                               geometry::cgal::to_cgal(w.b),
                                               config.dangling_wall_thickness_m));
  PolygonSet blocked = union_of(blocking);
  if (!input.openings.empty())
    blocked.difference(
        union_of(validated(input.openings, config.feature_tolerance_m, "opening", file)));
  free.difference(blocked);
  std::vector<geometry::PolygonWithHoles> regions;
  exact::append_pieces(free, regions, file);
  if (regions.empty()) throw InputError(file, "free areas are empty after cutting the walls");
  return regions;
}

}  // namespace

std::vector<geometry::PolygonWithHoles> vector_free_regions(const VectorInput& input,
                                                            const VectorPlanConfig& config,
                                                            const std::string& file) {
  check_input(input, config, file);
  const std::vector<geometry::Segment2> walls =
      snap::snap_walls(wall_segments(input), config.snap_distance_m);
  const bool has_areas = !input.free_areas.empty() || !input.free_polygons.empty();
  if (walls.empty() && !has_areas) throw InputError(file, "no walls and no free areas");
  std::vector<geometry::PolygonWithHoles> regions =
      has_areas
          ? regions_from_areas(input, walls, config, file)
          : regions_from_walls(walls, solids_less_openings(input, config, file), config, file);
  std::stable_sort(regions.begin(), regions.end(), [](const auto& a, const auto& b) {
    return geometry::area(a) > geometry::area(b);
  });
  return regions;
}

}  // namespace fpx::floorplan
