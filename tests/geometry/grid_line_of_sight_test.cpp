// Bresenham lines against hand-drawn cells and the defining properties
// (one cell per major-axis step, within half a cell of the true line).

#include "fpx/geometry/grid_line_of_sight.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string>

namespace fpx::geometry {
namespace {

std::vector<GridCell> cells(std::initializer_list<std::pair<int, int>> xy) {
  std::vector<GridCell> out;
  for (auto [x, y] : xy) out.push_back({x, y});
  return out;
}

TEST(Bresenham, HandDrawnLines) {
  EXPECT_EQ(bresenham_cells(0, 0, 5, 2), cells({{0, 0}, {1, 0}, {2, 1}, {3, 1}, {4, 2}, {5, 2}}));
  EXPECT_EQ(bresenham_cells(0, 0, 2, 5), cells({{0, 0}, {0, 1}, {1, 2}, {1, 3}, {2, 4}, {2, 5}}));
  EXPECT_EQ(bresenham_cells(3, 1, 3, 4), cells({{3, 1}, {3, 2}, {3, 3}, {3, 4}}));
  EXPECT_EQ(bresenham_cells(2, 2, -1, -1), cells({{2, 2}, {1, 1}, {0, 0}, {-1, -1}}));
  // Ties (true line half way between two cells) go the same way from both ends.
  EXPECT_EQ(bresenham_cells(4, 0, 0, 1), cells({{4, 0}, {3, 0}, {2, 0}, {1, 1}, {0, 1}}));
  EXPECT_EQ(bresenham_cells(0, 3, 4, 1), cells({{0, 3}, {1, 2}, {2, 2}, {3, 1}, {4, 1}}));
  EXPECT_EQ(bresenham_cells(7, 7, 7, 7), cells({{7, 7}}));
}

TEST(Bresenham, DefiningPropertiesOnAllShortLines) {
  for (int x0 = -4; x0 <= 4; ++x0)
    for (int y0 = -4; y0 <= 4; ++y0)
      for (int x1 = -4; x1 <= 4; ++x1)
        for (int y1 = -4; y1 <= 4; ++y1) {
          const auto line = bresenham_cells(x0, y0, x1, y1);
          const int dx = x1 - x0, dy = y1 - y0;
          const int major = std::max(std::abs(dx), std::abs(dy));
          ASSERT_EQ(line.size(), static_cast<std::size_t>(major + 1));
          EXPECT_EQ(line.front(), (GridCell{x0, y0}));
          EXPECT_EQ(line.back(), (GridCell{x1, y1}));
          for (std::size_t i = 0; i < line.size(); ++i) {
            // Within half a cell of the true line on the minor axis:
            // |cross(d, c - p0)| <= major / 2, in integers.
            const long cross =
                static_cast<long>(dx) * (line[i].y - y0) - static_cast<long>(dy) * (line[i].x - x0);
            EXPECT_LE(2 * std::abs(cross), major);
            if (i == 0) continue;
            // One step along the major axis per cell, 8-connected.
            const int sx = line[i].x - line[i - 1].x, sy = line[i].y - line[i - 1].y;
            EXPECT_LE(std::abs(sx), 1);
            EXPECT_LE(std::abs(sy), 1);
            EXPECT_EQ(std::abs(dx) >= std::abs(dy) ? std::abs(sx) : std::abs(sy), 1);
          }
          // Reversal gives the same cells backwards.
          auto back = bresenham_cells(x1, y1, x0, y0);
          std::reverse(back.begin(), back.end());
          EXPECT_EQ(back, line);
        }
}

TEST(GridLineOfSight, HandDrawnMap) {
  // y grows downwards in the picture; '#' blocked.
  const std::vector<std::string> map = {
      "..........",  // 0
      "....#.....",  // 1
      "....#.....",  // 2
      "....#.....",  // 3
      "..........",  // 4
  };
  const int w = 10, h = 5;
  std::vector<std::uint8_t> data(w * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) data[y * w + x] = map[y][x] == '#';
  const GridView grid{w, h, data.data()};
  EXPECT_TRUE(grid_line_of_sight(grid, {0, 0}, {9, 0}));    // above the wall
  EXPECT_TRUE(grid_line_of_sight(grid, {0, 4}, {9, 4}));    // below it
  EXPECT_FALSE(grid_line_of_sight(grid, {0, 2}, {9, 2}));   // through it
  EXPECT_FALSE(grid_line_of_sight(grid, {2, 1}, {7, 3}));   // cells (4,2) on the line
  EXPECT_TRUE(grid_line_of_sight(grid, {3, 1}, {3, 3}));    // along it
  EXPECT_FALSE(grid_line_of_sight(grid, {4, 1}, {4, 1}));   // blocked endpoint
  EXPECT_FALSE(grid_line_of_sight(grid, {0, 0}, {10, 0}));  // leaves the grid
  EXPECT_FALSE(grid_line_of_sight(grid, {-1, 0}, {3, 0}));
  // Symmetry and agreement with the cell list on every free pair.
  for (int a = 0; a < w * h; ++a)
    for (int b = 0; b < w * h; ++b) {
      const GridCell ca{a % w, a / w}, cb{b % w, b / w};
      const bool los = grid_line_of_sight(grid, ca, cb);
      EXPECT_EQ(los, grid_line_of_sight(grid, cb, ca));
      const auto line = bresenham_cells(ca.x, ca.y, cb.x, cb.y);
      EXPECT_EQ(los, std::none_of(line.begin(), line.end(),
                                  [&](GridCell c) { return grid.blocked(c.x, c.y); }));
    }
}

}  // namespace
}  // namespace fpx::geometry
