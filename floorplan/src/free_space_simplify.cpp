#include "free_space_simplify.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

namespace fpx::floorplan::detail {

namespace {

using geometry::Point2;
using geometry::Ring;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;

constexpr std::size_t kMaxChain = 512;  // vertices one chord may replace [count]

CGAL::Orientation orient(const Point2& a, const Point2& b, const Point2& c) {
  return CGAL::orientation(K::Point_2(a.x(), a.y()), K::Point_2(b.x(), b.y()),
                           K::Point_2(c.x(), c.y()));
}

/// Uniform grid over every vertex of every ring, to find the vertices inside
/// the sliver a chord cuts off.
class VertexGrid {
 public:
  VertexGrid(const std::vector<const Ring*>& rings, double cell_m) : cell_(cell_m) {
    for (const Ring* r : rings)
      for (const Point2& p : r->points) box_.extend(p);
    nx_ = static_cast<int>(box_.sizes().x() / cell_) + 1;
    ny_ = static_cast<int>(box_.sizes().y() / cell_) + 1;
    cells_.resize(static_cast<std::size_t>(nx_) * ny_);
    for (std::uint32_t ring = 0; ring < rings.size(); ++ring)
      for (std::uint32_t i = 0; i < rings[ring]->points.size(); ++i)
        cells_[index(column(rings[ring]->points[i].x()), row(rings[ring]->points[i].y()))]
            .push_back({ring, i});
  }

  struct Id {
    std::uint32_t ring;
    std::uint32_t vertex;
  };

  template <class Visit>
  bool all_in_box(const Eigen::AlignedBox2d& box, Visit&& visit) const {
    for (int y = row(box.min().y()); y <= row(box.max().y()); ++y)
      for (int x = column(box.min().x()); x <= column(box.max().x()); ++x)
        for (const Id& id : cells_[index(x, y)])
          if (!visit(id)) return false;
    return true;
  }

 private:
  int column(double x) const {
    return std::clamp(static_cast<int>(std::floor((x - box_.min().x()) / cell_)), 0, nx_ - 1);
  }
  int row(double y) const {
    return std::clamp(static_cast<int>(std::floor((y - box_.min().y()) / cell_)), 0, ny_ - 1);
  }
  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * nx_ + x; }

