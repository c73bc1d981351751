// Tour follower on hand-made tours.

#include "fpx/coverage/tour_follower.hpp"

#include <gtest/gtest.h>

namespace {

using fpx::coverage::TourFollower;
using fpx::geometry::Point2;

TEST(TourFollower, FollowsTheTourInOrder) {
  TourFollower f({{0, 0}, {5, 0}, {10, 0}});
  EXPECT_EQ(*f.target_index(), 0u);
  EXPECT_EQ(*f.update({0.5, 0}), Point2(5, 0));  // (0, 0) reached within 1.5 m
  EXPECT_TRUE(f.visited(0));
  EXPECT_DOUBLE_EQ(f.distance_to_target({2, 0}), 3.0);
  EXPECT_EQ(*f.update({3, 0}), Point2(5, 0));  // not reached yet, still the target
  EXPECT_EQ(*f.update({4, 0}), Point2(10, 0));
  EXPECT_FALSE(f.done());
  EXPECT_FALSE(f.update({9, 0.5}).has_value());
  EXPECT_TRUE(f.done());
  EXPECT_DOUBLE_EQ(f.distance_to_target({0, 0}), 0.0);
}

TEST(TourFollower, RetargetsToNearestWhenFarFromTarget) {
  // Target (0, 0) is 20 m away from the agent; the nearest unvisited is (18, 0).
  TourFollower f({{0, 0}, {30, 0}, {18, 0}});
  EXPECT_EQ(*f.update({20, 5}), Point2(18, 0));
  EXPECT_EQ(*f.target_index(), 2u);
}

TEST(TourFollower, KeepsAFarTargetWithinTheLimit) {
  TourFollower f({{0, 0}, {9, 0}, {3, 0}});
  f.update({0, 0});
  // Next in order (9, 0) is 8 m away, within 10 m: keep tour order, not the nearer (3, 0).
  EXPECT_EQ(*f.update({1, 0}), Point2(9, 0));
}

TEST(TourFollower, VerticesReachedOutOfOrderAreSkipped) {
  TourFollower f({{0, 0}, {4, 0}, {8, 0}, {4, 4}});
  f.update({0, 0});
  // Agent cuts across and reaches (4, 4) first: the next vertex after it is visited later.
  EXPECT_EQ(*f.update({4, 3.9}), Point2(4, 0));  // target (4, 0) is unvisited and near
  EXPECT_TRUE(f.visited(3));
  EXPECT_EQ(*f.update({4, 0.2}), Point2(8, 0));
  // (8, 0) reached and (4, 4) was visited on the way: nothing left.
  EXPECT_FALSE(f.update({8, 0}).has_value());
}

TEST(TourFollower, NextVisitedMeansNearestUnvisited) {
  TourFollower g({{0, 0}, {3, 0}, {6, 0}, {0, 6}, {8, 2}});
  g.update({0, 0});    // target -> (3, 0)
  g.update({6, 0.5});  // (6, 0) visited out of order, target (3, 0) still unvisited, near
  EXPECT_EQ(*g.target_index(), 1u);
  // Reaching (3, 0): its successor (6, 0) was already visited -> nearest unvisited
  // from (3, 0.5): (8, 2) at 5.2 m beats (0, 6) at 6.3 m, though (0, 6) is next in order.
  EXPECT_EQ(*g.update({3, 0.5}), Point2(8, 2));
  EXPECT_EQ(g.remaining(), 2u);
}

TEST(TourFollower, EmptyTourIsDone) {
  TourFollower f({});
  EXPECT_TRUE(f.done());
  EXPECT_FALSE(f.update({0, 0}).has_value());
}

}  // namespace
