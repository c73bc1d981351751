// Polygon erosion against exact areas of shrunk rectangles and against the
// brute-force distance to the walls of a cluttered room.

#include "fpx/geometry/offset.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "fpx/geometry/validate.hpp"

namespace fpx::geometry {
namespace {

Ring rect(double x0, double y0, double x1, double y1, bool ccw = true) {
  Ring r{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
  if (!ccw) std::reverse(r.points.begin(), r.points.end());
  return r;
}

TEST(Offset, SquareShrinksBySideMinusTwoR) {
  const auto out = shrink({rect(0, 0, 10, 10), {}}, 1.25);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(area(out[0]), 7.5 * 7.5, 1e-9);
  const Eigen::AlignedBox2d box = bounding_box(out[0]);
  EXPECT_NEAR(box.min().x(), 1.25, 1e-12);
  EXPECT_NEAR(box.min().y(), 1.25, 1e-12);
  EXPECT_NEAR(box.max().x(), 8.75, 1e-12);
  EXPECT_NEAR(box.max().y(), 8.75, 1e-12);
  EXPECT_EQ(out[0].outer.points.size(), 4u);
  EXPECT_FALSE(find_polygon_problem(out[0]));
}

TEST(Offset, HoleGrowsWithMitredCorners) {
  // Outer 10 x 10 -> 9 x 9, pillar 2 x 2 -> 3 x 3 (square corners, not rounded).
  const auto out = shrink({rect(0, 0, 10, 10), {rect(4, 4, 6, 6, false)}}, 0.5);
  ASSERT_EQ(out.size(), 1u);
  ASSERT_EQ(out[0].holes.size(), 1u);
  EXPECT_NEAR(area(out[0]), 81.0 - 9.0, 1e-9);
  EXPECT_LT(signed_area(out[0].holes[0]), 0.0);  // clockwise
  EXPECT_GT(signed_area(out[0].outer), 0.0);
}

TEST(Offset, NarrowCorridorSplitsTheRegion) {
  const PolygonWithHoles dumbbell{Ring{{{0, 0},
                                        {4, 0},
                                        {4, 1.7},
                                        {6, 1.7},
                                        {6, 0},
                                        {10, 0},
                                        {10, 4},
                                        {6, 4},
                                        {6, 2.3},
                                        {4, 2.3},
                                        {4, 4},
                                        {0, 4}}},
                                  {}};
  EXPECT_EQ(shrink(dumbbell, 0.2).size(), 1u);
  const auto out = shrink(dumbbell, 0.5);
  ASSERT_EQ(out.size(), 2u);
  // Each room is at least its 3 x 3 core; mitring never adds more than the
  // corridor mouth could.
  for (const PolygonWithHoles& p : out) {
    EXPECT_GE(area(p), 9.0 - 1e-9);
    EXPECT_LE(area(p), 9.0 + 0.2);
  }
}

// A pillar of `sides` vertices on a circle (a clockwise hole).
Ring pillar(double cx, double cy, double radius, int sides, double phase) {
  Ring r;
  for (int k = sides - 1; k >= 0; --k) {
    const double a = phase + 2.0 * std::numbers::pi * k / sides;
    r.points.emplace_back(cx + radius * std::cos(a), cy + radius * std::sin(a));
  }
  return r;
}

double distance_to_walls(const PolygonWithHoles& region, const Point2& p) {
  double d = std::numeric_limits<double>::infinity();
  for (const Segment2& s : boundary_segments(region)) d = std::min(d, point_segment_distance(p, s));
  return d;
}

bool in_any(const std::vector<PolygonWithHoles>& regions, const Point2& p) {
  for (const PolygonWithHoles& r : regions)
    if (contains(r, p)) return true;
  return false;
}

// Oracle: a point of the result is at least the radius from every wall (safe
// for a disc robot), and a free point more than twice the radius from every
// wall is in the result (mitres reach at most 2 r past a corner). Checked on
// a 2 cm grid over a room with an L-shaped outline and sharp, square and
// many-sided pillars.
TEST(Offset, AgreesWithTheDistanceToTheWalls) {
  PolygonWithHoles room{
      Ring{{{0, 0}, {12, 0}, {12, 5}, {7, 5}, {7, 9}, {0, 9}}},
      {pillar(2.0, 2.0, 0.6, 3, 0.3), pillar(5.0, 2.5, 0.5, 4, 0.0), pillar(9.5, 2.5, 0.7, 7, 0.1),
       pillar(3.0, 6.5, 0.4, 12, 0.0), pillar(5.5, 7.0, 0.8, 3, 2.0)}};
  ASSERT_FALSE(find_polygon_problem(room));
  const double r = 0.45;
  const auto out = shrink(room, r);
  ASSERT_FALSE(out.empty());
  for (const PolygonWithHoles& p : out) EXPECT_FALSE(find_polygon_problem(p));
  int inside = 0, deep = 0;
  for (double y = 0.01; y < 9.0; y += 0.02)
    for (double x = 0.01; x < 12.0; x += 0.02) {
      const Point2 p(x, y);
      const bool free = contains(room, p);
      const bool kept = in_any(out, p);
      const double d = free ? distance_to_walls(room, p) : 0.0;
      if (kept) {
        ++inside;
        ASSERT_TRUE(free) << x << ", " << y;
        ASSERT_GE(d, r - 1e-6) << x << ", " << y;
      }
      if (free && d > 2.0 * r + 1e-6) {
        ++deep;
        ASSERT_TRUE(kept) << x << ", " << y;
      }
    }
  EXPECT_GT(deep, 50000);
  EXPECT_GE(inside, deep);
}

TEST(Offset, RadiusBeyondInradiusVanishes) {
  EXPECT_TRUE(shrink({rect(0, 0, 2, 2), {}}, 1.5).empty());
}

TEST(Offset, ZeroAndInvalidRadius) {
  const PolygonWithHoles square{rect(0, 0, 2, 2), {}};
  const auto same = shrink(square, 0.0);
  ASSERT_EQ(same.size(), 1u);
  EXPECT_EQ(same[0].outer.points, square.outer.points);
  EXPECT_THROW(shrink(square, -0.1), std::invalid_argument);
  EXPECT_THROW(shrink(square, std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  EXPECT_THROW(shrink({rect(0, 0, 2, 2, false), {}}, 0.1), std::invalid_argument);
  // Beyond Clipper's integer range: rejected, not overflowed.
  EXPECT_THROW(shrink({rect(0, 0, 1e12, 1e12), {}}, 0.1), std::invalid_argument);
  EXPECT_TRUE(shrink({rect(0, 0, 2, 2), {}}, 1e12).empty());
}

}  // namespace
}  // namespace fpx::geometry
