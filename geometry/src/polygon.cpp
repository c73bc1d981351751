#include "fpx/geometry/polygon.hpp"

#include <algorithm>

namespace fpx::geometry {

// Shoelace about the first vertex o: 2A = sum (p_i - o) x (p_{i+1} - o). The same
// value as about the origin, without the cancellation far from it (UTM coordinates).
double signed_area(const Ring& ring) {
  const auto& p = ring.points;
  if (p.empty()) return 0.0;
  const Point2 o = p.front();
  double twice_area = 0.0;
  for (std::size_t i = 0, n = p.size(); i < n; ++i) {
    const Point2 a = p[i] - o;
    const Point2 b = p[(i + 1) % n] - o;
    twice_area += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * twice_area;
}

double area(const PolygonWithHoles& polygon) {
  double a = std::abs(signed_area(polygon.outer));
  for (const Ring& hole : polygon.holes) a -= std::abs(signed_area(hole));
  return a;
}

double perimeter(const Ring& ring) {
  const auto& p = ring.points;
  double length = 0.0;
  for (std::size_t i = 0, n = p.size(); i < n; ++i) length += (p[(i + 1) % n] - p[i]).norm();
  return length;
}

double boundary_length(const PolygonWithHoles& polygon) {
  double length = perimeter(polygon.outer);
  for (const Ring& hole : polygon.holes) length += perimeter(hole);
  return length;
}

Eigen::AlignedBox2d bounding_box(const PolygonWithHoles& polygon) {
  Eigen::AlignedBox2d box;
  for (const Point2& p : polygon.outer.points) box.extend(p);
  return box;
}

std::size_t vertex_count(const PolygonWithHoles& polygon) {
  std::size_t n = polygon.outer.points.size();
  for (const Ring& hole : polygon.holes) n += hole.points.size();
  return n;
}

void normalize_orientation(PolygonWithHoles& polygon) {
  if (signed_area(polygon.outer) < 0.0)
    std::reverse(polygon.outer.points.begin(), polygon.outer.points.end());
  for (Ring& hole : polygon.holes)
    if (signed_area(hole) > 0.0) std::reverse(hole.points.begin(), hole.points.end());
}

std::vector<Segment2> boundary_segments(const PolygonWithHoles& polygon) {
  std::vector<Segment2> segments;
  auto add_ring = [&](const Ring& ring) {
    const auto& p = ring.points;
    for (std::size_t i = 0, n = p.size(); i < n; ++i) segments.push_back({p[i], p[(i + 1) % n]});
  };
  add_ring(polygon.outer);
  for (const Ring& hole : polygon.holes) add_ring(hole);
  return segments;
}

double point_segment_distance(const Point2& p, const Segment2& s) {
  const Point2 d = s.b - s.a;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - s.a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (s.a + t * d - p).norm();
}

}  // namespace fpx::geometry
