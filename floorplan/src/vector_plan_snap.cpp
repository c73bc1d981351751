#include "vector_plan_snap.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace fpx::floorplan::snap {

namespace {

using geometry::Point2;
using geometry::Segment2;
using Cell = std::pair<long long, long long>;

Cell cell_of(const Point2& p, double size) {
  return {static_cast<long long>(std::floor(p.x() / size)),
          static_cast<long long>(std::floor(p.y() / size))};
}

void merge_ends(std::vector<Segment2>& walls, double tolerance) {
  std::map<Cell, std::vector<Point2>> kept;  // representatives by cell of size `tolerance`
  const auto snap = [&](Point2& p) {
    const Cell c = cell_of(p, tolerance);
    for (long long dx = -1; dx <= 1; ++dx) {
      for (long long dy = -1; dy <= 1; ++dy) {
        const auto it = kept.find({c.first + dx, c.second + dy});
        if (it == kept.end()) continue;
        for (const Point2& r : it->second) {
          if ((r - p).norm() <= tolerance) {
            p = r;
            return;
          }
        }
      }
    }
    kept[c].push_back(p);
  };
  for (Segment2& w : walls) {
    snap(w.a);
    snap(w.b);
  }
}

std::vector<Point2> free_ends(const std::vector<Segment2>& walls) {
  std::map<std::pair<double, double>, int> degree;
  for (const Segment2& w : walls) {
    ++degree[{w.a.x(), w.a.y()}];
    ++degree[{w.b.x(), w.b.y()}];
  }
  std::vector<Point2> ends;
  for (const auto& [p, n] : degree)
    if (n == 1) ends.emplace_back(p.first, p.second);
  return ends;
}

// Segments by the cells of a coarse grid their (widened) bounding boxes cover.
class SegmentGrid {
 public:
  SegmentGrid(const std::vector<Segment2>& walls, double margin) {
    Eigen::AlignedBox2d box;
    for (const Segment2& w : walls) box.extend(w.a).extend(w.b);
    size_ = std::max(
        {4.0 * margin, box.diagonal().norm() / std::sqrt(static_cast<double>(walls.size())), 1e-3});
    for (std::size_t i = 0; i < walls.size(); ++i) {
      const Point2 lo = walls[i].a.cwiseMin(walls[i].b) - Point2::Constant(margin);
      const Point2 hi = walls[i].a.cwiseMax(walls[i].b) + Point2::Constant(margin);
      const Cell a = cell_of(lo, size_), b = cell_of(hi, size_);
      for (long long x = a.first; x <= b.first; ++x)
        for (long long y = a.second; y <= b.second; ++y) cells_[{x, y}].push_back(i);
    }
  }
  const std::vector<std::size_t>& near(const Point2& p) const {
    static const std::vector<std::size_t> none;
    const auto it = cells_.find(cell_of(p, size_));
    return it == cells_.end() ? none : it->second;
  }

 private:
  double size_ = 1.0;
  std::map<Cell, std::vector<std::size_t>> cells_;
};

void split_at_free_ends(std::vector<Segment2>& walls, double tolerance) {
  const std::vector<Point2> ends = free_ends(walls);
  if (ends.empty()) return;
  const SegmentGrid grid(walls, tolerance);
  std::vector<std::vector<Point2>> splits(walls.size());
  for (const Point2& e : ends) {
    for (const std::size_t i : grid.near(e)) {
      const Segment2& w = walls[i];
      if (e == w.a || e == w.b || geometry::point_segment_distance(e, w) > tolerance) continue;
      splits[i].push_back(e);
    }
  }
  std::vector<Segment2> out;
  for (std::size_t i = 0; i < walls.size(); ++i) {
    const Segment2& w = walls[i];
    std::vector<Point2>& cuts = splits[i];
    const Point2 d = w.b - w.a;
    std::sort(cuts.begin(), cuts.end(), [&](const Point2& p, const Point2& q) {
      return (p - w.a).dot(d) < (q - w.a).dot(d);
    });
    Point2 from = w.a;
    for (const Point2& c : cuts) {
      out.push_back({from, c});
      from = c;
    }
    out.push_back({from, w.b});
  }
  walls = std::move(out);
}

}  // namespace

std::vector<Segment2> snap_walls(std::vector<Segment2> walls, double tolerance) {
  if (tolerance > 0.0 && !walls.empty()) {
    merge_ends(walls, tolerance);
    split_at_free_ends(walls, tolerance);
  }
  std::erase_if(walls, [](const Segment2& s) { return (s.b - s.a).norm() < kNoiseLength_m; });
  return walls;
}

}  // namespace fpx::floorplan::snap
