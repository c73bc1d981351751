#include "coverage_wall_intervals.hpp"

#include <algorithm>
#include <cmath>

namespace fpx::coverage::detail {

namespace {

// Visibility vertices are exact points rounded to double, so an edge along a
// wall is off its line by ~1e-15 relative; anything within this distance of
// the wall's line counts as on it [m].
constexpr double kOnLine = 1e-7;

}  // namespace

WallIntervals::WallIntervals(std::vector<geometry::Segment2> walls) {
  walls_.reserve(walls.size());
  for (const auto& s : walls) {
    Wall w;
    w.segment = s;
    w.length = (s.b - s.a).norm();
    if (!(w.length > 0.0)) continue;
    w.direction = (s.b - s.a) / w.length;
    total_ += w.length;
    walls_.push_back(std::move(w));
  }
}

std::vector<std::size_t> WallIntervals::near(const geometry::Point2& viewpoint,
                                             double range) const {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < walls_.size(); ++i)
    if (point_segment_distance(viewpoint, walls_[i].segment) <= range + 1e-6) out.push_back(i);
  return out;
}

double WallIntervals::add(const geometry::Ring& piece, const std::vector<std::size_t>& candidates) {
  double added = 0.0;
  const auto& pts = piece.points;
  for (std::size_t e = 0; e < pts.size(); ++e) {
    const geometry::Point2& p = pts[e];
    const geometry::Point2& q = pts[(e + 1) % pts.size()];
    for (const std::size_t i : candidates) {
      const Wall& w = walls_[i];
      const geometry::Point2 normal(-w.direction.y(), w.direction.x());
      if (std::abs(normal.dot(p - w.segment.a)) > kOnLine ||
          std::abs(normal.dot(q - w.segment.a)) > kOnLine)
        continue;
      double t0 = w.direction.dot(p - w.segment.a);
      double t1 = w.direction.dot(q - w.segment.a);
      if (t0 > t1) std::swap(t0, t1);
      t0 = std::max(t0, 0.0);
      t1 = std::min(t1, w.length);
      if (t1 - t0 > kOnLine) added += mark(i, t0, t1);
    }
  }
  return added;
}

double WallIntervals::mark(std::size_t index, double t0, double t1) {
  auto& seen = walls_[index].seen;
  // Merge [t0, t1] with every interval it touches.
  auto first = std::lower_bound(
      seen.begin(), seen.end(), t0,
      [](const std::pair<double, double>& s, double t) { return s.second < t - kOnLine; });
  auto last = first;
  double before = 0.0;
  double lo = t0, hi = t1;
  while (last != seen.end() && last->first <= t1 + kOnLine) {
    before += last->second - last->first;
    lo = std::min(lo, last->first);
    hi = std::max(hi, last->second);
    ++last;
  }
  first = seen.erase(first, last);
  seen.insert(first, {lo, hi});
  const double added = (hi - lo) - before;
  seen_ += added;
  return added;
}

std::vector<geometry::Segment2> WallIntervals::seen_segments() const {
  std::vector<geometry::Segment2> out;
  for (const Wall& w : walls_)
    for (const auto& [t0, t1] : w.seen)
      out.push_back({w.segment.a + t0 * w.direction, w.segment.a + t1 * w.direction});
  return out;
}

std::vector<geometry::Segment2> WallIntervals::unseen_segments() const {
  std::vector<geometry::Segment2> out;
  for (const Wall& w : walls_) {
    double from = 0.0;
    auto gap = [&](double to) {
      if (to > from)
        out.push_back({w.segment.a + from * w.direction, w.segment.a + to * w.direction});
    };
    for (const auto& [t0, t1] : w.seen) {
      gap(t0);
      from = std::max(from, t1);
    }
    gap(w.length);
  }
  return out;
}

}  // namespace fpx::coverage::detail
