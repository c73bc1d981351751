#include "boundary_index.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace fpx::geometry::detail {

namespace {

EpickPoint to_epick(const Point2& p) { return {p.x(), p.y()}; }

CGAL::Orientation orient(const EpickPoint& a, const EpickPoint& b, const EpickPoint& c) {
  return CGAL::orientation(a, b, c);
}

// x lies on the closed segment [a, b] (exact).
bool on_segment(const EpickPoint& a, const EpickPoint& b, const EpickPoint& x) {
  return orient(a, b, x) == CGAL::COLLINEAR && CGAL::collinear_are_ordered_along_line(a, x, b);
}

// CSR from (bucket, item) pairs.
void build_csr(std::size_t buckets, std::vector<std::pair<std::uint32_t, std::uint32_t>>& pairs,
               std::vector<std::uint32_t>& start, std::vector<std::uint32_t>& items) {
  start.assign(buckets + 1, 0);
  for (const auto& [bucket, item] : pairs) ++start[bucket + 1];
  for (std::size_t i = 0; i < buckets; ++i) start[i + 1] += start[i];
  items.resize(pairs.size());
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (const auto& [bucket, item] : pairs) items[fill[bucket]++] = item;
}

}  // namespace

BoundaryIndex::BoundaryIndex(const PolygonWithHoles& region, double cell_m) {
  auto add_ring = [&](const Ring& ring) {
    const auto& pts = ring.points;
    const std::size_t n = pts.size();
    const std::size_t first = vertices_.size();
    for (std::size_t i = 0; i < n; ++i) {
      BoundaryVertex v;
      v.p = to_epick(pts[i]);
      v.prev = to_epick(pts[(i + n - 1) % n]);
      v.next = to_epick(pts[(i + 1) % n]);
      // Free space is left of prev -> p -> next, so a right turn is reflex.
      v.reflex = orient(v.prev, v.p, v.next) == CGAL::RIGHT_TURN;
      vertices_.push_back(v);
    }
    for (std::size_t i = 0; i < n; ++i)
      edges_.push_back({vertices_[first + i].p, vertices_[first + i].next,
                        static_cast<std::uint32_t>(first + i)});
  };
  add_ring(region.outer);
  for (const Ring& hole : region.holes) add_ring(hole);

  const Eigen::AlignedBox2d box = bounding_box(region);
  const double width = std::max(box.sizes().x(), 1e-9);
  const double height = std::max(box.sizes().y(), 1e-9);
  if (!(cell_m > 0.0)) {
    // About two edges per cell: cell^2 * edges / 2 = area.
    cell_m = std::sqrt(2.0 * width * height /
                       static_cast<double>(std::max<std::size_t>(edges_.size(), 1)));
  }
  // Cap the grid at 2048 x 2048 cells.
  cell_ = std::max({cell_m, width / 2048.0, height / 2048.0});
  min_x_ = box.min().x();
  min_y_ = box.min().y();
  nx_ = static_cast<int>(std::floor(width / cell_)) + 1;
  ny_ = static_cast<int>(std::floor(height / cell_)) + 1;

  std::vector<std::pair<std::uint32_t, std::uint32_t>> cell_pairs;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> row_pairs;
  for (std::uint32_t e = 0; e < edges_.size(); ++e) {
    const Point2 p(edges_[e].p.x(), edges_[e].p.y());
    const Point2 q(edges_[e].q.x(), edges_[e].q.y());
    for_each_cell(p, q, 0, [&](int cell) {
      cell_pairs.emplace_back(static_cast<std::uint32_t>(cell), e);
      return true;
    });
    for (int r = row(std::min(p.y(), q.y())), r1 = row(std::max(p.y(), q.y())); r <= r1; ++r)
      row_pairs.emplace_back(static_cast<std::uint32_t>(r), e);
  }
  // An edge may be reported twice for one cell by the padded traversal; drop duplicates.
  std::sort(cell_pairs.begin(), cell_pairs.end());
  cell_pairs.erase(std::unique(cell_pairs.begin(), cell_pairs.end()), cell_pairs.end());
  build_csr(static_cast<std::size_t>(nx_) * ny_, cell_pairs, cell_start_, cell_edges_);
  build_csr(static_cast<std::size_t>(ny_), row_pairs, row_start_, row_edges_);
}

