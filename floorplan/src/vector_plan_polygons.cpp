#include "vector_plan_polygons.hpp"

#include <cmath>
#include <map>
#include <sstream>
#include <utility>

#include "fpx/geometry/input_error.hpp"
#include "fpx/geometry/validate.hpp"

namespace fpx::floorplan::exact {

namespace {

using geometry::Point2;
using geometry::PolygonWithHoles;
using geometry::Ring;

// |d| in doubles with the exact sign of d (the lazy kernel's double may be off near 0).
double signed_magnitude(const Kernel::FT& d, double& magnitude) {
  const int sign = static_cast<int>(CGAL::sign(d));
  magnitude = sign == 0 ? 0.0 : std::abs(CGAL::to_double(d));
  return static_cast<double>(sign);
}

// Removes repeated vertices and zero-width folds (a, b, a) along the ring, its
// closing edge included.
Ring clean(const Ring& ring) {
  std::vector<Point2> q;
  for (const Point2& v : ring.points) {
    if (!q.empty() && q.back() == v) continue;
    if (q.size() >= 2 && q[q.size() - 2] == v) {
      q.pop_back();  // a, b, a: the fold b goes, a stays
      continue;
    }
    q.push_back(v);
  }
  bool changed = true;
  while (changed && q.size() >= 3) {
    changed = false;
    if (q.front() == q.back()) {
      q.pop_back();
      changed = true;
    } else if (q[1] == q.back()) {  // fold at q[0]
      q.erase(q.begin());
      q.pop_back();
      changed = true;
    } else if (q.front() == q[q.size() - 2]) {  // fold at the last vertex
      q.pop_back();
      changed = true;
    }
  }
  return Ring{q.size() >= 3 ? std::move(q) : std::vector<Point2>{}};
}

// Splits a ring at every vertex it visits twice into loops that visit each vertex once.
void split_at_repeats(const Ring& ring, std::vector<Ring>& loops) {
  std::vector<Point2> path;
  std::map<std::pair<double, double>, std::size_t> at;  // vertex -> index in `path`
  for (const Point2& v : ring.points) {
    const auto key = std::make_pair(v.x(), v.y());
    const auto it = at.find(key);
    if (it == at.end()) {
      at.emplace(key, path.size());
      path.push_back(v);
      continue;
    }
    const std::size_t first = it->second;
    Ring loop{{path.begin() + static_cast<long>(first), path.end()}};
    for (std::size_t i = first + 1; i < path.size(); ++i) at.erase({path[i].x(), path[i].y()});
    path.resize(first + 1);
    if (loop.points.size() >= 3) loops.push_back(std::move(loop));
  }
  if (path.size() >= 3) loops.push_back(Ring{std::move(path)});
}

geometry::cgal::Polygon to_exact(const Ring& ring) { return geometry::cgal::to_cgal(ring); }

// Counter-clockwise loops are outer rings, clockwise loops holes of the smallest
// outer ring that contains them (tested at the midpoint of a hole edge).
std::vector<PolygonWithHoles> assemble(const std::vector<Ring>& loops) {
  std::vector<PolygonWithHoles> polygons;
  std::vector<geometry::cgal::Polygon> outers;
  for (const Ring& loop : loops) {
    if (geometry::signed_area(loop) > 0.0) {
      polygons.push_back({loop, {}});
      outers.push_back(to_exact(loop));
    }
  }
  for (const Ring& loop : loops) {
    if (!(geometry::signed_area(loop) < 0.0)) continue;
    const Point2 probe = 0.5 * (loop.points[0] + loop.points[1]);
    std::size_t best = polygons.size();
    for (std::size_t i = 0; i < polygons.size(); ++i) {
      if (outers[i].bounded_side(geometry::cgal::to_cgal(probe)) != CGAL::ON_BOUNDED_SIDE) continue;
      if (best == polygons.size() ||
          geometry::signed_area(polygons[i].outer) < geometry::signed_area(polygons[best].outer))
        best = i;
    }
    if (best < polygons.size()) polygons[best].holes.push_back(loop);
  }
  return polygons;
}

std::string where(const PolygonWithHoles& p) {
  std::ostringstream s;
  const Eigen::AlignedBox2d box = geometry::bounding_box(p);
  s << "free region near (" << box.center().x() << ", " << box.center().y() << ") m";
  return s.str();
}

void append_repaired(const PolygonWithHoles& piece, std::vector<PolygonWithHoles>& out,
                     const std::string& file) {
  std::vector<Ring> loops;
  split_at_repeats(clean(piece.outer), loops);
  for (const Ring& hole : piece.holes) {
    const Ring cleaned = clean(hole);
    if (std::abs(geometry::signed_area(cleaned)) >= kNegligibleArea_m2)
      split_at_repeats(cleaned, loops);
  }
  for (PolygonWithHoles& p : assemble(loops)) {
    std::erase_if(p.holes, [](const Ring& h) {
      return std::abs(geometry::signed_area(h)) < kNegligibleArea_m2;
    });
    const auto problem = geometry::find_polygon_problem(p);
    if (!problem) {
      out.push_back(std::move(p));
    } else if (geometry::area(p) >= kNegligibleArea_m2) {
      throw geometry::InputError(file, where(p) + " is not a valid polygon in double precision (" +
                                           *problem +
                                           "): walls closer than the rounding of coordinates");
    }
  }
}

}  // namespace

geometry::cgal::Polygon thick_segment(const Point& a, const Point& b, double thickness) {
  const double h = 0.5 * thickness;
  double mx = 0.0, my = 0.0;
  const double sx = signed_magnitude(b.x() - a.x(), mx);
  const double sy = signed_magnitude(b.y() - a.y(), my);
  double length = std::hypot(mx, my);
  if (!(length > 0.0) || !std::isfinite(length)) {  // below or beyond doubles: signs only
    mx = std::abs(sx);
    my = std::abs(sy);
    length = std::hypot(mx, my);
  }
  const Kernel::Vector_2 w =
      length > 0.0 ? Kernel::Vector_2(sx * (h * (mx / length)), sy * (h * (my / length)))
                   : Kernel::Vector_2(h, 0.0);
  const Kernel::Vector_2 n = w.perpendicular(CGAL::COUNTERCLOCKWISE);
  geometry::cgal::Polygon rect;
  rect.push_back(a - w - n);
  rect.push_back(b + w - n);
  rect.push_back(b + w + n);
  rect.push_back(a - w + n);
  return rect;
}

void append_pieces(const PolygonSet& set, std::vector<PolygonWithHoles>& out,
                   const std::string& file) {
  std::vector<geometry::cgal::PolygonWithHoles> pieces;
  set.polygons_with_holes(std::back_inserter(pieces));
  for (const auto& exact_piece : pieces) {
    // CGAL's pieces are counter-clockwise with clockwise holes; the check is exact.
    PolygonWithHoles piece = geometry::cgal::to_polygon(exact_piece);
    if (!geometry::find_polygon_problem(piece))
      out.push_back(std::move(piece));
    else
      append_repaired(piece, out, file);
  }
}

}  // namespace fpx::floorplan::exact
