// The short-term obstacle memory against a brute-force distance to the
// image's points, its loop-closure correction and its horizon; the global
// frontier step on a synthetic room with one open side, with and without
// the obstacle memory; the floor under the agent in a rendered room.

#include "fpx/explorer/mapping/obstacle_memory.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <numbers>
#include <random>

#include "box_world.hpp"
#include "fpx/explorer/planning/frontier_route.hpp"
#include "fpx/render/scene.hpp"

namespace fpx::explorer {
namespace {

render::DepthCameraConfig small_camera() {
  render::DepthCameraConfig c;
  c.width = 16;
  c.height = 12;
  return c;
}

render::DepthImage random_depths(std::mt19937_64& rng, int w, int h) {
  render::DepthImage image{w, h, std::vector<float>(std::size_t(w) * std::size_t(h))};
  std::uniform_real_distribution<float> depth(0.5f, 4.0f);
  std::bernoulli_distribution valid(0.8);
  for (float& z : image.depth) z = valid(rng) ? depth(rng) : 0.0f;
  return image;
}

// Closest approach of the segment to p, or infinity when the segment leads
// away from p (its closest point is the start): those points do not block.
double approach(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d d = b - a;
  if ((p - a).dot(d) <= 0.0) return std::numeric_limits<double>::infinity();
  const double s = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (a + s * d - p).norm();
}

TEST(ObstacleMemory, AgreesWithBruteForceDistancesToTheImagePoints) {
  std::mt19937_64 rng(3);
  const render::DepthCamera camera(small_camera());
  const render::DepthImage image = random_depths(rng, 16, 12);
  geometry::SE3 T_O_C;
  T_O_C.translation = {1.0, -2.0, 1.5};
  T_O_C.rotation = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(-1.2, Eigen::Vector3d::UnitX());
  ObstacleMemoryConfig config;
  config.spacing_m = 0.0;  // keep every point: the oracle sees the same set
  ObstacleMemory memory(config);
  memory.add_scan(0.0, T_O_C, image, camera);
  std::vector<Eigen::Vector3d> points;
  for (int v = 0; v < 12; ++v)
    for (int u = 0; u < 16; ++u)
      if (image.at(u, v) > 0.0f)
        points.push_back(T_O_C *
                         (double(image.at(u, v)) * camera.pixel_direction(u, v).cast<double>()));
  EXPECT_EQ(memory.points(), points.size());

  std::uniform_real_distribution<double> coordinate(-4.0, 5.0);
  int blocked = 0;
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Vector3d a(coordinate(rng), coordinate(rng), coordinate(rng));
    const Eigen::Vector3d b =
        a + Eigen::Vector3d(coordinate(rng), coordinate(rng), coordinate(rng)) / 4.0;
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& p : points) nearest = std::min(nearest, approach(p, a, b));
    const double clearance = 0.4;
    if (std::abs(nearest - clearance) < 1e-4) continue;  // float rounding at the boundary
    EXPECT_EQ(memory.clear(a, b, clearance), nearest > clearance) << k;
    blocked += nearest <= clearance;
  }
  EXPECT_GT(blocked, 50);  // both outcomes exercised
}

