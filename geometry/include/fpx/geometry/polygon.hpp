#pragma once
// Plain double-precision polygon types shared by every module. Exact CGAL
// types live behind fpx/geometry/cgal_types.hpp and are converted at the
// boundary: exact predicates decide, doubles are what we store and print.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace fpx::geometry {

using Point2 = Eigen::Vector2d;

/// A closed ring of vertices (the closing edge back to the first vertex is implicit).
struct Ring {
  std::vector<Point2> points;
};

/// A polygon with holes. By convention `outer` is counter-clockwise and every
/// hole is clockwise (as CGAL's Polygon_with_holes_2 expects).
struct PolygonWithHoles {
  Ring outer;
  std::vector<Ring> holes;
};

/// Signed area of a ring (shoelace), positive when counter-clockwise [m^2].
double signed_area(const Ring& ring);
/// Area of the outer ring minus the holes [m^2].
double area(const PolygonWithHoles& polygon);
/// Length of the closed ring [m].
double perimeter(const Ring& ring);
/// Total boundary length, outer plus holes [m].
double boundary_length(const PolygonWithHoles& polygon);
/// Axis-aligned bounding box of the outer ring.
Eigen::AlignedBox2d bounding_box(const PolygonWithHoles& polygon);
/// Number of vertices over all rings.
std::size_t vertex_count(const PolygonWithHoles& polygon);
/// Reverses rings as needed so that outer is CCW and holes are CW.
void normalize_orientation(PolygonWithHoles& polygon);

/// A 2D segment (e.g. a wall) [m].
struct Segment2 {
  Point2 a;
  Point2 b;
};

/// All boundary edges of the polygon (outer and holes) as segments.
std::vector<Segment2> boundary_segments(const PolygonWithHoles& polygon);

/// Euclidean distance from p to the closed segment s [m].
double point_segment_distance(const Point2& p, const Segment2& s);

}  // namespace fpx::geometry