int BoundaryIndex::column(double x) const {
  const double c = std::floor((x - min_x_) / cell_);
  return static_cast<int>(std::clamp(c, 0.0, static_cast<double>(nx_ - 1)));
}

int BoundaryIndex::row(double y) const {
  const double r = std::floor((y - min_y_) / cell_);
  return static_cast<int>(std::clamp(r, 0.0, static_cast<double>(ny_ - 1)));
}

template <class Visit>
bool BoundaryIndex::for_each_cell(const Point2& a, const Point2& b, int pad, Visit&& visit) const {
  const double inf = std::numeric_limits<double>::infinity();
  const double y_lo = std::min(a.y(), b.y());
  const double y_hi = std::max(a.y(), b.y());
  const double slack = 1e-9 * cell_;  // rows are widened by a hair against rounding
  const int r_lo = row(y_lo - slack);
  const int r_hi = row(y_hi + slack);
  const bool up = b.y() >= a.y();
  const bool right = b.x() >= a.x();
  for (int k = 0; k <= r_hi - r_lo; ++k) {
    const int r = up ? r_lo + k : r_hi - k;
    // The part of the segment inside this row's band (outer rows extend to infinity).
    const double band_lo = std::max(r == 0 ? -inf : min_y_ + r * cell_, y_lo);
    const double band_hi = std::min(r == ny_ - 1 ? inf : min_y_ + (r + 1) * cell_, y_hi);
    double x0 = std::min(a.x(), b.x());
    double x1 = std::max(a.x(), b.x());
    if (a.y() != b.y()) {
      // x(y) = a.x + (b.x - a.x) (y - a.y) / (b.y - a.y)
      const double slope = (b.x() - a.x()) / (b.y() - a.y());
      const double xa = a.x() + slope * (band_lo - a.y());
      const double xb = a.x() + slope * (band_hi - a.y());
      x0 = std::max(x0, std::min(xa, xb));
      x1 = std::min(x1, std::max(xa, xb));
      if (x0 > x1) std::swap(x0, x1);
    }
    const int c0 = std::max(column(x0) - pad, 0);
    const int c1 = std::min(column(x1) + pad, nx_ - 1);
    for (int j = 0; j <= c1 - c0; ++j) {
      const int c = right ? c0 + j : c1 - j;
      if (!visit(r * nx_ + c)) return false;
    }
  }
  return true;
}

bool BoundaryIndex::contains(const Point2& point) const {
  const EpickPoint p = to_epick(point);
  const int r = row(point.y());
  bool inside = false;
  // Crossing number of the ray from p towards +x, with the half-open rule on y;
  // every edge straddling y = p.y is in p's row list exactly once.
  for (std::uint32_t k = row_start_[r]; k < row_start_[r + 1]; ++k) {
    const Edge& e = edges_[row_edges_[k]];
    if (on_segment(e.p, e.q, p)) return true;
    const bool p_above = e.p.y() > p.y();
    const bool q_above = e.q.y() > p.y();
    if (p_above == q_above) continue;
    const EpickPoint& lower = p_above ? e.q : e.p;
    const EpickPoint& upper = p_above ? e.p : e.q;
    // p left of the upward edge <=> the edge crosses the ray right of p.
    if (orient(lower, upper, p) == CGAL::LEFT_TURN) inside = !inside;
  }
  return inside;
}

bool BoundaryIndex::visible(const Point2& a, const Point2& b) const {
  return contains(a) && segment_clear_from(a, b);
}

