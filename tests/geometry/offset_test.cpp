// Straight-skeleton erosion against exact areas of shrunk rectangles.

#include "fpx/geometry/offset.hpp"

#include <gtest/gtest.h>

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
}

}  // namespace
}  // namespace fpx::geometry
