// The planner framework: frontier cells against a hand-counted map, explore()
// driving a planner of the caller's, and the FrontierCellPlanner baseline.

#include "fpx/explorer/planning/exploration_planner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "fpx/explorer/explore.hpp"
#include "fpx/explorer/mapping/frontier_cells.hpp"
#include "fpx/explorer/planning/frontier_cell_planner.hpp"
#include "fpx/explorer/planning/move_executor.hpp"
#include "fpx/geometry/input_error.hpp"

namespace fpx::explorer {
namespace {

// A free 2 m box in an otherwise unknown map: the frontier is the box's rim.
TEST(FrontierCells, TheRimOfAFreeBoxInUnknownSpace) {
  VoxelMap map;  // 0.15 m voxels, centres at (k + 1/2) 0.15
  map.mark_free({0.0, 0.0, 0.9}, {2.0, 2.0, 1.1});
  // Centres inside [0, 2]: k = 0..12, 13 per axis; the rim of a 13 x 13 square.
  const std::vector<Eigen::Vector3d> cells = frontier_cells(map, {1.0, 1.0, 1.0}, 5.0);
  ASSERT_EQ(cells.size(), 13u * 4u - 4u);
  const double lo = 0.075, hi = 12.5 * 0.15;
  for (const Eigen::Vector3d& c : cells) {
    const bool on_rim = std::abs(c.x() - lo) < 1e-9 || std::abs(c.x() - hi) < 1e-9 ||
                        std::abs(c.y() - lo) < 1e-9 || std::abs(c.y() - hi) < 1e-9;
    EXPECT_TRUE(on_rim) << c.transpose();
    EXPECT_NEAR(c.z(), 6.5 * 0.15, 1e-9);  // the slice through z = 1.0
  }
  // A radius that reaches only the near corner's cells.
  EXPECT_LT(frontier_cells(map, {0.0, 0.0, 1.0}, 0.5).size(), cells.size());
}

// The room of ExploreLookAhead: 12 x 9 m with a 6 x 3 m block in the middle.
World ring_room() {
  floorplan::EnvironmentPlan env;
  env.plan.free.outer = {{{0, 0}, {12, 0}, {12, 9}, {0, 9}}};
  env.plan.free.holes = {{{{3, 3}, {3, 6}, {9, 6}, {9, 3}}}};
  return World(std::move(env), {}, 7);
}

// Flies a fixed list of waypoints, then hovers; records what it was asked.
// The legs `ahead` are handed over once, after the first move, to an
// executor that flies through corners.
class Scripted final : public ExplorationPlanner {
 public:
  explicit Scripted(std::vector<Waypoint> route, std::vector<Waypoint> ahead = {})
      : route_(std::move(route)), ahead_(std::move(ahead)) {}
  std::vector<Waypoint> legs_ahead(AgentView&, const Waypoint&, std::size_t) override {
    return std::exchange(ahead_, {});
  }
  void think(AgentView&) override { ++thoughts; }
  std::optional<Waypoint> next_ahead(AgentView& view) override {
    ahead_directions.push_back(view.flight_direction());
    if (answers_ahead && k_ < route_.size()) return route_[k_++];
    return std::nullopt;  // stop at the path's end
  }
  Waypoint next(AgentView& view, std::optional<double>) override {
    ++decisions;
    largest_direction_at_rest = std::max(largest_direction_at_rest, view.flight_direction().norm());
    last_time_s = view.time_s();
    if (k_ < route_.size()) return route_[k_++];
    return view.estimate();
  }
  bool segment_clear(AgentView&, const Eigen::Vector3d&, const Eigen::Vector3d& b) override {
    ++checks;  // the room is open: every move is flown, but one into blocked_end
    return !blocked_end || (b - *blocked_end).norm() > 1e-9;
  }
  std::optional<Eigen::Vector3d> blocked_end;  // legs ending here are refused
  bool answers_ahead = false;                  // next_ahead hands out the route's next move
  int thoughts = 0, decisions = 0, checks = 0;
  double last_time_s = 0.0;
  std::vector<Eigen::Vector3d> ahead_directions;  // AgentView::flight_direction() in next_ahead
  double largest_direction_at_rest = 0.0;         // ... in next() [-]

