// Reference routes: the visibility route stays in free space with the robot
// clearance, visits its viewpoints, sees the coverable walls and is shorter
// than the seed route; start checks; the timed trajectory.

#include "fpx/coverage/route.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "fpx/coverage/route_trajectory.hpp"
#include "fpx/floorplan/import.hpp"
#include "fpx/geometry/validate.hpp"
#include "fpx/geometry/visibility.hpp"
#include "route_test_plans.hpp"
#include "test_data.hpp"

namespace {

using fpx::coverage::RouteConfig;
using fpx::geometry::Point2;

double segment_segment_distance(const Point2& a, const Point2& b, const Point2& c,
                                const Point2& d) {
  auto point_seg = [](const Point2& p, const Point2& s0, const Point2& s1) {
    const Point2 v = s1 - s0;
    const double l2 = v.squaredNorm();
    const double t = l2 > 0 ? std::clamp((p - s0).dot(v) / l2, 0.0, 1.0) : 0.0;
    return (s0 + t * v - p).norm();
  };
  auto cross = [](const Point2& u, const Point2& v) { return u.x() * v.y() - u.y() * v.x(); };
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  if (d1 * d2 < 0 && d3 * d4 < 0) return 0.0;
  return std::min({point_seg(a, c, d), point_seg(b, c, d), point_seg(c, a, b), point_seg(d, a, b)});
}

/// Every leg lies in the closed free region and keeps `radius` from every wall.
void expect_clear(const fpx::floorplan::Plan& plan, const std::vector<Point2>& path,
                  double radius) {
  const fpx::geometry::VisibilityComputer vis(plan.free);
  const auto walls = fpx::geometry::boundary_segments(plan.free);
  double closest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    EXPECT_TRUE(vis.visible(path[i], path[i + 1])) << "leg " << i;
    for (const auto& w : walls)
      closest = std::min(closest, segment_segment_distance(path[i], path[i + 1], w.a, w.b));
  }
  EXPECT_GE(closest, radius - 1e-6);
}

TEST(RouteStart, ChecksTheRequestedStartAndPicksADefault) {
  const auto plan = fpx::test::room(6, 4, {{3, 2}}, 1.0);
  EXPECT_TRUE(fpx::coverage::resolve_route_start(plan, Point2(1, 1), 0.3).point);
  const auto in_pillar = fpx::coverage::resolve_route_start(plan, Point2(3, 2), 0.3);
  EXPECT_FALSE(in_pillar.point);
  EXPECT_NE(in_pillar.problem.find("not in the plan's free space"), std::string::npos);
  EXPECT_FALSE(fpx::coverage::resolve_route_start(plan, Point2(7, 1), 0.3).point);
  const auto near_wall = fpx::coverage::resolve_route_start(plan, Point2(0.1, 1), 0.3);
  EXPECT_FALSE(near_wall.point);
  EXPECT_NE(near_wall.problem.find("robot radius"), std::string::npos);
  const auto fallback = fpx::coverage::resolve_route_start(plan, std::nullopt, 0.3);
  ASSERT_TRUE(fallback.point);
  EXPECT_TRUE(fpx::geometry::contains(plan.free, *fallback.point));
  EXPECT_FALSE(fpx::coverage::resolve_route_start(fpx::floorplan::Plan{}, std::nullopt, 0.3).point);
  EXPECT_FALSE(
      fpx::coverage::resolve_route_start(fpx::test::room(0.5, 0.5), std::nullopt, 0.3).point);
}

TEST(VisibilityRoute, ClearOfWallsVisitsViewpointsAndSeesTheWalls) {
  const auto plan = fpx::test::room(12, 9, {{3, 3}, {6, 6}, {9, 3}}, 1.5);
  RouteConfig config;
  config.sensor.range_m = 4.0;
  config.tsp.max_iterations = 2000;
  const auto r = fpx::coverage::plan_visibility_route(plan, {1, 1}, config);
  ASSERT_GE(r.path.size(), 2u);
  EXPECT_EQ(r.path.front(), Point2(1, 1));
  expect_clear(plan, r.path, config.robot_radius_m);
  EXPECT_NEAR(r.length_m, fpx::coverage::polyline_length(r.path), 1e-9);
  ASSERT_EQ(r.viewpoints.size(), r.viewpoint_path_index.size());
  for (std::size_t k = 0; k < r.viewpoints.size(); ++k)
    EXPECT_EQ(r.path[r.viewpoint_path_index[k]], r.viewpoints[k].position);
  ASSERT_TRUE(r.coverable_wall_fraction && r.route_wall_fraction);
  EXPECT_GT(*r.coverable_wall_fraction, 0.99);
  EXPECT_GE(*r.route_wall_fraction, *r.coverable_wall_fraction - 1e-12);
}

