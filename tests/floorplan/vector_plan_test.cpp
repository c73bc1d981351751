#include "fpx/floorplan/vector_plan.hpp"

#include <gtest/gtest.h>

#include "fpx/floorplan/plan.hpp"
#include "fpx/geometry/input_error.hpp"
#include "fpx/geometry/validate.hpp"

namespace fpx::floorplan {
namespace {

Polyline rect(double x0, double y0, double x1, double y1) {
  return {{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, true, "walls"};
}

TEST(VectorPlan, ClosedRectangleIsOneRoom) {
  VectorInput in;
  in.walls.push_back(rect(0, 0, 4, 3));
  const auto regions = vector_free_regions(in, {}, "t");
  ASSERT_EQ(regions.size(), 1u);
  EXPECT_DOUBLE_EQ(geometry::area(regions[0]), 12.0);
  EXPECT_TRUE(regions[0].holes.empty());
}

TEST(VectorPlan, CrossingWallsSplitIntoFaces) {
  // A 4x4 square cut by a full-length line at x = 1: rooms of 4 and 12 m^2.
  VectorInput in;
  in.walls.push_back(rect(0, 0, 4, 4));
  in.walls.push_back({{{1, -1}, {1, 5}}, false, "walls"});
  const auto regions = vector_free_regions(in, {}, "t");
  ASSERT_EQ(regions.size(), 2u);
  EXPECT_DOUBLE_EQ(geometry::area(regions[0]), 12.0);
  EXPECT_DOUBLE_EQ(geometry::area(regions[1]), 4.0);
}

TEST(VectorPlan, PillarBecomesHoleAndRoomPicksStart) {
  VectorInput in;
  in.walls.push_back(rect(0, 0, 10, 10));
  in.walls.push_back(rect(4, 4, 5, 5));
  const auto regions = vector_free_regions(in, {}, "t");
  ASSERT_EQ(regions.size(), 2u);  // the room and the pillar's inside
  const Plan plan = assemble_plan(regions, {geometry::Point2(1, 1)}, "t");
  ASSERT_EQ(plan.free.holes.size(), 1u);
  EXPECT_DOUBLE_EQ(geometry::area(plan.free), 99.0);
  EXPECT_FALSE(geometry::find_polygon_problem(plan.free));
  const Plan inside = assemble_plan(regions, {geometry::Point2(4.5, 4.5)}, "t");
  EXPECT_DOUBLE_EQ(geometry::area(inside.free), 1.0);
  EXPECT_THROW(assemble_plan(regions, {geometry::Point2(20, 20)}, "t"), geometry::InputError);
}

TEST(VectorPlan, DanglingWallIsCutAsThinObstacle) {
  // A partition from the left wall to the middle of a 10 x 4 room.
  VectorInput in;
  in.walls.push_back(rect(0, 0, 10, 4));
  in.walls.push_back({{{0, 2}, {5, 2}}, false, "walls"});
  VectorPlanConfig config;
  config.dangling_wall_thickness_m = 0.1;
  const auto regions = vector_free_regions(in, config, "t");
  ASSERT_EQ(regions.size(), 1u);
  EXPECT_FALSE(geometry::find_polygon_problem(regions[0]));
  // Removed: a 0.1 m strip from x = 0 to 5.05 (the free end extends by half the thickness).
  EXPECT_NEAR(geometry::area(regions[0]), 40.0 - 0.1 * 5.05, 1e-9);
}

TEST(VectorPlan, FreeAreasAreUnioned) {
  VectorInput in;
  in.free_areas.push_back({{{0, 0}, {2, 0}, {2, 2}, {0, 2}}});
  in.free_areas.push_back({{{1, 1}, {1, 3}, {3, 3}, {3, 1}}});  // clockwise on purpose
  const auto regions = vector_free_regions(in, {}, "t");
  ASSERT_EQ(regions.size(), 1u);
  EXPECT_DOUBLE_EQ(geometry::area(regions[0]), 7.0);
}

TEST(VectorPlan, SelfIntersectingFreeAreaIsAnInputError) {
  VectorInput in;
  in.free_areas.push_back({{{0, 0}, {2, 2}, {2, 0}, {0, 2}}});
  EXPECT_THROW(vector_free_regions(in, {}, "t"), geometry::InputError);
}

TEST(VectorPlan, OpenWallsEncloseNothing) {
  VectorInput in;
  in.walls.push_back({{{0, 0}, {5, 0}, {5, 5}}, false, "walls"});
  EXPECT_THROW(vector_free_regions(in, {}, "t"), geometry::InputError);
  EXPECT_THROW(vector_free_regions(VectorInput{}, {}, "t"), geometry::InputError);
}

}  // namespace
}  // namespace fpx::floorplan
