#include "fpx/geometry/offset.hpp"

#include <cmath>
#include <polyclipping/clipper.hpp>
#include <stdexcept>

#include "fpx/geometry/validate.hpp"

namespace fpx::geometry {

namespace {

// Clipper works on integer coordinates: one unit is kUnit_m, taken relative
// to the region's bounding-box centre so that buildings up to ~200 m across
// stay in Clipper's 64-bit range (larger ones use its 128-bit arithmetic).
constexpr double kUnit_m = 1e-7;

// A miter that would reach farther than kMiterLimit * radius from the corner
// is squared off at the radius instead (Clipper's jtMiter rule).
constexpr double kMiterLimit = 2.0;

struct Frame {
  Point2 origin;
  ClipperLib::IntPoint to_int(const Point2& p) const {
    return {static_cast<ClipperLib::cInt>(std::llround((p.x() - origin.x()) / kUnit_m)),
            static_cast<ClipperLib::cInt>(std::llround((p.y() - origin.y()) / kUnit_m))};
  }
  Point2 to_metres(const ClipperLib::IntPoint& p) const {
    return {origin.x() + static_cast<double>(p.X) * kUnit_m,
            origin.y() + static_cast<double>(p.Y) * kUnit_m};
  }
};

ClipperLib::Path to_path(const Ring& ring, const Frame& frame) {
  ClipperLib::Path path;
  path.reserve(ring.points.size());
  for (const Point2& p : ring.points) path.push_back(frame.to_int(p));
  return path;
}

Ring to_ring(const ClipperLib::Path& path, const Frame& frame) {
  Ring ring;
  ring.points.reserve(path.size());
  for (const ClipperLib::IntPoint& p : path) ring.points.push_back(frame.to_metres(p));
  return ring;
}

// Clipper's tree alternates outer contours and holes; an island inside a
// hole is an outer contour again and becomes a region of its own.
void collect(const ClipperLib::PolyNode& node, const Frame& frame,
             std::vector<PolygonWithHoles>& out) {
  for (const ClipperLib::PolyNode* outer : node.Childs) {
    PolygonWithHoles region;
    region.outer = to_ring(outer->Contour, frame);
    for (const ClipperLib::PolyNode* hole : outer->Childs) {
      region.holes.push_back(to_ring(hole->Contour, frame));
      collect(*hole, frame, out);
    }
    normalize_orientation(region);
    out.push_back(std::move(region));
  }
}

}  // namespace

std::vector<PolygonWithHoles> shrink(const PolygonWithHoles& region, double radius_m) {
  if (!std::isfinite(radius_m) || radius_m < 0.0)
    throw std::invalid_argument("shrink: radius must be finite and >= 0");
  if (const auto problem = find_polygon_problem(region))
    throw std::invalid_argument("shrink: invalid region: " + *problem);
  if (radius_m == 0.0) return {region};
  const Eigen::AlignedBox2d box = bounding_box(region);
  // Every point of the region is within half the box's smaller side of a wall.
  if (radius_m > 0.5 * box.sizes().minCoeff()) return {};
  // Clipper's coordinates reach 4.6e18 units; beyond ~1e11 m the integers
  // would overflow before Clipper could reject them.
  constexpr double kMaxHalfExtent_m = 1e11;
  if (0.5 * box.sizes().maxCoeff() + radius_m > kMaxHalfExtent_m)
    throw std::invalid_argument("shrink: the region is too large (more than 1e11 m across)");
  const Frame frame{box.center()};
  ClipperLib::ClipperOffset offset(kMiterLimit);
  offset.AddPath(to_path(region.outer, frame), ClipperLib::jtMiter, ClipperLib::etClosedPolygon);
  for (const Ring& hole : region.holes)
    offset.AddPath(to_path(hole, frame), ClipperLib::jtMiter, ClipperLib::etClosedPolygon);
  ClipperLib::PolyTree tree;
  try {
    offset.Execute(tree, -radius_m / kUnit_m);
  } catch (const ClipperLib::clipperException&) {
    throw std::invalid_argument("shrink: the polygon offset failed on this region");
  }
  std::vector<PolygonWithHoles> result;
  collect(tree, frame, result);
  return result;
}

}  // namespace fpx::geometry