TEST(Routes, VisibilityRouteIsShorterThanSeedRouteAtEqualCoverage) {
  const auto plan = fpx::test::two_rooms();
  RouteConfig config;
  config.sensor.range_m = 5.0;
  config.tsp.max_iterations = 2000;
  std::mt19937_64 rng(1);
  const auto seed = fpx::coverage::plan_seed_route(plan, {1, 1}, config, rng);
  const auto vis = fpx::coverage::plan_visibility_route(plan, {1, 1}, config);
  ASSERT_TRUE(seed.route_wall_fraction && vis.route_wall_fraction);
  EXPECT_GE(*vis.route_wall_fraction, *seed.route_wall_fraction - 1e-9);
  EXPECT_LT(vis.length_m, seed.length_m);
  expect_clear(plan, vis.path, config.robot_radius_m);
}

TEST(SeedRoute, VisitsEveryReachableSampleAlongFreeGridLines) {
  const auto plan = fpx::test::room(8, 6, {{4, 3}}, 2.0);
  RouteConfig config;
  config.samples = 50;
  config.tsp.max_iterations = 1000;
  std::mt19937_64 rng(2);
  const auto r = fpx::coverage::plan_seed_route(plan, {1, 1}, config, rng);
  EXPECT_EQ(r.graph_nodes, 51u);
  EXPECT_EQ(r.dropped_unreachable, 0u);
  EXPECT_EQ(r.viewpoints.size(), 50u);
  EXPECT_EQ(r.path.front(), Point2(1, 1));
  // Legs between samples keep the clearance up to the grid's half-cell error.
  expect_clear(plan, r.path, config.robot_radius_m - 0.1);
  std::mt19937_64 again(2);
  EXPECT_EQ(fpx::coverage::plan_seed_route(plan, {1, 1}, config, again).path, r.path);
}

TEST(RouteTrajectory, ConstantSpeedTurnsAndTum) {
  fpx::coverage::RouteResult route;
  route.path = {{0, 0}, {2, 0}, {2, 1}};
  fpx::coverage::TrajectoryConfig config;
  config.speed_mps = 0.5;
  config.time_step_s = 0.1;
  config.yaw_rate_radps = std::numbers::pi / 2.0;
  const auto poses = fpx::coverage::route_trajectory(route, config);
  ASSERT_FALSE(poses.empty());
  // 3 m at 0.5 m/s plus a 90 deg turn at 90 deg/s.
  EXPECT_NEAR(poses.back().t, 6.0 + 1.0, 1e-9);
  EXPECT_EQ(poses.back().position.head<2>(), Point2(2, 1));
  for (std::size_t i = 1; i < poses.size(); ++i) {
    const double dt = poses[i].t - poses[i - 1].t;
    EXPECT_GT(dt, 0.0);
    EXPECT_LE(dt, 0.1 + 1e-9);
    const double ds = (poses[i].position - poses[i - 1].position).norm();
    EXPECT_LE(ds, 0.5 * dt + 1e-9);
    if (ds > 0) {
      const Eigen::Vector3d d = poses[i].position - poses[i - 1].position;
      EXPECT_NEAR(poses[i].yaw_rad, std::atan2(d.y(), d.x()), 1e-9);
      EXPECT_DOUBLE_EQ(poses[i].position.z(), 1.0);
    }
  }
  const std::string tum = fpx::coverage::to_tum(poses);
  EXPECT_EQ(static_cast<std::size_t>(std::count(tum.begin(), tum.end(), '\n')), poses.size() + 1);
}

TEST(RouteTrajectory, FacesViewpointHeadings) {
  fpx::coverage::RouteResult route;
  route.path = {{0, 0}, {1, 0}};
  route.viewpoints = {{{1, 0}, std::numbers::pi}};
  route.viewpoint_path_index = {1};
  route.turn_at_viewpoints = true;
  const auto poses = fpx::coverage::route_trajectory(route, {});
  EXPECT_NEAR(std::abs(poses.back().yaw_rad), std::numbers::pi, 1e-9);
}

TEST(RealMaps, VisibilityRouteCoversTurtlebot3World) {
  FPX_REQUIRE_DATA("maps/turtlebot3_world/map.yaml");
  const auto plan = fpx::floorplan::import_plan(
      (fpx::test::data_dir() / "maps/turtlebot3_world/map.yaml").string());
  const auto start = fpx::coverage::resolve_route_start(plan, std::nullopt, 0.2);
  ASSERT_TRUE(start.point) << start.problem;
  RouteConfig config;
  config.robot_radius_m = 0.2;
  config.tsp.max_iterations = 5000;
  const auto vis = fpx::coverage::plan_visibility_route(plan, *start.point, config);
  std::mt19937_64 rng(1);
  const auto seed = fpx::coverage::plan_seed_route(plan, *start.point, config, rng);
  expect_clear(plan, vis.path, 0.2);
  ASSERT_TRUE(vis.route_wall_fraction && seed.route_wall_fraction);
  EXPECT_GE(*vis.route_wall_fraction, 0.99);
  EXPECT_GE(*vis.route_wall_fraction, *seed.route_wall_fraction - 1e-9);
  EXPECT_LT(vis.length_m, seed.length_m);
}

}  // namespace