bool BoundaryIndex::vertex_cone_contains(const BoundaryVertex& v, const EpickPoint& target) const {
  // The free region near v is the angular sector swept counter-clockwise from
  // u = next - p to w = prev - p. Direction d = target - p is tested with
  // orientations only: sign cross(u, d) = orient(p, next, target), etc.
  const CGAL::Orientation turn = orient(v.p, v.next, v.prev);  // sign cross(u, w)
  if (turn == CGAL::LEFT_TURN)  // convex sector: cross(u,d) >= 0 and cross(d,w) >= 0
    return orient(v.p, v.next, target) != CGAL::RIGHT_TURN &&
           orient(v.p, target, v.prev) != CGAL::RIGHT_TURN;
  if (turn == CGAL::RIGHT_TURN)  // reflex: not strictly inside the convex complement w -> u
    return !(orient(v.p, v.prev, target) == CGAL::LEFT_TURN &&
             orient(v.p, target, v.next) == CGAL::LEFT_TURN);
  // Collinear neighbours: a straight vertex (half-plane) or a degenerate spike.
  if (CGAL::collinear_are_ordered_along_line(v.prev, v.p, v.next))
    return orient(v.p, v.next, target) != CGAL::RIGHT_TURN;
  return false;
}

bool BoundaryIndex::segment_clear_from(const Point2& a_in, const Point2& b_in) const {
  if (a_in == b_in) return true;
  const EpickPoint a = to_epick(a_in);
  const EpickPoint b = to_epick(b_in);
  // The segment meets the boundary only at boundary vertices lying on it, at a
  // and b, or along collinear overlaps. Between consecutive touch points it is
  // wholly inside or wholly outside, so it suffices to (1) reject any proper
  // crossing and (2) check, at every touch point x != b, that the direction
  // towards b enters the local free cone at x.
  auto interior_of = [](const Edge& e, const EpickPoint& x) {
    return x != e.p && x != e.q && on_segment(e.p, e.q, x);
  };
  std::vector<EpickPoint> touches;  // boundary vertices on (a, b); rarely any
  const bool clear = for_each_cell(a_in, b_in, 1, [&](int cell) {
    for (std::uint32_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
      const Edge& e = edges_[cell_edges_[k]];
      const CGAL::Orientation o1 = orient(a, b, e.p);
      const CGAL::Orientation o2 = orient(a, b, e.q);
      if (o1 != CGAL::COLLINEAR && o2 != CGAL::COLLINEAR && o1 != o2) {
        const CGAL::Orientation o3 = orient(e.p, e.q, a);
        const CGAL::Orientation o4 = orient(e.p, e.q, b);
        if (o3 != CGAL::COLLINEAR && o4 != CGAL::COLLINEAR && o3 != o4) return false;
      }
      if (o1 == CGAL::COLLINEAR && e.p != b && CGAL::collinear_are_ordered_along_line(a, e.p, b)) {
        if (!vertex_cone_contains(vertices_[e.vertex], b)) return false;
        if (e.p != a) touches.push_back(e.p);
      }
      // a in the open interior of an edge: the direction towards b must not
      // leave the closed half-plane left of it; as a lies on line pq this is
      // orient(p, q, b) >= 0.
      if (orient(e.p, e.q, b) == CGAL::RIGHT_TURN && interior_of(e, a)) return false;
    }
    return true;
  });
  if (!clear) return false;
  if (touches.empty()) return true;
  // A vertex on (a, b) that lies in the open interior of another ring's edge
  // (rings touching): the same half-plane test there. Such a vertex is in a
  // cell the segment visits, so the edge is among the visited candidates.
  return for_each_cell(a_in, b_in, 1, [&](int cell) {
    for (std::uint32_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
      const Edge& e = edges_[cell_edges_[k]];
      if (orient(e.p, e.q, b) != CGAL::RIGHT_TURN) continue;
      for (const EpickPoint& x : touches)
        if (interior_of(e, x)) return false;
    }
    return true;
  });
}

bool BoundaryIndex::tangent_at(std::size_t vertex, const Point2& other) const {
  const BoundaryVertex& v = vertices_[vertex];
  const EpickPoint o = to_epick(other);
  const CGAL::Orientation o1 = orient(v.p, o, v.prev);
  const CGAL::Orientation o2 = orient(v.p, o, v.next);
  return o1 == CGAL::COLLINEAR || o2 == CGAL::COLLINEAR || o1 == o2;
}

}  // namespace fpx::geometry::detail
