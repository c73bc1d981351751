// The FUEL planner: its frontier structure against the frontier-cell
// definition of frontier_cells.hpp, its global tour against brute force, its
// incremental update, its path grid's passability rules, the presets, and a short run in a
// hand-built room.

#include "fpx/explorer/planning/fuel_planner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <numeric>
#include <set>
#include <stdexcept>

#include "fpx/explorer/explore.hpp"
#include "fpx/explorer/mapping/frontier_cells.hpp"
#include "fpx/explorer/mapping/obstacle_memory.hpp"
#include "fpx/explorer/planning/frontier_clusters.hpp"
#include "fpx/explorer/planning/fuel_tour.hpp"
#include "fpx/explorer/planning/path_grid.hpp"
#include "fpx/geometry/input_error.hpp"
#include "temp_path.hpp"

namespace fpx::explorer {
namespace {

constexpr double kZ = 1.0;  // the slice height of the hand-built maps [m]
constexpr double kH = 0.15;

// A free box of the slice's height band in an otherwise unknown map.
void free_box(VoxelMap& map, double x0, double y0, double x1, double y1) {
  map.mark_free({x0, y0, kZ - 0.5}, {x1, y1, kZ + 0.5});
}

Eigen::AlignedBox2d everywhere() { return {Eigen::Vector2d(-50, -50), Eigen::Vector2d(50, 50)}; }

std::set<std::pair<int, int>> cells_of(const std::vector<FrontierCluster>& clusters) {
  std::set<std::pair<int, int>> out;
  for (const FrontierCluster& c : clusters)
    for (const Eigen::Vector2i& cell : c.cells) out.insert({cell.x(), cell.y()});
  return out;
}

std::size_t cell_count(const std::vector<FrontierCluster>& clusters) {
  std::size_t n = 0;
  for (const FrontierCluster& c : clusters) n += c.cells.size();
  return n;
}

TEST(FuelFrontier, ALongFrontierIsSplitIntoClustersOfBoundedExtent) {
  VoxelMap map;
  free_box(map, 0.0, 0.0, 12.0, 4.0);  // its rim is one connected frontier, 32 m round
  FuelConfig config;
  FrontierClusters structure(config);
  const FrontierUpdateStats stats = structure.update(map, everywhere(), kZ);
  EXPECT_EQ(stats.dropped, 0u);
  const auto& clusters = structure.clusters();
  // 32 m of frontier in pieces of at most 4 m (2 m either side of the mean).
  EXPECT_GE(clusters.size(), 8u);
  for (const FrontierCluster& c : clusters) {
    for (const Eigen::Vector2i& cell : c.cells) {
      const Eigen::Vector2d p((cell.x() + 0.5) * kH, (cell.y() + 0.5) * kH);
      EXPECT_LE((p - c.mean).norm(), config.cluster_max_extent_m + 1e-9) << c.id;
    }
    ASSERT_FALSE(c.viewpoints.empty());
    for (std::size_t k = 1; k < c.viewpoints.size(); ++k)  // best first
      EXPECT_GE(c.viewpoints[k - 1].visible_cells, c.viewpoints[k].visible_cells);
    for (const FuelViewpoint& v : c.viewpoints)  // in the box, keeping the clearance
      EXPECT_TRUE(v.pose.position.x() > 0.4 && v.pose.position.x() < 11.6 &&
                  v.pose.position.y() > 0.4 && v.pose.position.y() < 3.6)
          << v.pose.position.transpose();
  }
  // Every frontier cell of the map (frontier_cells.hpp) in exactly one cluster.
  const std::vector<Eigen::Vector3d> truth = frontier_cells(map, {6.0, 2.0, kZ}, 20.0);
  std::set<std::pair<int, int>> expected;
  for (const Eigen::Vector3d& p : truth)
    expected.insert(
        {static_cast<int>(std::floor(p.x() / kH)), static_cast<int>(std::floor(p.y() / kH))});
  EXPECT_EQ(cells_of(clusters), expected);
  EXPECT_EQ(cell_count(clusters), expected.size());
}

TEST(FuelFrontier, AnUpdateLeavesTheClustersOutsideTheChangedRegionUntouched) {
  VoxelMap map;
  free_box(map, 0.0, 0.0, 4.0, 4.0);    // room A
  free_box(map, 20.0, 0.0, 24.0, 4.0);  // room B, far from A
  FrontierClusters structure{FuelConfig{}};
  structure.update(map, everywhere(), kZ);
  std::vector<FrontierCluster> before_b;
  for (const FrontierCluster& c : structure.clusters())
    if (c.mean.x() > 10.0) before_b.push_back(c);
  ASSERT_FALSE(before_b.empty());
  // Both rooms grow, but only A's surroundings are said to have changed.
  free_box(map, 4.0, 0.0, 7.0, 4.0);
  free_box(map, 24.0, 0.0, 27.0, 4.0);
  const Eigen::AlignedBox2d near_a(Eigen::Vector2d(-2.0, -2.0), Eigen::Vector2d(9.0, 6.0));
  const FrontierUpdateStats stats = structure.update(map, near_a, kZ);
  EXPECT_GT(stats.removed, 0u);  // A's clusters with a cell that is no longer frontier
  std::vector<FrontierCluster> after_b;
  double max_a_x = 0.0;
  for (const FrontierCluster& c : structure.clusters()) {
    if (c.mean.x() > 10.0)
      after_b.push_back(c);
    else
      max_a_x = std::max(max_a_x, c.box.max().x());
  }
  EXPECT_GT(max_a_x, 6.5);  // A's frontier moved with its wall
  ASSERT_EQ(after_b.size(), before_b.size());
  for (std::size_t k = 0; k < before_b.size(); ++k) {
    EXPECT_EQ(after_b[k].id, before_b[k].id);
    EXPECT_EQ(after_b[k].cells, before_b[k].cells);
    ASSERT_EQ(after_b[k].viewpoints.size(), before_b[k].viewpoints.size());
    for (std::size_t v = 0; v < before_b[k].viewpoints.size(); ++v)
      EXPECT_EQ(after_b[k].viewpoints[v].pose.position, before_b[k].viewpoints[v].pose.position);
  }
  // Said to have changed, B is recomputed too.
  structure.update(map, everywhere(), kZ);
  double max_b_x = 0.0;
  for (const FrontierCluster& c : structure.clusters())
    if (c.mean.x() > 10.0) max_b_x = std::max(max_b_x, c.box.max().x());
  EXPECT_GT(max_b_x, 26.5);
}

// Two rooms joined by a 1.6 m passage the map knows free only at the slice
// height (not 0.3 m above and below).
VoxelMap rooms_with_a_thin_passage() {
  VoxelMap map;
  free_box(map, 0.0, 0.0, 4.0, 4.0);
  free_box(map, 5.0, 0.0, 9.0, 4.0);
  map.mark_free({4.0, 1.2, kZ - 0.1}, {5.0, 2.8, kZ + 0.1});
  return map;
}

const Eigen::AlignedBox2d kRoomsBounds(Eigen::Vector2d(-1.0, -1.0), Eigen::Vector2d(10.0, 5.0));
const Eigen::Vector2d kRoomA(2.0, 2.0), kRoomB(7.0, 2.0);

TEST(FuelPathGrid, APassageFreeOnlyAtTheSliceIsPassableWithoutTheVerticalClearance) {
  const VoxelMap map = rooms_with_a_thin_passage();
  const PathGrid strict(map, nullptr, kRoomsBounds, kZ, {0.4, 0.3});
  EXPECT_FALSE(std::isfinite(strict.distance(strict.distances_from(kRoomA), kRoomB)));
  const PathGrid relaxed(map, nullptr, kRoomsBounds, kZ, {0.4, 0.0});
  const double length = relaxed.distance(relaxed.distances_from(kRoomA), kRoomB);
  EXPECT_GE(length, 5.0 - 0.15);  // the straight line, less one cell of quantisation
  EXPECT_LT(length, 5.5);
}

TEST(FuelPathGrid, AnObstacleMemoryPointInThePassageClosesIt) {
  const VoxelMap map = rooms_with_a_thin_passage();
  // One surface point in the middle of the passage: a camera at (4.5, 0.5)
  // looking along +y sees it 1.5 m ahead.
  render::DepthCameraConfig one_pixel;
  one_pixel.width = 1;
  one_pixel.height = 1;
  const render::DepthCamera camera(one_pixel);
  geometry::SE3 T_O_C;
  T_O_C.translation = {4.5, 0.5, kZ};
  T_O_C.rotation = Eigen::AngleAxisd(-std::numbers::pi / 2.0, Eigen::Vector3d::UnitX());
  ObstacleMemory memory;
  memory.add_scan(0.0, T_O_C, {1, 1, {1.5f}}, camera);
  const std::vector<Eigen::Vector3d> points = memory.points_in_band(kZ - 0.5, kZ + 0.5);
  ASSERT_EQ(points.size(), 1u);
  ASSERT_LT((points[0] - Eigen::Vector3d(4.5, 2.0, kZ)).norm(), 1e-5) << points[0].transpose();
  const auto reaches = [&](const ObstacleMemory* obstacles) {
    const PathGrid grid(map, obstacles, kRoomsBounds, kZ, {0.55, 0.0});  // fuel's 0.4 + 0.15 m
    return std::isfinite(grid.distance(grid.distances_from(kRoomA), kRoomB));
  };
  EXPECT_TRUE(reaches(nullptr));
  EXPECT_FALSE(reaches(&memory));
}

TEST(FuelTour, TheGlobalTourVisitsEveryClusterOnceAndIsShortest) {
  // Eight viewpoints: the tour from the agent at the origin against brute force.
  const std::vector<Eigen::Vector2d> p = {{3, 1},   {-2, 4}, {5, 5}, {1, -3},
                                          {-4, -1}, {6, -2}, {0, 6}, {-3, 3}};
  std::vector<double> from_agent;
  for (const Eigen::Vector2d& q : p) from_agent.push_back(q.norm());
  const auto between = [&](std::size_t i, std::size_t j) { return (p[i] - p[j]).norm(); };
  const std::vector<std::size_t> tour = solve_global_tour(from_agent, between, 200);
  std::vector<std::size_t> sorted = tour;
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::size_t> all(p.size());
  std::iota(all.begin(), all.end(), std::size_t{0});
  EXPECT_EQ(sorted, all);  // every cluster, each exactly once
  const auto cost = [&](const std::vector<std::size_t>& order) {
    double c = from_agent[order[0]];
    for (std::size_t k = 1; k < order.size(); ++k) c += between(order[k - 1], order[k]);
    return c;
  };
  double best = std::numeric_limits<double>::infinity();
  std::vector<std::size_t> perm = all;
  do best = std::min(best, cost(perm));
  while (std::next_permutation(perm.begin(), perm.end()));
  EXPECT_NEAR(cost(tour), best, 1e-9);
}

TEST(FuelTour, TheTimeLowerBoundIsTheSlowerOfFlightAndTurn) {
  EXPECT_DOUBLE_EQ(time_lower_bound(3.0, 0.0, 0.5, 1.0, 1.0), 3.0);
  EXPECT_DOUBLE_EQ(time_lower_bound(0.5, 0.0, 3.0, 1.0, 1.5), 2.0);
  // The short way round: 350 deg apart is 10 deg.
  EXPECT_NEAR(time_lower_bound(0.0, 0.0, 350.0 * std::numbers::pi / 180.0, 1.0, 1.0),
              10.0 * std::numbers::pi / 180.0, 1e-12);
}

TEST(FuelTour, TheFirstMoveCostsTheTurnOfTheFlightsDirection) {
  const Waypoint agent{{0.0, 0.0, 1.0}, 0.0};
  const Waypoint ahead{{2.0, 0.0, 1.0}, 0.0};
  const Waypoint behind{{-2.0, 0.0, 1.0}, 0.0};
  const Waypoint aside{{0.0, 2.0, 1.0}, 0.0};
  const Eigen::Vector3d along_x = Eigen::Vector3d::UnitX();
  // L / v_max + w_c acos(v0^ . d^): 2 s, plus 1.5 s/rad times 0, pi/2, pi.
  EXPECT_DOUBLE_EQ(time_from_agent(2.0, agent, ahead, along_x, 1.5, 1.0, 1.0), 2.0);
  EXPECT_NEAR(time_from_agent(2.0, agent, aside, along_x, 1.5, 1.0, 1.0),
              2.0 + 1.5 * std::numbers::pi / 2.0, 1e-12);
  EXPECT_NEAR(time_from_agent(2.0, agent, behind, along_x, 1.5, 1.0, 1.0),
              2.0 + 1.5 * std::numbers::pi, 1e-12);
  // At rest, or with no weight, it is the time lower bound.
  EXPECT_DOUBLE_EQ(time_from_agent(2.0, agent, behind, Eigen::Vector3d::Zero(), 1.5, 1.0, 1.0),
                   time_lower_bound(2.0, 0.0, 0.0, 1.0, 1.0));
  EXPECT_DOUBLE_EQ(time_from_agent(2.0, agent, behind, along_x, 0.0, 1.0, 1.0), 2.0);
  // The yaw term still bounds it from below: a 3 rad turn at 0.5 rad/s.
  const Waypoint turned{{2.0, 0.0, 1.0}, 3.0};
  EXPECT_DOUBLE_EQ(time_from_agent(2.0, agent, turned, along_x, 1.5, 1.0, 0.5), 6.0);
}

TEST(FuelPlanner, AMavWithoutSpeedOrYawRateIsRefused) {
  KinematicsConfig mav;
  mav.v_max = 0.0;
  EXPECT_THROW(FuelPlanner({}, mav), std::invalid_argument);
  mav.v_max = 1.0;
  mav.yaw_rate_max = std::numeric_limits<double>::infinity();
  EXPECT_THROW(FuelPlanner({}, mav), std::invalid_argument);
  EXPECT_NO_THROW(FuelPlanner({}, KinematicsConfig{}));
}

TEST(FuelTour, TheRefinementPicksTheCheapestChainOfViewpoints) {
  // Two clusters, two candidates each; cost = distance (worked by hand).
  const Waypoint agent{{0, 0, 1}, 0.0};
  const std::vector<std::vector<Waypoint>> layers = {
      {{{2, 0, 1}, 0.0}, {{1, 3, 1}, 0.0}},
      {{{2, 5, 1}, 0.0}, {{4, 0, 1}, 0.0}},
  };
  const PoseCost distance = [](const Waypoint& a, const Waypoint& b) {
    return (a.position - b.position).norm();
  };
  EXPECT_EQ(refine_viewpoints(agent, layers, std::nullopt, distance),
            (std::vector<std::size_t>{0, 1}));  // 2 + 2 = 4
  // Going on to a far viewpoint above changes the best chain.
  const Waypoint then{{2, 9, 1}, 0.0};
  EXPECT_EQ(refine_viewpoints(agent, layers, then, distance),
            (std::vector<std::size_t>{1, 0}));  // 3.16 + 2.24 + 4 = 9.4 < 2 + 5 + 4 = 11
}

TEST(FuelTour, ViewpointsNearerThanTheMinimumDistanceAreSkippedUnlessAllAre) {
  // Candidates best first, 0.1, 1.0, 2.0 and 3.0 m from the agent; the 2 m one unreachable.
  const Eigen::Vector3d agent{0, 0, 1};
  const std::vector<Waypoint> candidates = {
      {{0.1, 0, 1}, 0.0}, {{0, 1.0, 1}, 0.0}, {{-2.0, 0, 1}, 0.0}, {{0, -3.0, 1}, 0.0}};
  const std::vector<bool> reachable = {true, true, false, true};
  using Indices = std::vector<std::size_t>;
  EXPECT_EQ(usable_viewpoints(candidates, reachable, agent, 0.0), (Indices{0, 1, 3}));
  EXPECT_EQ(usable_viewpoints(candidates, reachable, agent, 0.75), (Indices{1, 3}));
  EXPECT_EQ(usable_viewpoints(candidates, reachable, agent, 1.5), (Indices{3}));
  // All reachable ones nearer: every reachable one, best first (FUEL's fallback).
  EXPECT_EQ(usable_viewpoints(candidates, reachable, agent, 5.0), (Indices{0, 1, 3}));
  EXPECT_EQ(usable_viewpoints(candidates, {false, false, false, false}, agent, 0.75), Indices{});
}

TEST(FuelPreset, TheBuiltInPresetIsFuelAndTreeKeysAreRejected) {
  const PlannerConfig c = load_planner_preset("fuel");
  EXPECT_EQ(c.kind, PlannerKind::kFuel);
  EXPECT_EQ(c.name, "fuel");
  EXPECT_EQ(load_planner_preset("rcp").kind, PlannerKind::kTree);
  const auto bad = test::temp_path("fuel_preset.yaml");
  const auto error_of = [&](const std::string& text) -> std::string {
    std::ofstream(bad) << text;
    try {
      read_planner_preset(bad.string());
    } catch (const geometry::InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(error_of("name: f\nplanner: fuel\ncost: time\n").find("'cost' is a tree-planner key"),
            std::string::npos);
  const std::string unknown = error_of("name: f\nplanner: fuel\nmax_leg: 3\n");
  EXPECT_NE(unknown.find("unknown key 'max_leg'"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("max_leg_m"), std::string::npos) << unknown;  // the valid list
  EXPECT_NE(error_of("name: f\nplanner: fuel\nmax_leg_m: -1\n").find("max_leg_m must be"),
            std::string::npos);
  EXPECT_NE(error_of("name: f\nplanner: jet\n").find("'planner': unknown value 'jet'"),
            std::string::npos);
  EXPECT_NE(error_of("name: f\nplanner: fuel\nfly_through_min_landmarks: -1\n")
                .find("fly_through_min_landmarks must be"),
            std::string::npos);
  {
    std::ofstream(bad) << "name: f\nplanner: fuel\nfly_through_min_landmarks: 6\n";
    EXPECT_EQ(read_planner_preset(bad.string()).fuel.fly_through_min_landmarks, 6);
  }
  EXPECT_NE(error_of("name: f\nplanner: fuel\ndirection_weight_s_per_rad: -1\n")
                .find("direction_weight_s_per_rad must be"),
            std::string::npos);
  {
    std::ofstream(bad) << "name: f\nplanner: fuel\ndirection_weight_s_per_rad: 1.5\n";
    EXPECT_DOUBLE_EQ(read_planner_preset(bad.string()).fuel.direction_weight_s_per_rad, 1.5);
  }
  {
    std::ofstream(bad) << "name: f\nplanner: fuel\nrebuild_map_when_stuck: true\n";
    EXPECT_TRUE(read_planner_preset(bad.string()).fuel.rebuild_map_when_stuck);
  }
  EXPECT_NE(error_of("name: f\nplanner: fuel\nrebuild_map_when_stuck: 2\n")
                .find("rebuild_map_when_stuck"),
            std::string::npos);
  {
    std::ofstream(bad) << "name: f\nplanner: fuel\nhold_height_above_floor: true\n";
    EXPECT_TRUE(read_planner_preset(bad.string()).fuel.hold_height_above_floor);
  }
  EXPECT_FALSE(load_planner_preset("fuel").fuel.hold_height_above_floor);
  EXPECT_TRUE(load_planner_preset("fuel").fuel.single_legs_as_paths);
  EXPECT_DOUBLE_EQ(load_planner_preset("fuel").fuel.min_viewpoint_distance_m, 0.75);
  {
    std::ofstream(bad) << "name: f\nplanner: fuel\nmap_fusion: fuel\n";
    EXPECT_EQ(read_planner_preset(bad.string()).fuel.map_fusion, FuelMapFusion::kFuel);
  }
  const std::string fusion = error_of("name: f\nplanner: fuel\nmap_fusion: sdf\n");
  EXPECT_NE(fusion.find("'map_fusion': unknown value 'sdf' (valid: fuel, octomap)"),
            std::string::npos)
      << fusion;
  {
    std::ofstream(bad) << "name: f\nplanner: fuel\ncamera_half_fov_deg: 30\n";
    EXPECT_NEAR(read_planner_preset(bad.string()).fuel.camera_half_fov_rad,
                30.0 * std::numbers::pi / 180.0, 1e-12);
  }
  std::filesystem::remove(bad);
}

// A voxel on the axis of a 1-voxel-wide beam: `hits` scans end in it, then
// `misses` scans pass through it to a point beyond. Its state afterwards.
VoxelState after_hits_then_misses(FuelMapFusion fusion, int hits, int misses) {
  VoxelMapConfig voxels;
  voxels.resolution_m = 0.1;
  voxels = with_map_fusion(voxels, fusion);
  VoxelMap map(voxels);
  const Eigen::Vector3d origin(0.05, 0.05, 0.05);
  const std::vector<Eigen::Vector3f> at_voxel = {Eigen::Vector3f(1.05f, 0.05f, 0.05f)};
  const std::vector<Eigen::Vector3f> beyond = {Eigen::Vector3f(2.05f, 0.05f, 0.05f)};
  for (int k = 0; k < hits; ++k) map.insert(origin, at_voxel);
  for (int k = 0; k < misses; ++k) map.insert(origin, beyond);
  return map.state({1.05, 0.05, 0.05});
}

// Log-odds l(p) = ln(p / (1 - p)), clamped; occupied at l >= l(threshold).
// OctoMap's: hit 0.847, miss -0.405, max 3.511, threshold 0: a saturated
// voxel stays occupied for 8 scans through it and is free after the 9th.
// FUEL's: hit 0.619, miss -0.619, max 2.197, threshold 1.386: free after 2,
// and a new surface is occupied only after its 3rd hit (0.619 k >= 1.386).
TEST(FuelMapFusion, FuelsSensorModelForgetsAStaleSurfaceAfterTwoScansThroughIt) {
  EXPECT_EQ(after_hits_then_misses(FuelMapFusion::kOctoMap, 20, 8), VoxelState::kOccupied);
  EXPECT_EQ(after_hits_then_misses(FuelMapFusion::kOctoMap, 20, 9), VoxelState::kFree);
  EXPECT_EQ(after_hits_then_misses(FuelMapFusion::kFuel, 20, 1), VoxelState::kOccupied);
  EXPECT_EQ(after_hits_then_misses(FuelMapFusion::kFuel, 20, 2), VoxelState::kFree);
  EXPECT_EQ(after_hits_then_misses(FuelMapFusion::kOctoMap, 1, 0), VoxelState::kOccupied);
  EXPECT_EQ(after_hits_then_misses(FuelMapFusion::kFuel, 2, 0), VoxelState::kFree);
  EXPECT_EQ(after_hits_then_misses(FuelMapFusion::kFuel, 3, 0), VoxelState::kOccupied);
  // Only the probabilities change.
  VoxelMapConfig voxels;
  voxels.resolution_m = 0.2;
  voxels.max_range_m = 7.0;
  const VoxelMapConfig fuel = with_map_fusion(voxels, FuelMapFusion::kFuel);
  EXPECT_DOUBLE_EQ(fuel.resolution_m, 0.2);
  EXPECT_DOUBLE_EQ(fuel.max_range_m, 7.0);
  EXPECT_DOUBLE_EQ(fuel.occupancy_threshold, 0.80);
  EXPECT_DOUBLE_EQ(with_map_fusion(voxels, FuelMapFusion::kOctoMap).prob_hit, voxels.prob_hit);
}

TEST(FuelPlanner, ValidateNamesTheField) {
  FuelConfig config;
  config.viewpoint_radius_max_m = 0.5;  // below the minimum ring
  try {
    FuelPlanner planner(config);
    FAIL() << "accepted an empty ring range";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("viewpoint_radius_max_m"), std::string::npos) << e.what();
  }
}

// A hand-built box world: two 6 x 8 m rooms joined by a 2 m door in the wall between.
World two_rooms() {
  floorplan::EnvironmentPlan env;
  env.plan.free.outer = {{{0, 0},
                          {6, 0},
                          {6, 3},
                          {6.3, 3},
                          {6.3, 0},
                          {12.3, 0},
                          {12.3, 8},
                          {6.3, 8},
                          {6.3, 5},
                          {6, 5},
                          {6, 8},
                          {0, 8}}};
  return World(std::move(env), {}, 7);
}

TEST(FuelPlanner, ExploresTwoRoomsWithoutCollision) {
  const World world = two_rooms();
  ExploreConfig c;
  c.simulation.follow = FollowMode::kEstimate;
  c.duration_s = 180.0;
  c.planner = load_planner_preset("fuel");
  const ExploreResult r = explore(world, c, 11);
  EXPECT_GT(r.observed_fraction.back(), 0.85);
  EXPECT_EQ(r.simulation.collisions.size(), 0u);
  EXPECT_GT(r.planner.global_routes, 2u);  // tours planned and flown
  EXPECT_GT(r.planner.nodes_added, 5u);    // clusters grown
}

// The executor took the route's next leg for a fly-through path and braked
// it before the MAV moved (a tracking dip): the legs handed out were not
// flown, so the planner must plan from where the agent is rather than go on
// with the route after them (or count the route as flown).
TEST(FuelPlanner, ARouteWhoseHandedOutLegsWereNotFlownIsPlannedAgain) {
  const World world = two_rooms();
  SimulationConfig config;
  config.follow = FollowMode::kEstimate;
  FlightSimulator sim(world, config, 5, {{3.0, 4.0, kZ}, 0.0});
  sim.clear_start({0.6, 0.6, 0.6});
  for (int k = 0; k < 20; ++k) sim.tick();  // a few depth images at rest
  AgentView view(sim);
  FuelPlanner planner;
  planner.think(view);
  const Waypoint first = planner.next(view, std::nullopt);
  const std::vector<Waypoint> ahead = planner.legs_ahead(view, first, 1);
  ASSERT_EQ(ahead.size(), 1u) << "the test needs a route of three legs or more";
  // The path first -> ahead[0] is braked at once: the agent is still at its
  // start, and the same map gives the same route again, from its first leg.
  const Waypoint again = planner.next(view, std::nullopt);
  EXPECT_LT((again.position - first.position).norm(), 1e-9)
      << again.position.transpose() << " vs " << first.position.transpose();
  const std::vector<Waypoint> ahead_again = planner.legs_ahead(view, again, 100);
  ASSERT_GE(ahead_again.size(), 2u);
  EXPECT_LT((ahead_again[0].position - ahead[0].position).norm(), 1e-9);
  // Handed out in full but braked again, the route is not counted as flown:
  // its target's viewpoint stays, and the same route is planned again.
  const Waypoint third = planner.next(view, std::nullopt);
  EXPECT_LT((third.position - first.position).norm(), 1e-9) << third.position.transpose();
  EXPECT_EQ(planner.stats().global_routes, 3u);
}

// A U of two 3 m wide, 28 m long arms joined at the far end (y 28-31 m).
World long_u() {
  floorplan::EnvironmentPlan env;
  env.plan.free.outer = {
      {{0, 0}, {3, 0}, {3, 28}, {3.3, 28}, {3.3, 0}, {6.3, 0}, {6.3, 31}, {0, 31}}};
  return World(std::move(env), {}, 7);
}

// Flies to `target` (agent frame) tick by tick, the planner thinking every tick.
void fly_to(FlightSimulator& sim, AgentView& view, FuelPlanner& planner, const Waypoint& target) {
  sim.command(target);
  for (int k = 0; k < 4000 && !sim.idle(); ++k) {
    sim.tick();
    planner.think(view);
  }
  ASSERT_TRUE(sim.idle()) << "did not reach " << target.position.transpose();
}

// The agent mapped the U up its left arm, along the top and 7.5 m down the
// right arm, then flew back to the left arm's foot. The only frontier left is
// in the right arm, about 11 m below the top; the only way there runs over
// the top, at least 6 m beyond the box around the agent and the viewpoints
// plus the grid's 3-m margin: the path grid must span what the agent has
// mapped, not only that box.
TEST(FuelPlanner, ARouteThatMustLeaveTheBoxAroundAgentAndViewpointsIsFound) {
  const World world = long_u();
  SimulationConfig config;
  config.follow = FollowMode::kEstimate;
  DriftConfig& drift = config.odometry.drift;  // a map without drift: the test is the grid's span
  drift.sigma_position_per_sqrt_m = drift.sigma_position_per_sqrt_rad = 0.0;
  drift.sigma_yaw_per_sqrt_m = drift.sigma_yaw_per_sqrt_rad = 0.0;
  const double up = std::numbers::pi / 2.0;
  FlightSimulator sim(world, config, 5, {{1.5, 1.0, kZ}, up});
  sim.clear_start({0.6, 0.6, 0.6});
  AgentView view(sim);
  FuelPlanner planner;
  for (const Waypoint& w : std::vector<Waypoint>{{{1.5, 29.5, kZ}, up},
                                                 {{4.8, 29.5, kZ}, 0.0},
                                                 {{4.8, 22.0, kZ}, -up},
                                                 {{4.8, 29.5, kZ}, up},
                                                 {{1.5, 29.5, kZ}, std::numbers::pi},
                                                 {{1.5, 1.5, kZ}, -up}}) {
    fly_to(sim, view, planner, w);
    if (HasFatalFailure()) return;
  }
  const Waypoint first = planner.next(view, std::nullopt);
  ASSERT_EQ(planner.stats().global_routes, 1u) << "no viewpoint reachable";
  std::vector<Waypoint> route{first};
  for (const Waypoint& w : planner.legs_ahead(view, first, 100)) route.push_back(w);
  double top = 0.0;
  for (const Waypoint& w : route) top = std::max(top, w.position.y());
  EXPECT_GT(top, 28.0) << "the route does not go over the top";
  EXPECT_GT(route.back().position.x(), 3.3) << "the route does not end in the right arm";
  EXPECT_LT(route.back().position.y(), 24.0);
}

}  // namespace
}  // namespace fpx::explorer