  Eigen::AlignedBox2d box_;
  double cell_;
  int nx_ = 1;
  int ny_ = 1;
  std::vector<std::vector<Id>> cells_;
};

struct RingView {
  const Ring& ring;
  std::uint32_t id;
  std::size_t n() const { return ring.points.size(); }
  const Point2& at(std::size_t k) const { return ring.points[k % n()]; }
};

/// The chain from vertex i to vertex j (j > i, indices mod n) may become the
/// chord i -> j: exact checks that every vertex strictly between lies on the
/// obstacle side of the chord or on it, within `tol` of the chord segment, and
/// that no other vertex lies in the closed sliver between chain and chord.
bool chord_ok(const RingView& r, std::size_t i, std::size_t j, double tol, const VertexGrid& grid,
              const std::vector<const Ring*>& rings) {
  const Point2& a = r.at(i);
  const Point2& c = r.at(j);
  const Point2 d = c - a;
  const double len2 = d.squaredNorm();
  if (len2 <= 0.0) return false;
  std::vector<K::Point_2> sliver{{a.x(), a.y()}};
  Eigen::AlignedBox2d box(a);
  box.extend(c);
  for (std::size_t k = i + 1; k < j; ++k) {
    const Point2& b = r.at(k);
    if (orient(a, c, b) == CGAL::LEFT_TURN) return false;  // removing b would free obstacle
    const double t = (b - a).dot(d) / len2;
    if (t < 0.0 || t > 1.0) return false;
    if (std::abs(d.x() * (b - a).y() - d.y() * (b - a).x()) > tol * std::sqrt(len2)) return false;
    sliver.emplace_back(b.x(), b.y());
    box.extend(b);
  }
  sliver.emplace_back(c.x(), c.y());
  const std::size_t n = r.n();
  return grid.all_in_box(box, [&](const VertexGrid::Id& id) {
    if (id.ring == r.id) {
      // The chain's own vertices (i..j mod n) bound the sliver.
      const std::size_t offset = (id.vertex + n - i % n) % n;
      if (offset <= j - i) return true;
    }
    const Point2& p = rings[id.ring]->points[id.vertex];
    return CGAL::bounded_side_2(sliver.begin(), sliver.end(), K::Point_2(p.x(), p.y())) ==
           CGAL::ON_UNBOUNDED_SIDE;
  });
}

/// Candidate chord ends after i, farthest first, by a floating-point cone test:
/// the chord direction must stay within [dir(b), dir(b) + asin(tol / |b - a|)]
/// of every vertex b it passes (on the free side, within tol).
std::vector<std::size_t> chord_candidates(const RingView& r, std::size_t i, std::size_t last,
                                          double tol) {
  const Point2& a = r.at(i);
  const Point2 ref = r.at(i + 1) - a;
  const double ref_angle = std::atan2(ref.y(), ref.x());
  auto relative = [&](const Point2& v) {
    double t = std::atan2(v.y(), v.x()) - ref_angle;
    if (t > std::numbers::pi) t -= 2.0 * std::numbers::pi;
    if (t <= -std::numbers::pi) t += 2.0 * std::numbers::pi;
    return t;
  };
  constexpr double kSlack = 1e-9;  // the exact check decides borderline cases
  double lo = -std::numbers::pi, hi = std::numbers::pi;
  std::vector<std::size_t> out;
  for (std::size_t j = i + 2; j <= last && j - i <= kMaxChain; ++j) {
    const Point2 b = r.at(j - 1) - a;
    const double dist = b.norm();
    if (dist <= 0.0) break;
    const double theta = relative(b);
    lo = std::max(lo, theta - kSlack);
    hi = std::min(hi, theta + (dist > tol ? std::asin(tol / dist) : std::numbers::pi / 2) + kSlack);
    if (lo > hi) break;
    const double phi = relative(r.at(j) - a);
    if (phi >= lo && phi <= hi) out.push_back(j);
  }
  std::reverse(out.begin(), out.end());
  return out;
}

/// Index of a vertex that stays (an obstacle corner), else 0.
std::size_t anchor_of(const Ring& ring) {
  const std::size_t n = ring.points.size();
  for (std::size_t k = 0; k < n; ++k)
    if (orient(ring.points[(k + n - 1) % n], ring.points[k], ring.points[(k + 1) % n]) ==
        CGAL::RIGHT_TURN)
      return k;
  return 0;
}

Ring simplify_ring(const RingView& r, double tol, const VertexGrid& grid,
                   const std::vector<const Ring*>& rings) {
  const std::size_t n = r.n();
  const std::size_t start = anchor_of(r.ring);
  Ring out;
  for (std::size_t i = start; i < start + n;) {
    out.points.push_back(r.at(i));
    std::size_t next = i + 1;
    for (std::size_t j : chord_candidates(r, i, start + n, tol))
      if (chord_ok(r, i, j, tol, grid, rings)) {
        next = j;
        break;
      }
    i = next;
  }
  const double before = geometry::signed_area(r.ring);
  const double after = geometry::signed_area(out);
  // A ring reduced to a sliver keeps its input (holes never shrink anyway).
  if (out.points.size() < 3 || (after > 0.0) != (before > 0.0) || std::abs(after) <= 0.0)
    return r.ring;
  return out;
}

}  // namespace

geometry::PolygonWithHoles simplify_free_inward(const geometry::PolygonWithHoles& region,
                                                double tolerance_m) {
  if (!(tolerance_m > 0.0)) return region;
  std::vector<const Ring*> rings{&region.outer};
  for (const Ring& h : region.holes) rings.push_back(&h);
  std::size_t vertices = 0;
  for (const Ring* r : rings) vertices += r->points.size();
  const Eigen::AlignedBox2d box = geometry::bounding_box(region);
  // About four vertices per cell, and never finer than the tolerance.
  const double cell =
      std::max(tolerance_m, std::sqrt(4.0 * std::max(box.volume(), 1e-12) /
                                      static_cast<double>(std::max<std::size_t>(vertices, 1))));
  const VertexGrid grid(rings, cell);
  geometry::PolygonWithHoles out;
  out.outer = simplify_ring({region.outer, 0}, tolerance_m, grid, rings);
  for (std::uint32_t h = 0; h < region.holes.size(); ++h)
    out.holes.push_back(simplify_ring({region.holes[h], h + 1}, tolerance_m, grid, rings));
  return out;
}

}  // namespace fpx::floorplan::detail
