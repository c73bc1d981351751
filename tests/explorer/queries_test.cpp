#include "fpx/explorer/sim/queries.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "fpx/explorer/sim/run_log.hpp"
#include "fpx/geometry/polygon.hpp"

namespace fpx::explorer {
namespace {

World room_with_pillar() {
  floorplan::EnvironmentPlan env;
  env.plan.free.outer = {{{0, 0}, {12, 0}, {12, 9}, {0, 9}}};
  env.plan.free.holes = {{{{5, 3}, {5, 6}, {7, 6}, {7, 3}}}};
  return World(std::move(env), {}, 7);
}

TEST(Queries, AreCollisionFreeShortFlightsWithOdometryInTheirOwnFrame) {
  const World world = room_with_pillar();
  QueryConfig c;
  c.count = 12;
  const auto queries = generate_queries(world, c, 4);
  ASSERT_EQ(queries.size(), 12u);
  const auto walls = geometry::boundary_segments(world.plan().free);
  for (const QueryTrajectory& q : queries) {
    ASSERT_GE(q.keyframes.size(), 8u);  // 2.5 m at a keyframe per 0.25 m
    const Keyframe& first = q.keyframes.front();
    const Keyframe& last = q.keyframes.back();
    // Frame Q: the first keyframe's position and yaw, gravity aligned.
    EXPECT_LT(first.T_O_B.translation.norm(), 1e-9);
    EXPECT_NEAR(first.T_O_B.rotation_matrix()(2, 2), 1.0, 1e-9);
    const double flown =
        (last.truth.T_W_B.translation - first.truth.T_W_B.translation).head<2>().norm();
    EXPECT_NEAR(flown, c.length_m, 0.3);
    EXPECT_LE(last.time - first.time, 1.5 * c.duration_s);
    EXPECT_GE(last.time - first.time, 0.7 * c.duration_s);
    // The odometry drifts, but only a little over 2.5 m.
    const double odom = last.T_O_B.translation.norm();
    EXPECT_NEAR(odom, (last.truth.T_W_B.translation - first.truth.T_W_B.translation).norm(), 0.3);
    for (const Keyframe& kf : q.keyframes) {
      const Eigen::Vector2d p = kf.truth.T_W_B.translation.head<2>();
      for (const auto& w : walls)
        EXPECT_GE(geometry::point_segment_distance(p, w), c.clearance_m - 1e-6);
      EXPECT_GE(kf.truth.T_W_B.translation.z(), c.min_height_m - 1e-6);
      EXPECT_LE(kf.truth.T_W_B.translation.z(), c.max_height_m + 1e-6);
    }
    std::size_t measured = 0;
    for (const Keyframe& kf : q.keyframes) measured += kf.measurements.size();
    EXPECT_GT(measured, 0u);
  }
}

TEST(Queries, SameSeedSameBytesAndASetIsAPrefixOfALargerOne) {
  const World world = room_with_pillar();
  QueryConfig c;
  c.count = 4;
  const auto a = generate_queries(world, c, 9);
  const auto b = generate_queries(world, c, 9);
  EXPECT_EQ(format_queries_json(a, "room", 7, 9, c), format_queries_json(b, "room", 7, 9, c));
  c.count = 5;
  const auto longer = generate_queries(world, c, 9);
  ASSERT_EQ(longer.size(), 5u);
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_EQ(longer[i].keyframes.back().truth.T_W_B.translation,
              a[i].keyframes.back().truth.T_W_B.translation);
  const auto other = generate_queries(world, c, 10);
  EXPECT_NE(other[0].keyframes.back().truth.T_W_B.translation,
            a[0].keyframes.back().truth.T_W_B.translation);
}

TEST(Queries, ARoomTooSmallForThePathIsAnError) {
  floorplan::EnvironmentPlan env;
  env.plan.free.outer = {{{0, 0}, {2, 0}, {2, 2}, {0, 2}}};
  const World world(std::move(env), {}, 7);
  QueryConfig c;
  c.count = 1;
  c.max_attempts = 200;
  EXPECT_THROW(generate_queries(world, c, 1), std::runtime_error);
}

}  // namespace
}  // namespace fpx::explorer
