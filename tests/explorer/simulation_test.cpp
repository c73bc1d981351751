// The given-path simulation: determinism of the run logs, following modes,
// collisions against the true world, and the flight-plan readers.

#include "fpx/explorer/sim/simulation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "fpx/explorer/sim/flight_plan.hpp"
#include "fpx/explorer/sim/run_log.hpp"
#include "fpx/geometry/trajectory_io.hpp"
#include "temp_path.hpp"

namespace fpx::explorer {
namespace {

namespace fs = std::filesystem;

// A 12 x 9 m hall (3 m walls, textured) around a 6 x 3 m block: a loop.
World hall() {
  floorplan::EnvironmentPlan env;
  env.environment.name = "hall";
  env.plan.free.outer = {{{0, 0}, {12, 0}, {12, 9}, {0, 9}}};
  env.plan.free.holes = {{{{3, 3}, {3, 6}, {9, 6}, {9, 3}}}};  // CW hole
  return World(std::move(env), {}, 7);
}

std::vector<Waypoint> loop_path(int laps) {
  std::vector<Eigen::Vector2d> path{{1.5, 1.5}};
  for (int k = 0; k < laps; ++k)
    for (const Eigen::Vector2d& p : {Eigen::Vector2d(10.5, 1.5), Eigen::Vector2d(10.5, 7.5),
                                     Eigen::Vector2d(1.5, 7.5), Eigen::Vector2d(1.5, 1.5)})
      path.push_back(p);
  return waypoints_along(path, 1.2);
}

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Simulation, SameSeedGivesByteIdenticalLogs) {
  const World world = hall();
  const auto path = loop_path(2);
  SimulationConfig config;
  const fs::path a = fpx::test::temp_path("sim_a"), b = fpx::test::temp_path("sim_b"),
                 c = fpx::test::temp_path("sim_c");
  write_run_logs(a.string(), simulate_flight(world, path, config, 42));
  config.mapping.background_insertion = false;  // threading must not change a byte
  write_run_logs(b.string(), simulate_flight(world, path, config, 42));
  write_run_logs(c.string(), simulate_flight(world, path, config, 43));
  for (const char* f :
       {"gt.tum", "est.tum", "keyframes.json", "events.jsonl", "tracking.csv", "map.bt"}) {
    const std::string bytes = read_bytes(a / f);
    EXPECT_GT(bytes.size(), 100u) << f;
    EXPECT_EQ(bytes, read_bytes(b / f)) << f;
  }
  EXPECT_EQ(read_bytes(a / "gt.tum"), read_bytes(c / "gt.tum"));    // truth follows the path
  EXPECT_NE(read_bytes(a / "est.tum"), read_bytes(c / "est.tum"));  // another seed, other drift
  for (const auto& d : {a, b, c}) fs::remove_all(d);
}

TEST(Simulation, TruthModeFliesThePathAndLogsReadAsTum) {
  const World world = hall();
  const auto path = loop_path(1);
  const SimulationResult r = simulate_flight(world, path, {}, 1);
  EXPECT_EQ(r.stats.waypoints_flown, path.size());
  EXPECT_FALSE(r.stats.timed_out);
  EXPECT_TRUE(r.collisions.empty());
  EXPECT_NEAR(r.stats.distance_m, 2 * (9.0 + 6.0), 1e-6);  // the loop's perimeter
  EXPECT_FALSE(r.diverged);
  EXPECT_GT(r.stats.mean_tracked, 10.0);  // textured walls
  EXPECT_LT((r.ground_truth.poses.back().translation - path.back().position).norm(), 1e-9);
  // Keyframes every 0.5 m / 15 deg: at least the distance over 0.5 m.
  EXPECT_GE(r.keyframes.size(), 60u);
  // The logs round-trip through the TUM reader.
  const fs::path dir = fpx::test::temp_path("sim_tum");
  write_run_logs(dir.string(), r);
  const geometry::Trajectory gt = geometry::read_tum((dir / "gt.tum").string());
  const geometry::Trajectory est = geometry::read_tum((dir / "est.tum").string());
  ASSERT_EQ(gt.size(), r.ground_truth.size());
  ASSERT_EQ(est.size(), gt.size());
  EXPECT_NEAR(gt.stamps[10], 1.0, 1e-12);  // 10 Hz log
  EXPECT_LT((gt.poses.back().translation - r.ground_truth.poses.back().translation).norm(), 1e-6);
  // The agent's map: the walls it flew along are occupied voxels.
  // (The wall y = 0 lies on a voxel boundary: either side may hold the hits.)
  EXPECT_TRUE(r.map->state({6.0, 0.05, 1.2}) == VoxelState::kOccupied ||
              r.map->state({6.0, -0.05, 1.2}) == VoxelState::kOccupied);
  EXPECT_EQ(r.map->state({6.0, 1.5, 1.2}), VoxelState::kFree);
  fs::remove_all(dir);
}

TEST(Simulation, FlyingThroughTheBlockIsACollision) {
  const World world = hall();
  const auto path = waypoints_along({{1.5, 4.5}, {10.5, 4.5}}, 1.2);  // straight through the block
  const SimulationResult r = simulate_flight(world, path, {}, 1);
  ASSERT_EQ(r.collisions.size(), 2u);  // entering and leaving the solid block's faces
  EXPECT_NEAR(r.collisions.front().position.x(), 3.0 - 0.2, 0.06);  // radius 0.2 m, 1 m/s ticks
  EXPECT_NEAR(r.collisions.back().position.x(), 9.0 - 0.2, 0.06);
  EXPECT_NEAR(r.collisions.front().duration_s, 0.4, 0.06);  // the sphere crosses the face
}

TEST(Simulation, EstimateModeMovesTheTrueFlightByTheDrift) {
  const World world = hall();
  const auto path = loop_path(1);
  SimulationConfig config;
  config.follow = FollowMode::kEstimate;
  const SimulationResult r = simulate_flight(world, path, config, 5);
  // The estimate ends near the commanded end point while the truth is off by
  // the drift at the last segment start (and vice versa for truth mode).
  const Eigen::Vector3d end = path.back().position;
  const double est_off = (r.estimate.poses.back().translation - end).norm();
  const double gt_off = (r.ground_truth.poses.back().translation - end).norm();
  EXPECT_GT(gt_off, 1e-3);
  EXPECT_LT(est_off, gt_off + 0.05);
}

// Distance from (x, y) to the boundary of the box [x0, x1] x [y0, y1] [m].
double to_box_boundary(double x, double y, double x0, double y0, double x1, double y1) {
  const double dx = std::max({x0 - x, 0.0, x - x1}), dy = std::max({y0 - y, 0.0, y - y1});
  if (dx > 0.0 || dy > 0.0) return std::hypot(dx, dy);
  return std::min({x - x0, x1 - x, y - y0, y1 - y});
}

// The share of the map's occupied voxels 0.6-2.4 m up (away from floor and
// ceiling) whose centre lies within one voxel of a true wall of the hall.
double occupied_share_on_walls(const VoxelMap& map) {
  const double h = map.config().resolution_m;
  std::size_t occupied = 0, on_wall = 0;
  for (double x = -2.0 + 0.5 * h; x < 14.0; x += h)
    for (double y = -2.0 + 0.5 * h; y < 11.0; y += h)
      for (double z = 0.6 + 0.5 * h; z < 2.4; z += h) {
        if (map.state({x, y, z}) != VoxelState::kOccupied) continue;
        ++occupied;
        const double d =
            std::min(to_box_boundary(x, y, 0, 0, 12, 9), to_box_boundary(x, y, 3, 3, 9, 6));
        on_wall += d <= h;
      }
  return occupied == 0 ? 0.0 : double(on_wall) / double(occupied);
}

// A VIO whose loop closures on the hall's laps correct it by decimetres.
SimulationConfig poor_vio() {
  SimulationConfig config;
  config.odometry.drift.sigma_position_per_sqrt_m = 0.04;
  config.odometry.drift.sigma_yaw_per_sqrt_m = 0.01;
  return config;
}

// The hall's three laps flown with `config`, seed 3.
SimulationResult three_laps(const SimulationConfig& config) {
  return simulate_flight(hall(), loop_path(3), config, 3);
}

// Three laps of the hall with a poor VIO: its loop closures move the
// keyframes by decimetres, and the map built again from the kept scans at
// their corrected poses lies on the true walls more than the map that keeps
// every scan where it was first placed.
TEST(Simulation, MapReintegrationPutsScansWhereTheLoopClosuresMovedThem) {
  SimulationConfig config = poor_vio();
  const SimulationResult kept = three_laps(config);
  config.mapping.reintegration.enabled = true;
  config.mapping.reintegration.min_shift_m = 0.1;
  config.mapping.reintegration.min_interval_s = 0.0;
  const SimulationResult rebuilt = three_laps(config);
  EXPECT_EQ(kept.stats.map_rebuilds, 0u);
  EXPECT_GE(rebuilt.stats.map_rebuilds, 1u);
  // The flight and the SLAM are the same; only the map differs.
  EXPECT_EQ(rebuilt.keyframes.size(), kept.keyframes.size());
  EXPECT_EQ(rebuilt.estimate.poses.back().translation, kept.estimate.poses.back().translation);
  const double share_kept = occupied_share_on_walls(*kept.map);
  const double share_rebuilt = occupied_share_on_walls(*rebuilt.map);
  std::printf("occupied voxels on the walls: kept %.3f, rebuilt %.3f (%zu rebuilds)\n", share_kept,
              share_rebuilt, rebuilt.stats.map_rebuilds);
  EXPECT_GT(share_rebuilt, share_kept + 0.05);
}

// Flies `path` like simulate_flight, then asks for a rebuild and ticks on
// at rest; returns what the request answered.
bool fly_then_request_rebuild(FlightSimulator& sim, const std::vector<Waypoint>& path) {
  for (std::size_t next = 1; next < path.size() || !sim.idle(); sim.tick())
    if (sim.idle() && next < path.size()) sim.command(path[next++]);
  const bool asked = sim.request_map_rebuild();
  for (int k = 0; k < 10; ++k) sim.tick();
  return asked;
}

// Not automatic: the loop closures that rebuilt the map above leave it as
// it was first built, byte for byte, until the agent asks; then it is built
// again once, on the true walls as above.
TEST(Simulation, MapReintegrationOnRequestRebuildsOnlyWhenAsked) {
  SimulationConfig config = poor_vio();
  const SimulationResult kept = three_laps(config);
  config.mapping.reintegration.enabled = true;
  config.mapping.reintegration.automatic = false;
  config.mapping.reintegration.min_shift_m = 0.1;
  const SimulationResult unasked = three_laps(config);
  EXPECT_EQ(unasked.stats.map_rebuilds, 0u);
  EXPECT_EQ(unasked.map->binary(), kept.map->binary());

  const World world = hall();
  const auto path = loop_path(3);
  FlightSimulator sim(world, config, 3, path.front());
  EXPECT_TRUE(fly_then_request_rebuild(sim, path));
  EXPECT_EQ(sim.map_rebuilds(), 1u);
  const SimulationResult asked = sim.finish();
  EXPECT_GT(occupied_share_on_walls(*asked.map), occupied_share_on_walls(*kept.map) + 0.05);

  config.mapping.reintegration.enabled = false;  // no scans kept: nothing to rebuild from
  FlightSimulator none(world, config, 3, path.front());
  EXPECT_FALSE(fly_then_request_rebuild(none, path));
  EXPECT_EQ(none.map_rebuilds(), 0u);
}

TEST(Simulation, MapReintegrationIsTheSameBytesOnOneThread) {
  const World world = hall();
  const auto path = loop_path(2);
  SimulationConfig config;
  config.odometry.drift.sigma_position_per_sqrt_m = 0.04;
  config.mapping.reintegration.enabled = true;
  config.mapping.reintegration.min_shift_m = 0.05;
  const SimulationResult a = simulate_flight(world, path, config, 4);
  config.mapping.background_insertion = false;
  const SimulationResult b = simulate_flight(world, path, config, 4);
  EXPECT_GE(a.stats.map_rebuilds, 1u);
  EXPECT_EQ(a.map->binary(), b.map->binary());
}

TEST(FlightPlan, RouteVerticesTurnInPlaceThenFlyForward) {
  const auto w = waypoints_along({{0, 0}, {2, 0}, {2, 3}}, 1.0);
  ASSERT_EQ(w.size(), 4u);
  EXPECT_DOUBLE_EQ(w[0].yaw, 0.0);
  EXPECT_EQ(w[1].position, Eigen::Vector3d(2, 0, 1));
  EXPECT_DOUBLE_EQ(w[1].yaw, 0.0);
  EXPECT_EQ(w[2].position, w[1].position);  // turn in place
  EXPECT_NEAR(w[2].yaw, std::numbers::pi / 2, 1e-12);
  EXPECT_EQ(w[3].position, Eigen::Vector3d(2, 3, 1));
}

TEST(FlightPlan, SimplifiedPolylineStaysWithinTolerance) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 0.02);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i <= 400; ++i) {
    const double t = i * 0.05;
    points.emplace_back(t, std::sin(t) + noise(rng), 0.1 * t);
  }
  const double tol = 0.05;
  const auto kept = simplify_polyline(points, tol);
  ASSERT_GE(kept.size(), 2u);
  EXPECT_EQ(kept.front(), 0u);
  EXPECT_EQ(kept.back(), points.size() - 1);
  EXPECT_LT(kept.size(), points.size() / 3);
  // Brute force: every dropped point is within tol of its kept segment.
  for (std::size_t k = 0; k + 1 < kept.size(); ++k) {
    const Eigen::Vector3d a = points[kept[k]], b = points[kept[k + 1]];
    for (std::size_t i = kept[k] + 1; i < kept[k + 1]; ++i) {
      const double t = std::clamp((points[i] - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
      EXPECT_LE((a + t * (b - a) - points[i]).norm(), tol + 1e-12);
    }
  }
}

}  // namespace
}  // namespace fpx::explorer