TEST(ObstacleMemory, LoopClosureCorrectionMovesQueriesAndOldPointsAreForgotten) {
  const render::DepthCamera camera(small_camera());
  // A wall 2 m in front of the camera (camera z forward): every valid pixel at depth 2.
  const render::DepthImage wall{16, 12, std::vector<float>(16 * 12, 2.0f)};
  ObstacleMemoryConfig config;
  config.horizon_s = 10.0;
  ObstacleMemory memory(config);
  memory.add_scan(0.0, {}, wall, camera);
  const Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  EXPECT_TRUE(memory.clear(origin, {0, 0, 1.5}, 0.4));   // 0.5 m short of the wall
  EXPECT_FALSE(memory.clear(origin, {0, 0, 1.7}, 0.4));  // 0.3 m short
  // Near the wall, moving away from it is allowed; along it, not.
  EXPECT_TRUE(memory.clear({0, 0, 1.8}, {0, 0, 0.5}, 0.4));
  EXPECT_FALSE(memory.clear({0, 0, 1.8}, {0.5, 0, 1.8}, 0.4));
  // A loop closure moves the agent's world frame: p_W = T_W_O p_O puts the
  // wall at z = 1 now.
  geometry::SE3 T_W_O;
  T_W_O.translation = {0.0, 0.0, -1.0};
  memory.set_correction(T_W_O);
  EXPECT_TRUE(memory.clear(origin, {0, 0, 0.5}, 0.4));
  EXPECT_FALSE(memory.clear(origin, {0, 0, 0.7}, 0.4));
  // A scan without returns 20 s later: the wall is beyond the 10 s horizon.
  memory.add_scan(20.0, {}, {16, 12, std::vector<float>(16 * 12, 0.0f)}, camera);
  EXPECT_EQ(memory.points(), 0u);
  EXPECT_TRUE(memory.clear(origin, {0, 0, 0.7}, 0.4));
}

// A 6 m x 4 m room, free inside, walls occupied on three sides; the +x side
// opens into unknown space (when `open`).
VoxelMap room(bool open) {
  VoxelMapConfig c;
  c.resolution_m = 0.15;
  VoxelMap map(c);
  map.mark_free({-3.0, -2.0, 0.2}, {3.0, 2.0, 2.8});
  std::vector<Eigen::Vector3f> wall;
  for (double z = 0.25; z < 2.8; z += 0.05)
    for (double s = -3.2; s <= 3.2; s += 0.05) {
      wall.emplace_back(float(s), 2.05f, float(z));
      wall.emplace_back(float(s), -2.05f, float(z));
      if (std::abs(s) <= 2.2) {
        wall.emplace_back(-3.05f, float(s), float(z));
        if (!open) wall.emplace_back(3.05f, float(s), float(z));
      }
    }
  map.insert({0.0, 0.0, 1.5}, wall);
  return map;
}

// The global step's settings for the room: a search window that holds it.
FrontierRouteConfig room_search() {
  FrontierRouteConfig rc;
  rc.search_radius_m = 8.0;
  return rc;
}

TEST(FrontierRoute, LeadsToTheOpenSideInShortLegsWithClearance) {
  const VoxelMap map = room(true);
  ViewGainConfig gc;  // naive gain: unknown voxels in view
  const ViewGainEvaluator gain(map, gc);
  const FrontierRouteConfig rc = room_search();
  const Waypoint agent{{-2.0, 0.0, 1.5}, 0.0};
  const FrontierRoute route = route_to_frontier(map, gain, agent, rc);
  ASSERT_FALSE(route.waypoints.empty());
  const Eigen::Vector3d goal = route.waypoints.back().position;
  // The goal is a passable cell next to the opening: within clearance + 2
  // cells of x = 3, and it looks out of the room (yaw near 0).
  EXPECT_GT(goal.x(), 3.0 - rc.clearance_m - 0.3);
  EXPECT_LT(std::abs(std::remainder(route.waypoints.back().yaw, 2 * std::numbers::pi)), 1.0);
  Eigen::Vector3d previous = agent.position;
  for (const Waypoint& w : route.waypoints) {
    EXPECT_LE((w.position - previous).norm(), rc.leg_m + 1e-9);
    // Inside the room with the clearance from the side walls (y = +-2).
    EXPECT_LE(std::abs(w.position.y()), 2.0 - rc.clearance_m + 0.15);
    previous = w.position;
  }
  EXPECT_GT(route.gains_evaluated, 0u);
}