 private:
  std::vector<Waypoint> route_, ahead_;
  std::size_t k_ = 0;
};

TEST(ExploreWithAPlanner, TheExecutorFliesTheCallersWaypoints) {
  const World world = ring_room();
  ExploreConfig c;
  c.simulation.follow = FollowMode::kEstimate;
  c.duration_s = 60.0;
  const Eigen::Vector3d start = world.start().position;
  const std::vector<Waypoint> route = {{start + Eigen::Vector3d(0.0, 1.0, 0.0), 1.57},
                                       {start + Eigen::Vector3d(1.0, 1.0, 0.0), 0.0}};
  Scripted planner(route);
  const ExploreResult r = explore(world, c, 3, planner);
  EXPECT_EQ(planner.thoughts, 60);  // once per simulated second
  EXPECT_GT(planner.decisions, 2);
  EXPECT_GE(planner.checks, 1);  // the 1 m moves are faced and checked before the flight
  EXPECT_EQ(r.timing.decisions, static_cast<std::size_t>(planner.decisions));
  // The estimate ends at the last waypoint (the move is flown on it).
  const Eigen::Vector3d end = r.simulation.estimate.poses.back().translation;
  EXPECT_LT((end - route.back().position).norm(), 0.15) << end.transpose();
  EXPECT_EQ(r.observed_fraction.size(), 61u);
  // Both moves are flown rest to rest, then every move is one in place.
  EXPECT_EQ(r.executor.rest_to_rest_moves, 2u);
  EXPECT_EQ(r.executor.moves_in_place, static_cast<std::size_t>(planner.decisions) - 2);
  EXPECT_EQ(r.executor.paths_ended + r.executor.tracking_brakes + r.executor.blocked_brakes, 0u);
}

// 20 s of a fly-through path from the ring room's start, 4 m east, then 4 m
// north (its end is 5.66 m away), flown on the estimate under `c`; after a
// brake the planner has nothing more and the MAV hovers.
struct EastThenNorth {
  World world = ring_room();
  Scripted planner{{{world.start().position + Eigen::Vector3d(4.0, 0.0, 0.0), 0.0}},
                   {{world.start().position + Eigen::Vector3d(4.0, 4.0, 0.0), 1.57}}};
  ExploreResult fly(ExploreConfig c) {
    c.simulation.follow = FollowMode::kEstimate;
    c.duration_s = 20.0;
    c.executor.well_tracked_min_landmarks = 0;  // every move is flown through its corners
    return explore(world, c, 3, planner);
  }
};

// The farthest the estimate of run `r` gets from `start` [m].
double farthest_from(const ExploreResult& r, const Eigen::Vector3d& start) {
  double farthest = 0.0;
  for (const geometry::SE3& T_W_B : r.simulation.estimate.poses)
    farthest = std::max(farthest, (T_W_B.translation - start).norm());
  return farthest;
}

// The farthest the estimate gets from the start along EastThenNorth [m].
double farthest_along_path(const ExploreConfig& c) {
  EastThenNorth flight;
  return farthest_from(flight.fly(c), flight.world.start().position);
}

// Every tracking count a dip (fly_through_min_landmarks above any count).
double distance_to_brake(double fly_on_m) {
  ExploreConfig c;
  ContinuousFlightConfig flight;
  flight.fly_through_min_landmarks = std::numeric_limits<std::size_t>::max();
  flight.plan_ahead_m = 0.0;
  flight.tracking_dip_fly_on_m = fly_on_m;
  c.executor = with_continuous_flight(c.executor, flight);
  return farthest_along_path(c);
}

// A dip brakes at once (0), after the distance given plus the braking
// distance v_max^2 / (2 a_max) = 0.5 m at most, or where the first leg ends.
TEST(MoveExecutor, ATrackingDipBrakesAtOnceAfterTheDistanceOrAtTheLegsEnd) {
  const KinematicsConfig k;
  const double braking_m = k.v_max * k.v_max / (2.0 * k.a_max);
  EXPECT_LT(distance_to_brake(0.0), 0.1);
  const double after_1_5 = distance_to_brake(1.5);
  EXPECT_GT(after_1_5, 1.5);
  EXPECT_LT(after_1_5, 1.6 + braking_m);
  const double whole_leg = distance_to_brake(100.0);
  EXPECT_GT(whole_leg, 3.8);  // the corner is cut by 0.1 m at most
  EXPECT_LT(whole_leg, 4.1 + braking_m);
}

// A divergence the agent detects 5 s into the run (the simulator's rule with
// a landmark floor above any count) brakes the path in flight: the MAV stops
// short of its end and holds there.
TEST(MoveExecutor, ADetectedDivergenceBrakesThePathInFlight) {
  ExploreConfig c;
  ContinuousFlightConfig flight;
  flight.fly_through_min_landmarks = 0;  // no tracking dip
  c.executor = with_continuous_flight(c.executor, flight);
  EXPECT_GT(farthest_along_path(c), 5.5);  // without a divergence: the path's end
  c.simulation.odometry.divergence.min_tracked = std::numeric_limits<std::size_t>::max();
  c.simulation.odometry.divergence.min_duration = 5.0;
  const double held = farthest_along_path(c);
  EXPECT_GT(held, 0.5);  // it was flying
  EXPECT_LT(held, 5.0);
}

// A fly-through path of eight 0.25 m legs east (fuel's grid legs are that
// short) whose last leg, from 1.75 m on, is blocked: a wall seen on the way.
// It is checked once it starts within the flight until the next image plus
// the braking distance (0.5 + 0.5 m), so the MAV stands still before it;
// checking the next two legs only, it flew the blocked leg to the end (2 m).
TEST(MoveExecutor, AFlyThroughPathStopsBeforeABlockedLegSeveralLegsAhead) {
  const World world = ring_room();
  const Eigen::Vector3d start = world.start().position;
  std::vector<Waypoint> ahead;
  for (int k = 2; k <= 8; ++k) ahead.push_back({start + Eigen::Vector3d(0.25 * k, 0.0, 0.0), 0.0});
  Scripted planner({{start + Eigen::Vector3d(0.25, 0.0, 0.0), 0.0}}, ahead);
  planner.blocked_end = ahead.back().position;
  ExploreConfig c;
  ContinuousFlightConfig flight;
  flight.fly_through_min_landmarks = 0;  // no tracking dip
  flight.plan_ahead_m = 0.0;
  c.executor = with_continuous_flight(c.executor, flight);
  c.executor.well_tracked_min_landmarks = 0;
  c.simulation.follow = FollowMode::kEstimate;
  c.duration_s = 10.0;
  const ExploreResult r = explore(world, c, 3, planner);
  double farthest = 0.0;
  for (const geometry::SE3& T_W_B : r.simulation.estimate.poses)
    farthest = std::max(farthest, (T_W_B.translation - start).norm());
  EXPECT_GT(farthest, 0.5);  // it flew on while the blocked leg was far
  EXPECT_LT(farthest, 1.75);
  EXPECT_EQ(r.executor.blocked_brakes, 1u);  // then the planner has nothing more
  EXPECT_EQ(r.executor.paths_ended + r.executor.tracking_brakes, 0u);
}

// Planning ahead from the end of EastThenNorth's path, the planner sees the
// direction of its last leg, north; asked at rest, none.
TEST(MoveExecutor, ThePlannedEndCarriesTheDirectionOfTheLastLeg) {
  ExploreConfig c;
  ContinuousFlightConfig continuous;
  continuous.fly_through_min_landmarks = 0;  // no tracking dip
  c.executor = with_continuous_flight(c.executor, continuous);
  EastThenNorth flight;
  const ExploreResult r = flight.fly(c);
  // The two legs flown as one path; nothing planned ahead of its end.
  EXPECT_EQ(r.executor.paths_ended, 1u);
  EXPECT_EQ(r.executor.rest_to_rest_moves + r.executor.path_extensions, 0u);
  const Scripted& planner = flight.planner;
  ASSERT_FALSE(planner.ahead_directions.empty());
  for (const Eigen::Vector3d& d : planner.ahead_directions)
    EXPECT_LT((d - Eigen::Vector3d::UnitY()).norm(), 1e-9) << d.transpose();
  EXPECT_EQ(planner.largest_direction_at_rest, 0.0);
}

// Two single legs, 4 m east, then 4 m north handed out when the executor
// plans ahead; fly_through_min_landmarks 0: no tracking dip [-].
ExploreResult east_then_north_single_legs(bool single_legs_as_paths,
                                          std::size_t fly_through_min_landmarks = 0) {
  const World world = ring_room();
  const Eigen::Vector3d start = world.start().position;
  Scripted planner({{start + Eigen::Vector3d(4.0, 0.0, 0.0), 0.0},
                    {start + Eigen::Vector3d(4.0, 4.0, 0.0), 1.57}});
  planner.answers_ahead = true;
  ExploreConfig c;
  ContinuousFlightConfig flight;
  flight.fly_through_min_landmarks = fly_through_min_landmarks;
  flight.single_legs_as_paths = single_legs_as_paths;
  c.executor = with_continuous_flight(c.executor, flight);
  c.executor.well_tracked_min_landmarks = 0;
  c.simulation.follow = FollowMode::kEstimate;
  c.duration_s = 20.0;
  return explore(world, c, 3, planner);
}

// The smallest step between logged estimates within 0.5 m of `corner` [m].
double smallest_step_near(const ExploreResult& r, const Eigen::Vector3d& corner) {
  const std::vector<geometry::SE3>& poses = r.simulation.estimate.poses;
  double smallest = std::numeric_limits<double>::infinity();
  for (std::size_t k = 1; k < poses.size(); ++k)
    if ((poses[k].translation - corner).norm() < 0.5)
      smallest = std::min(smallest, (poses[k].translation - poses[k - 1].translation).norm());
  return smallest;
}

// Flown as a one-leg path, the first leg is extended through the corner by
// the move planned ahead of its end and the MAV does not stop there; flown
// rest to rest, both legs end at rest and nothing is planned ahead.
TEST(MoveExecutor, ASingleLegFlownAsAPathIsExtendedThroughTheCornerWithoutAStop) {
  const Eigen::Vector3d corner = ring_room().start().position + Eigen::Vector3d(4.0, 0.0, 0.0);
  const ExploreResult as_path = east_then_north_single_legs(true);
  EXPECT_EQ(as_path.executor.path_extensions, 1u);
  EXPECT_EQ(as_path.executor.paths_ended, 1u);
  EXPECT_EQ(as_path.executor.rest_to_rest_moves, 0u);
  EXPECT_GT(smallest_step_near(as_path, corner), 0.015);  // over 0.15 m/s at 10 Hz: no stop
  const ExploreResult rest_to_rest = east_then_north_single_legs(false);
  EXPECT_EQ(rest_to_rest.executor.rest_to_rest_moves, 2u);
  EXPECT_EQ(rest_to_rest.executor.path_extensions + rest_to_rest.executor.paths_ended, 0u);
  EXPECT_LT(smallest_step_near(rest_to_rest, corner), 1e-3);
}

// Every tracking count a dip: the one-leg path brakes at once, as every
// path does; the rest-to-rest leg it replaces flies to its end (4 m east).
TEST(MoveExecutor, ASingleLegFlownAsAPathBrakesAtATrackingDip) {
  const std::size_t every_count_a_dip = std::numeric_limits<std::size_t>::max();
  const Eigen::Vector3d start = ring_room().start().position;
  const ExploreResult as_path = east_then_north_single_legs(true, every_count_a_dip);
  EXPECT_GE(as_path.executor.tracking_brakes, 1u);
  EXPECT_EQ(as_path.executor.path_extensions, 0u);
  const ExploreResult rest_to_rest = east_then_north_single_legs(false, every_count_a_dip);
  EXPECT_EQ(rest_to_rest.executor.tracking_brakes, 0u);
  EXPECT_EQ(rest_to_rest.executor.rest_to_rest_moves, 2u);
  // Braked at once: within the braking distance v_max^2 / (2 a_max) = 0.5 m.
  EXPECT_LT(farthest_from(as_path, start), 0.6);
  EXPECT_GT(farthest_from(rest_to_rest, start), 5.5);  // both legs flown: (4, 4) m is 5.66 m away
}

TEST(FrontierCellPlanner, ExploresTheRingRoom) {
  const World world = ring_room();
  ExploreConfig c;
  c.simulation.follow = FollowMode::kEstimate;
  c.duration_s = 180.0;
  FrontierCellPlanner planner;
  const ExploreResult r = explore(world, c, 11, planner);
  EXPECT_GT(r.observed_fraction.back(), 0.8);
  EXPECT_EQ(r.simulation.collisions.size(), 0u);
  EXPECT_GT(r.planner.segments, 10u);
}

// The scan insertion and the observed-area raster run on workers by default;
// on the caller's thread the run must be the same, coverage samples included.
TEST(FrontierCellPlanner, WorkerThreadsChangeNothing) {
  const World world = ring_room();
  ExploreConfig c;
  c.simulation.follow = FollowMode::kEstimate;
  c.duration_s = 60.0;
  FrontierCellPlanner threaded, serial;
  const ExploreResult a = explore(world, c, 5, threaded);
  c.simulation.mapping.background_insertion = false;
  const ExploreResult b = explore(world, c, 5, serial);
  EXPECT_EQ(a.observed_fraction, b.observed_fraction);
  EXPECT_EQ(a.observed_wall_fraction, b.observed_wall_fraction);
  EXPECT_EQ(a.simulation.map->binary(), b.simulation.map->binary());
  ASSERT_EQ(a.simulation.estimate.poses.size(), b.simulation.estimate.poses.size());
  EXPECT_EQ(a.simulation.estimate.poses.back().translation,
            b.simulation.estimate.poses.back().translation);
  EXPECT_GT(a.observed_fraction.back(), a.observed_fraction.front());
}

TEST(FrontierCellPlanner, ValidateNamesTheField) {
  FrontierCellPlannerConfig config;
  config.standoff_m = -1.0;
  try {
    FrontierCellPlanner planner(config);
    FAIL() << "accepted a negative stand-off";
  } catch (const geometry::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("standoff_m"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fpx::explorer
