#include "fpx/geometry/grid_ray.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <random>
#include <set>
#include <utility>
#include <vector>

namespace fpx::geometry {
namespace {

using Cells = std::vector<std::pair<int, int>>;

Cells walk(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& origin,
           double cell) {
  Cells out;
  walk_grid_segment(a, b, origin, cell, [&](int c, int r) {
    out.emplace_back(c, r);
    return true;
  });
  return out;
}

// Length of the segment a -> b inside the square [lo, lo + side]^2
// (Liang-Barsky clipping); negative when it misses the square.
double clipped_length(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& lo,
                      double side) {
  double t0 = 0.0, t1 = 1.0;
  const Eigen::Vector2d d = b - a;
  for (int axis = 0; axis < 2; ++axis) {
    const double lo_a = lo[axis], hi_a = lo[axis] + side;
    if (d[axis] == 0.0) {
      if (a[axis] < lo_a || a[axis] > hi_a) return -1.0;
      continue;
    }
    double ta = (lo_a - a[axis]) / d[axis], tb = (hi_a - a[axis]) / d[axis];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t1 < t0 ? -1.0 : (t1 - t0) * d.norm();
}

TEST(WalkGridSegment, AHorizontalSegmentVisitsTheCellsOfItsRow) {
  const Cells cells = walk({0.05, 0.25}, {0.42, 0.25}, {0.0, 0.0}, 0.1);
  EXPECT_EQ(cells, (Cells{{0, 2}, {1, 2}, {2, 2}, {3, 2}, {4, 2}}));
}

TEST(WalkGridSegment, BackwardsAndDiagonal) {
  // From (2.5, 2.5) to (0.5, 0.5) in unit cells: through the corners (2, 2)
  // and (1, 1), one diagonal neighbour each (x first).
  const Cells cells = walk({2.5, 2.5}, {0.5, 0.5}, {0.0, 0.0}, 1.0);
  EXPECT_EQ(cells, (Cells{{2, 2}, {1, 2}, {1, 1}, {0, 1}, {0, 0}}));
}

TEST(WalkGridSegment, StopsWhenTheVisitorSaysSo) {
  int visited = 0;
  const bool finished =
      walk_grid_segment({0.5, 0.5}, {9.5, 0.5}, Eigen::Vector2d::Zero(), 1.0, [&](int c, int) {
        ++visited;
        return c < 3;
      });
  EXPECT_FALSE(finished);
  EXPECT_EQ(visited, 4);
}

// Random segments against the brute-force oracle: every cell the segment
// runs through (by more than rounding) is visited, every visited cell is
// touched by the segment, each once, 4-connected, from a's cell to b's.
TEST(WalkGridSegment, MatchesTheCellsTheSegmentCrosses) {
  const Eigen::Vector2d origin(-1.3, 0.7);
  const double cell = 0.25;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> coord(-1.0, 4.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const Eigen::Vector2d a(coord(rng), coord(rng));
    const Eigen::Vector2d b = trial % 5 == 0 ? a + Eigen::Vector2d(coord(rng), 0.0)
                                             : Eigen::Vector2d(coord(rng), coord(rng));
    const Cells cells = walk(a, b, origin, cell);
    ASSERT_FALSE(cells.empty());
    auto cell_of = [&](const Eigen::Vector2d& p) {
      return std::pair<int, int>{static_cast<int>(std::floor((p.x() - origin.x()) / cell)),
                                 static_cast<int>(std::floor((p.y() - origin.y()) / cell))};
    };
    EXPECT_EQ(cells.front(), cell_of(a));
    EXPECT_EQ(cells.back(), cell_of(b));
    const std::set<std::pair<int, int>> unique(cells.begin(), cells.end());
    EXPECT_EQ(unique.size(), cells.size()) << "trial " << trial;
    for (std::size_t k = 1; k < cells.size(); ++k)
      EXPECT_EQ(std::abs(cells[k].first - cells[k - 1].first) +
                    std::abs(cells[k].second - cells[k - 1].second),
                1);
    const auto [c0, c1] = std::minmax(cell_of(a).first, cell_of(b).first);
    const auto [r0, r1] = std::minmax(cell_of(a).second, cell_of(b).second);
    for (int c = c0; c <= c1; ++c)
      for (int r = r0; r <= r1; ++r) {
        const Eigen::Vector2d lo = origin + cell * Eigen::Vector2d(c, r);
        const double inside = clipped_length(a, b, lo, cell);
        const bool visited = unique.count({c, r}) > 0;
        if (inside > 1e-9) {
          EXPECT_TRUE(visited) << "trial " << trial << " cell " << c << "," << r;
        }
        if (visited) {
          EXPECT_GE(inside, -1e-9) << "trial " << trial << " cell " << c << "," << r;
        }
      }
  }
}

}  // namespace
}  // namespace fpx::geometry