TEST(FrontierRoute, AnAgentInsideTheClearanceStepsOutFirst) {
  // 0.2 m from the y = 2 wall (clearance 0.4 m): the first waypoint is the
  // nearest passable cell, marked as the escape step, then the route proper.
  const VoxelMap map = room(true);
  const ViewGainEvaluator gain(map, ViewGainConfig{});
  const FrontierRouteConfig rc = room_search();
  const Waypoint agent{{-2.0, 1.8, 1.5}, 0.0};
  const FrontierRoute route = route_to_frontier(map, gain, agent, rc);
  ASSERT_GE(route.waypoints.size(), 2u);
  EXPECT_TRUE(route.starts_with_escape);
  const Eigen::Vector3d step = route.waypoints.front().position - agent.position;
  EXPECT_LE(step.norm(), 1.0);
  EXPECT_LT(route.waypoints.front().position.y(), 2.0 - rc.clearance_m + 0.15);  // out of it
  // From a passable start there is no escape step.
  EXPECT_FALSE(route_to_frontier(map, gain, {{-2.0, 0.0, 1.5}, 0.0}, rc).starts_with_escape);
}

TEST(FrontierRoute, WhatTheCameraSawLatelyBlocksARouteTheMapWouldAllow) {
  // The map is open at x = 3; the obstacle memory holds a wall across the
  // room at x = 2.5 (camera at the centre looking along +x, every pixel at
  // 2.5 m): the only way out is shut and no route is returned.
  const VoxelMap map = room(true);
  const ViewGainEvaluator gain(map, ViewGainConfig{});
  const FrontierRouteConfig rc = room_search();
  const Waypoint agent{{-2.0, 0.0, 1.5}, 0.0};
  ASSERT_FALSE(route_to_frontier(map, gain, agent, rc).waypoints.empty());

  const render::DepthCamera camera(small_camera());
  geometry::SE3 T_O_C;
  T_O_C.translation = {0.0, 0.0, 1.5};
  Eigen::Matrix3d R;
  R.col(0) = -Eigen::Vector3d::UnitY();  // camera x right
  R.col(1) = -Eigen::Vector3d::UnitZ();  // camera y down
  R.col(2) = Eigen::Vector3d::UnitX();   // camera z forward
  T_O_C.rotation = Eigen::Quaterniond(R);
  ObstacleMemoryConfig config;
  config.spacing_m = 0.0;
  ObstacleMemory memory(config);
  const render::DepthImage wall{16, 12, std::vector<float>(16 * 12, 2.5f)};
  memory.add_scan(0.0, T_O_C, wall, camera);
  // The band query returns exactly the points within the height band.
  std::size_t in_band = 0;
  for (int v = 0; v < 12; ++v)
    for (int u = 0; u < 16; ++u) {
      const Eigen::Vector3d p = T_O_C * (2.5 * camera.pixel_direction(u, v).cast<double>());
      in_band += p.z() >= 1.1 && p.z() <= 1.9;
    }
  const std::vector<Eigen::Vector3d> band = memory.points_in_band(1.1, 1.9);
  EXPECT_EQ(band.size(), in_band);
  EXPECT_GT(in_band, 0u);
  for (const Eigen::Vector3d& p : band) EXPECT_NEAR(p.x(), 2.5, 1e-5);

  EXPECT_TRUE(route_to_frontier(map, gain, agent, rc, &memory).waypoints.empty());
  // Moved out of the way by a correction (2 m further along x), the points
  // block nothing the map does not already block.
  geometry::SE3 T_W_O;
  T_W_O.translation = {2.0, 0.0, 0.0};
  memory.set_correction(T_W_O);
  EXPECT_FALSE(route_to_frontier(map, gain, agent, rc, &memory).waypoints.empty());
}

TEST(FrontierRoute, LegsPassTheGivenLegCheckFromWhereTheAgentWillBe) {
  // A check that allows legs up to 0.6 m: the route to the opening is cut
  // into legs that each pass it, measured from the agent's position for the
  // first and from the previous waypoint after that.
  const VoxelMap map = room(true);
  const ViewGainEvaluator gain(map, ViewGainConfig{});
  const FrontierRouteConfig rc = room_search();
  const Waypoint agent{{-2.03, 0.04, 1.5}, 0.0};
  std::size_t calls = 0;
  const LegCheck short_legs = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    ++calls;
    return (b - a).norm() <= 0.6;
  };
  const FrontierRoute route = route_to_frontier(map, gain, agent, rc, nullptr, short_legs);
  ASSERT_FALSE(route.waypoints.empty());
  EXPECT_GT(calls, 0u);
  Eigen::Vector3d previous = agent.position;
  for (const Waypoint& w : route.waypoints) {
    EXPECT_TRUE(short_legs(previous, w.position)) << (w.position - previous).norm();
    previous = w.position;
  }
  // Without the check the same route needs fewer, longer legs.
  EXPECT_LT(route_to_frontier(map, gain, agent, rc).waypoints.size(), route.waypoints.size());
}

TEST(FrontierRoute, AClosedRoomHasNoFrontier) {
  const VoxelMap map = room(false);
  const ViewGainEvaluator gain(map, ViewGainConfig{});
  const FrontierRouteConfig rc = room_search();
  const FrontierRoute route = route_to_frontier(map, gain, {{-2.0, 0.0, 1.5}, 0.0}, rc);
  EXPECT_TRUE(route.waypoints.empty());
  EXPECT_GT(route.cells_searched, 100u);  // the whole room was searched
}

// A 6 x 6 x 3 m room with a 1 x 1 x 0.7 m table, seen from 1.4 m up by a
// camera whose estimate puts it at 1.0 m (0.4 m of vertical drift): the
// floor is where the estimate places it, 0.4 m below the room's, although
// the walls and the table put points higher in the band; over the table its
// top is the floor; too few points below give none.
TEST(FloorHeight, IsTheLowSurfaceUnderTheAgentInTheEstimatesFrame) {
  geometry::TriangleMesh mesh;
  test::add_box_faces(mesh, {{0, 0, 0}, {6, 6, 3}}, true, geometry::TextureClass::kTextured,
                      geometry::TextureClass::kTextured);
  test::add_box_faces(mesh, {{3.5, 2.5, 0}, {4.5, 3.5, 0.7}}, false,
                      geometry::TextureClass::kTextured, geometry::TextureClass::kTextured);
  const render::Scene scene(mesh);
  render::DepthCameraConfig cc;
  cc.width = 96;
  cc.height = 72;
  const render::DepthCamera camera(cc);
  ObstacleMemory memory;
  for (int k = 0; k < 4; ++k) {  // four headings, the table ahead in the first
    const Eigen::Quaterniond yaw(
        Eigen::AngleAxisd(k * std::numbers::pi / 2.0, Eigen::Vector3d::UnitZ()));
    const geometry::SE3 T_W_C_true = geometry::SE3(yaw, {2.0, 3.0, 1.4}) * cc.T_B_C;
    const geometry::SE3 T_O_C_est = geometry::SE3(yaw, {2.0, 3.0, 1.0}) * cc.T_B_C;
    memory.add_scan(0.1 * k, T_O_C_est, camera.render(scene, T_W_C_true), camera);
  }
  const std::optional<double> floor = floor_height(memory, {2.0, 3.0, 1.0});
  ASSERT_TRUE(floor);
  EXPECT_NEAR(*floor, -0.4, 0.02);
  // Over the table only its top (0.3 m in the estimate) lies near enough.
  FloorQuery over_table;
  over_table.radius_m = 0.4;
  over_table.min_points = 10;
  const std::optional<double> top = floor_height(memory, {4.0, 3.0, 1.0}, over_table);
  ASSERT_TRUE(top);
  EXPECT_NEAR(*top, 0.3, 0.02);
  // Above the room's ceiling nothing lies within 2.5 m below.
  EXPECT_FALSE(floor_height(memory, {2.0, 3.0, 6.0}));
  FloorQuery bad;
  bad.max_depth_m = 0.1;
  EXPECT_THROW(floor_height(memory, {2.0, 3.0, 1.0}, bad), std::invalid_argument);
}

}  // namespace
}  // namespace fpx::explorer
