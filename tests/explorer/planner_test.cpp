// Planner modules on synthetic maps: RRT* rewiring lowers path costs, the
// value computers pick the known best branch, presets reject unknown keys.

#include "fpx/explorer/planning/planner.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <ostream>
#include <string>

#include "fpx/explorer/explore.hpp"
#include "fpx/explorer/sim/landmarks_observation.hpp"
#include "fpx/explorer/sim/observed_area.hpp"
#include "fpx/geometry/input_error.hpp"
#include "fpx/render/depth_camera.hpp"
#include "temp_path.hpp"

namespace fpx::explorer {
namespace {

// A 0.2 m map, known free in |x|, |y| <= half_m and 0.2 <= z <= 2.8 m,
// unknown beyond.
VoxelMap free_box(double half_m) {
  VoxelMapConfig c;
  c.resolution_m = 0.2;
  VoxelMap map(c);
  map.mark_free({-half_m, -half_m, 0.2}, {half_m, half_m, 2.8});
  return map;
}

VoxelMap open_space() { return free_box(8.0); }

double mean_path_cost(TreeKind kind) {
  const VoxelMap map = open_space();
  PlannerConfig c;
  c.tree.kind = kind;
  c.tree.max_nodes = 300;
  c.gain.ray_spacing_rad = 0.5;  // cheap gains: only the tree matters here
  c.gain.max_range_m = 1.0;
  Planner planner(c, 7);
  planner.expand(map, {{0, 0, 1.5}, 0.0}, 600);
  double sum = 0.0;
  for (const auto& n : planner.nodes()) sum += n.path_cost;
  EXPECT_GT(planner.nodes().size(), 100u);
  if (kind == TreeKind::kRrtStar) {
    EXPECT_GT(planner.stats().rewirings, 0u);
  }
  return sum / double(planner.nodes().size());
}

TEST(Planner, RrtStarRewiringLowersPathCosts) {
  // Same samples (same seed), same budget: RRT* parents and rewiring give
  // cheaper paths from the root than the plain nearest-node RRT.
  const double rrt = mean_path_cost(TreeKind::kRrtRebuild);
  const double star = mean_path_cost(TreeKind::kRrtStar);
  EXPECT_LT(star, 0.9 * rrt) << "RRT " << rrt << " RRT* " << star;
}

// The forward camera sees +-36.9 deg: no edge of any tree is steeper than
// max_slope (plus 0.1 m of height), samples above and below included.
class PlannerSlope : public ::testing::TestWithParam<TreeKind> {};

TEST_P(PlannerSlope, NoEdgeIsSteeperThanTheCameraSees) {
  const VoxelMap map = open_space();
  PlannerConfig c;
  c.tree.kind = GetParam();
  c.tree.max_nodes = 300;
  c.gain.ray_spacing_rad = 0.5;
  c.gain.max_range_m = 1.0;
  Planner planner(c, 11);
  planner.expand(map, {{0, 0, 1.5}, 0.0}, 600);
  ASSERT_GT(planner.nodes().size(), 100u);
  const double tan_slope = std::tan(c.tree.max_slope_rad);
  std::size_t climbing = 0;
  for (std::size_t k = 1; k < planner.nodes().size(); ++k) {
    const PlannerNode& n = planner.nodes()[k];
    const Eigen::Vector3d d =
        n.position - planner.nodes()[static_cast<std::size_t>(n.parent)].position;
    EXPECT_LE(std::abs(d.z()), tan_slope * d.head<2>().norm() + 0.1 + 1e-9) << "node " << k;
    climbing += std::abs(d.z()) > 0.3 * d.head<2>().norm();
  }
  EXPECT_GT(climbing, 10u);  // the tree still changes height
}

INSTANTIATE_TEST_SUITE_P(Trees, PlannerSlope,
                         ::testing::Values(TreeKind::kRrtRebuild, TreeKind::kRrtStar),
                         [](const auto& info) {
                           return std::string(info.param == TreeKind::kRrtStar ? "rrt_star"
                                                                               : "rrt_rebuild");
                         });

TEST(Planner, TimeCostIsTheExecutorsFlightAndTurnTime) {
  // v_max 1 m/s, yaw rate 1.57 rad/s, cone 0.52 rad, moves over 0.5 m turn first.
  PlannerConfig c;
  const Planner planner(c, 1);
  const double w = c.cost.yaw_rate_max, cone = c.executor_model.turn_free_half_angle_rad;
  const Waypoint from{{0, 0, 1}, 0.0};
  // 2 m straight ahead, viewing ahead: flight only.
  EXPECT_NEAR(planner.edge_cost(from, {{2, 0, 1}, 0.0}), 2.0, 1e-12);
  // 2 m straight ahead, then a view to the left (pi/2): the turn beyond the cone afterwards.
  EXPECT_NEAR(planner.edge_cost(from, {{2, 0, 1}, std::numbers::pi / 2}),
              2.0 + (std::numbers::pi / 2 - cone) / w, 1e-12);
  // 2 m behind, viewing on: turn until the move is in the cone, fly.
  EXPECT_NEAR(planner.edge_cost(from, {{-2, 0, 1}, std::numbers::pi}),
              2.0 + (std::numbers::pi - cone) / w, 1e-12);
  // 2 m to the left with the view back to yaw 0: both turns count.
  EXPECT_NEAR(planner.edge_cost(from, {{0, 2, 1}, 0.0}),
              2.0 + 2.0 * (std::numbers::pi / 2 - cone) / w, 1e-12);
  // A heading change inside the cone is free.
  EXPECT_NEAR(planner.edge_cost(from, {{2, 1, 1}, 0.0}), std::sqrt(5.0), 1e-12);
  // A short move (0.4 m) does not turn first: its whole yaw change counts.
  EXPECT_NEAR(planner.edge_cost(from, {{0.4, 0, 1}, std::numbers::pi}), 0.4 + std::numbers::pi / w,
              1e-12);
  EXPECT_NEAR(planner.edge_cost(from, {{0.4, 0, 1}, 0.1}), 0.4 + 0.1 / w, 1e-12);
  // Turning in place only.
  EXPECT_NEAR(planner.edge_cost(from, {{0, 0, 1}, 1.0}), 1.0 / w, 1e-12);
}

// root -> a (gain 1, cost 1) -> b (gain 10, cost 1); root -> c (gain 4, cost 1).
std::vector<PlannerNode> two_branches() {
  std::vector<PlannerNode> n(4);
  n[0].children = {1, 3};
  n[1].parent = 0, n[1].gain = 1.0, n[1].edge_cost = 1.0, n[1].children = {2};
  n[2].parent = 1, n[2].gain = 10.0, n[2].edge_cost = 1.0;
  n[3].parent = 0, n[3].gain = 4.0, n[3].edge_cost = 1.0;
  return n;
}

TEST(Planner, GlobalNormalizedValuePicksTheBranchWithTheBestRatio) {
  PlannerConfig c;
  c.value.kind = ValueKind::kGlobalNormalized;
  Planner planner(c, 1);
  planner.set_tree(two_branches());
  planner.compute_values();
  // b: (1 + 10) / 2 = 5.5 beats c: 4 / 1; the root child on b's branch is a.
  EXPECT_DOUBLE_EQ(planner.nodes()[2].value, 5.5);
  EXPECT_DOUBLE_EQ(planner.nodes()[1].value, 5.5);  // subtree max
  EXPECT_DOUBLE_EQ(planner.nodes()[3].value, 4.0);
  EXPECT_EQ(planner.best_child(), 1);
}

TEST(Planner, ExponentialDiscountPrefersTheNearGainWhenLambdaIsLarge) {
  PlannerConfig c;
  c.value.kind = ValueKind::kExponentialDiscount;
  c.value.discount_lambda = 3.0;  // b: 10 e^-6 = 0.025 < c: 4 e^-3 = 0.2
  Planner planner(c, 1);
  planner.set_tree(two_branches());
  planner.compute_values();
  EXPECT_EQ(planner.best_child(), 3);
  c.value.discount_lambda = 0.1;  // b: 10 e^-0.2 = 8.2 > c: 4 e^-0.1 = 3.6
  Planner far(c, 1);
  far.set_tree(two_branches());
  far.compute_values();
  EXPECT_EQ(far.best_child(), 1);
}

TEST(Planner, ARebuiltTreeIsRootedAtTheMovesTargetAndGrowsDuringTheFlight) {
  // RH-NBVP drops its tree with each move. The expansions of the flight (the
  // agent still at its start when the first second's budget comes) must grow
  // the next tree at the target, where next() is called on arrival; rooted
  // at the start it was dropped there, and the agent turned in place instead.
  const VoxelMap map = free_box(2.0);  // unknown beyond: gain near the sides
  PlannerConfig c = load_planner_preset("rh-nbvp");
  c.gain.ray_spacing_rad = 0.2;
  Planner planner(c, 2);
  const Waypoint start{{0, 0, 1.5}, 0.0};
  planner.expand(map, start, 200);
  const Waypoint target = planner.next(map, start);
  ASSERT_EQ(planner.stats().segments, 1u);
  ASSERT_GT((target.position - start.position).norm(), 0.5);  // far enough to tell the roots apart
  planner.expand(map, start, 100);
  ASSERT_FALSE(planner.nodes().empty());
  EXPECT_EQ(planner.nodes()[0].position, target.position);
  EXPECT_GT(planner.nodes().size(), 10u);
  planner.next(map, target);
  EXPECT_EQ(planner.stats().segments, 2u);
  EXPECT_EQ(planner.stats().backtracks, 0u);
}

TEST(Planner, AShortcutReachesNoFartherThanTheGivenLimit) {
  // Same seed, same map, same tree: uncapped, the RRT* shortcut skips along
  // the branch towards the unknown beyond 4 m; capped (few landmarks), it
  // stops at a node within the cap.
  const VoxelMap map = free_box(4.0);
  PlannerConfig c = load_planner_preset("rcp");
  c.gain.kind = GainKind::kNaive;  // no surfaces here for the frontier gain
  c.gain.ray_spacing_rad = 0.2;
  const Waypoint start{{0, 0, 1.5}, 0.0};
  Planner free_planner(c, 3), capped_planner(c, 3);
  free_planner.expand(map, start, 300);
  capped_planner.expand(map, start, 300);
  const Waypoint far = free_planner.next(map, start);
  const Waypoint near = capped_planner.next(map, start, 1.5);
  ASSERT_EQ(free_planner.stats().segments, 1u);
  ASSERT_EQ(capped_planner.stats().segments, 1u);
  ASSERT_GT((far.position - start.position).norm(), 1.5);  // the cap matters here
  EXPECT_LE((near.position - start.position).norm(), 1.5 + 1e-9);
}

// AEP's g_zero: the tree is followed while its best gain reaches
// tree_min_gain_m3 (0.05 m^3); a tree of crumbs hands over to the back
// tracker, whose first step is a quarter turn in place.
struct TreeGainCase {
  double gain_m3;  // of the only child
  bool followed;
};

// Readable in gtest's failure messages (instead of a byte dump).
void PrintTo(const TreeGainCase& c, std::ostream* os) { *os << "gain " << c.gain_m3 << " m3"; }
class PlannerTreeMinGain : public ::testing::TestWithParam<TreeGainCase> {};

TEST_P(PlannerTreeMinGain, ATreeOfCrumbsHandsOverToTheBackTracker) {
  const VoxelMap map = free_box(3.0);
  PlannerConfig c = load_planner_preset("rcp");
  ASSERT_DOUBLE_EQ(c.value.tree_min_gain_m3, 0.05);
  c.tree.update_radius_m = 0.0;  // keep the given gains
  std::vector<PlannerNode> n(2);
  n[0].position = {0, 0, 1.5}, n[0].children = {1};
  n[1].position = {1, 0, 1.5}, n[1].parent = 0, n[1].edge_cost = 1.0;
  n[1].gain = GetParam().gain_m3, n[1].gain_valid = true;
  Planner planner(c, 1);
  planner.set_tree(n);
  const Waypoint to = planner.next(map, {{0, 0, 1.5}, 0.0});
  if (GetParam().followed) {
    EXPECT_EQ(planner.stats().segments, 1u);
    EXPECT_EQ(to.position, n[1].position);
  } else {
    EXPECT_EQ(planner.stats().backtracks, 1u);
    EXPECT_EQ(to.position, n[0].position);
    EXPECT_NEAR(to.yaw, 0.5 * std::numbers::pi, 1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(AroundTheThreshold, PlannerTreeMinGain,
                         ::testing::Values(TreeGainCase{0.04, false}, TreeGainCase{0.06, true}));

struct FixedPose final : ReferencePose {
  Waypoint now() const override { return {{0.5, 0, 1}, 0.0}; }
  bool is_oracle() const override { return true; }
};

TEST(Planner, DriftCostIsTheErrorOfTheEstimateAgainstTheReferenceAtTheSameInstant) {
  // c = (1 - lambda) t + lambda (|x_est - x_ref| + beta theta^2), the
  // reference fixed at (0.5, 0, 1), yaw 0.
  PlannerConfig c;
  c.cost.kind = CostKind::kDrift;
  c.cost.drift_lambda = 0.25;
  c.cost.drift_beta = 2.0;
  c.gain.ray_spacing_rad = 0.5;  // cheap gains: only the costs matter here
  c.gain.max_range_m = 1.0;
  EXPECT_THROW(Planner(c, 1), std::invalid_argument);  // needs the reference
  Planner planner(c, 1, std::make_shared<FixedPose>());
  const VoxelMap map = open_space();
  const Waypoint from{{0, 0, 1}, 0.0}, to{{2, 0, 1}, 0.0};  // 2 s of flight
  const double lambda = c.cost.drift_lambda, beta = c.cost.drift_beta;
  // The next move is planned at (0.5, 3, 1), yaw 0.3: error 3 m and 0.3 rad.
  planner.next(map, {{0.5, 3, 1}, 0.3});
  EXPECT_NEAR(planner.edge_cost(from, to), (1 - lambda) * 2.0 + lambda * (3.0 + beta * 0.09),
              1e-12);
  // During the flight the tree grows from the estimate of that instant,
  // (0.5, 1, 1) yaw 0: the drift term is its error (1 m), not the one at the
  // last next().
  planner.expand(map, {{0.5, 1, 1}, 0.0}, 1);
  EXPECT_NEAR(planner.edge_cost(from, to), (1 - lambda) * 2.0 + lambda * 1.0, 1e-12);
  // The same for every candidate edge: a branch's drift term grows with its
  // number of edges only (the seed's model; it predicts nothing per edge).
  EXPECT_NEAR(planner.edge_cost(from, {{0, 2, 1}, 0.0}) - planner.edge_cost(from, to),
              (1 - lambda) * 2.0 *
                  (std::numbers::pi / 2 - c.executor_model.turn_free_half_angle_rad) /
                  c.cost.yaw_rate_max,
              1e-12);
}

TEST(Planner, TourCostPullsTowardsTheNextTourVertex) {
  // Two children with equal gain and edge cost; the tour's next vertex lies
  // beyond the second: dap-tsp picks it, plain time cost cannot tell them apart.
  std::vector<PlannerNode> n(3);
  n[0].children = {1, 2};
  n[1].parent = 0, n[1].gain = 1.0, n[1].edge_cost = 1.0, n[1].position = {-2, 0, 1};
  n[2].parent = 0, n[2].gain = 1.0, n[2].edge_cost = 1.0, n[2].position = {2, 0, 1};
  PlannerConfig c;
  c.cost.kind = CostKind::kTourDistance;
  EXPECT_THROW(Planner(c, 1), std::invalid_argument);  // needs the reference and the tour
  Planner planner(c, 1, std::make_shared<FixedPose>(), coverage::TourFollower({{10, 0}, {10, 10}}));
  planner.set_tree(n);
  planner.compute_values();
  EXPECT_EQ(planner.best_child(), 2);
  EXPECT_GT(planner.nodes()[2].value, planner.nodes()[1].value);
}

// A run's output folder named like the planner (`-o rcp`, then `--planner rcp`
// from the same directory) is not a preset file: the built-in one is read, and
// the folder itself read as a preset is a one-line input error.
TEST(PlannerPreset, ADirectoryNamedLikeABuiltInIsNotAPreset) {
  const auto dir = fpx::test::temp_path("preset_dir_test");
  std::filesystem::create_directories(dir / "rcp");
  const auto cwd = std::filesystem::current_path();
  std::filesystem::current_path(dir);
  EXPECT_EQ(load_planner_preset("rcp").name, "rcp");
  EXPECT_THROW(read_planner_preset("rcp"), geometry::InputError);
  std::filesystem::current_path(cwd);
  std::filesystem::remove_all(dir);
}

TEST(PlannerPreset, BuiltInPresetsLoadAndUnknownKeysAreRejected) {
  for (const char* name : {"rcp", "aep", "rh-nbvp", "frontier", "dap", "dap-tsp", "dafp",
                           "dafp-tsp", "uap", "uap-tsp"})
    EXPECT_EQ(load_planner_preset(name).name, name);
  // uap reads neither the truth nor a floor-plan pose.
  for (const char* name : {"uap", "uap-tsp"}) {
    EXPECT_TRUE(uses_uncertainty(load_planner_preset(name))) << name;
    EXPECT_FALSE(reads_reference(load_planner_preset(name))) << name;
  }
  EXPECT_EQ(load_planner_preset("rh-nbvp").tree.kind, TreeKind::kRrtRebuild);
  EXPECT_EQ(load_planner_preset("dap").cost.kind, CostKind::kDrift);
  const auto dir = std::filesystem::temp_directory_path();
  const auto bad = dir / "fpx_bad_preset.yaml";
  // The keys every preset must give.
  const std::string x =
      "name: x\ntree: rrt_star\nvalue: global_normalized\ncost: time\ngain: frontier\n";
  std::ofstream(bad) << x << "extension_range: 1.5\n";
  try {
    read_planner_preset(bad.string());
    FAIL() << "accepted an unknown key";
  } catch (const geometry::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("unknown key 'extension_range'"), std::string::npos) << what;
    EXPECT_NE(what.find("extension_range_m"), std::string::npos) << what;  // the valid list
  }
  // An oracle that does not say so.
  std::ofstream(bad) << "name: sneaky\ntree: rrt_star\nvalue: linear\ncost: drift\ngain: naive\n"
                        "reference: true_pose\n";
  EXPECT_THROW(read_planner_preset(bad.string()), geometry::InputError);
  // A missing component or, with a drift cost, a missing reference.
  for (const std::string missing : {"name", "tree", "value", "cost", "gain", "reference"}) {
    std::string text =
        "name: x\ntree: rrt_star\nvalue: linear\ncost: drift\ngain: naive\n"
        "reference: floor_plan\n";
    const auto at = text.find(missing + ":");
    text.erase(at, text.find('\n', at) - at + 1);
    std::ofstream(bad) << text;
    try {
      read_planner_preset(bad.string());
      ADD_FAILURE() << "accepted a preset without " << missing;
    } catch (const geometry::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("missing key '" + missing + "'"), std::string::npos)
          << e.what();
    }
  }
  std::ofstream(bad) << x << "max_slope_deg: 20\n";
  EXPECT_NEAR(read_planner_preset(bad.string()).tree.max_slope_rad, 20.0 * std::numbers::pi / 180.0,
              1e-12);
  std::ofstream(bad) << x << "tree_min_gain_m3: 0.2\n";
  EXPECT_DOUBLE_EQ(read_planner_preset(bad.string()).value.tree_min_gain_m3, 0.2);
  std::ofstream(bad) << x << "max_slope_deg: 0\n";  // nothing could climb or descend
  EXPECT_THROW(read_planner_preset(bad.string()), geometry::InputError);
  // Values the planner cannot use are rejected by the reader, naming the key (found by
  // fuzzing: a zero sampling radius reached the Planner constructor).
  for (const char* line : {"sampling_radius_m: 0", "extension_range_m: -1", "gain_range_m: 0",
                           "sections_per_view: 13", "max_nodes: 1", "expansions_per_s: -2"}) {
    std::ofstream(bad) << x << line << "\n";
    const std::string key = std::string(line).substr(0, std::string(line).find(':'));
    try {
      read_planner_preset(bad.string());
      ADD_FAILURE() << "accepted " << line;
    } catch (const geometry::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
  std::filesystem::remove(bad);
}

}  // namespace
}  // namespace fpx::explorer

namespace fpx::explorer {
namespace {

TEST(Explore, SameSeedSameRunAndTheAgentExplores) {
  floorplan::EnvironmentPlan env;
  env.plan.free.outer = {{{0, 0}, {12, 0}, {12, 9}, {0, 9}}};
  env.plan.free.holes = {{{{3, 3}, {3, 6}, {9, 6}, {9, 3}}}};
  const World world(std::move(env), {}, 7);
  // The observed-area grid holds exactly the free cells: 12 x 9 - 6 x 3 = 90 m^2 at 0.1 m.
  EXPECT_EQ(ObservedArea(world.plan(), 0.1).free_cells(), 9000u);
  // Wall cells by hand: the 4-neighbour ring of the 120 x 90 free block (2 x 120 + 2 x 90)
  // plus the rim of the 60 x 30 hole (2 x 60 + 2 x 30 - 4).
  EXPECT_EQ(ObservedArea(world.plan(), 0.1).wall_cells(), 420u + 176u);
  ExploreConfig c;
  c.planner = load_planner_preset("rcp");
  c.simulation.follow = FollowMode::kEstimate;
  c.duration_s = 60.0;
  const ExploreResult a = explore(world, c, 3);
  const ExploreResult b = explore(world, c, 3);
  EXPECT_EQ(a.simulation.estimate.poses.size(), b.simulation.estimate.poses.size());
  for (std::size_t i = 0; i < a.simulation.estimate.poses.size(); ++i)
    ASSERT_EQ(a.simulation.estimate.poses[i].translation,
              b.simulation.estimate.poses[i].translation);
  EXPECT_EQ(a.simulation.map->binary(), b.simulation.map->binary());
  EXPECT_EQ(a.observed_fraction, b.observed_fraction);
  ASSERT_EQ(a.observed_fraction.size(), 61u);  // t = 0..60 s
  EXPECT_GT(a.simulation.stats.distance_m, 5.0);
  EXPECT_GT(a.observed_fraction.back(), a.observed_fraction.front());
  EXPECT_TRUE(a.simulation.collisions.empty());
  EXPECT_GT(a.observed_wall_fraction.back(), a.observed_wall_fraction.front());
  EXPECT_LE(a.observed_wall_fraction.back(), 1.0);
}

// The executor keeps the camera on the way ahead: whenever the MAV moves,
// its true heading of motion lies within the look-ahead cone of its yaw,
// whether it yaws while flying or flies facing the move; below the landmark
// count of a well-tracked flight, short moves too.
struct LookAheadCase {
  bool yaw_while_flying;
  std::size_t min_tracked;  // ExploreConfig::well_tracked_min_landmarks [-]
  bool expect_off_axis;     // the camera turns off the motion axis during flights
  bool faces_short_moves;   // moves over turn_min_distance_few_landmarks_m are faced
};

// Readable in gtest's failure messages (instead of a byte dump).
void PrintTo(const LookAheadCase& c, std::ostream* os) {
  *os << (c.yaw_while_flying ? "yaw while flying" : "no yaw while flying") << ", min tracked "
      << c.min_tracked;
}

class ExploreLookAhead : public ::testing::TestWithParam<LookAheadCase> {};

TEST_P(ExploreLookAhead, TheMoveStaysInsideTheCameraCone) {
  floorplan::EnvironmentPlan env;
  env.plan.free.outer = {{{0, 0}, {12, 0}, {12, 9}, {0, 9}}};
  env.plan.free.holes = {{{{3, 3}, {3, 6}, {9, 6}, {9, 3}}}};
  const World world(std::move(env), {}, 7);
  ExploreConfig c;
  c.planner = load_planner_preset("rcp");
  c.simulation.follow = FollowMode::kEstimate;  // as fpx explore flies
  c.executor.yaw_while_flying = GetParam().yaw_while_flying;
  c.executor.well_tracked_min_landmarks = GetParam().min_tracked;
  c.duration_s = 90.0;
  const ExploreResult r = explore(world, c, 5);
  const auto& poses = r.simulation.ground_truth.poses;
  // Runs of motion above 0.2 m/s (the MAV stops between moves); moves no longer than
  // turn_min_distance_m (well tracked) are flown without turning first and are skipped.
  const double faced_from_m = GetParam().faces_short_moves
                                  ? c.executor.turn_min_distance_few_landmarks_m + 0.1
                                  : c.executor.turn_min_distance_m + 0.1;
  std::size_t moving = 0, long_moving = 0, off_axis = 0, short_moving = 0;
  std::size_t i = 1;
  while (i < poses.size()) {
    auto step = [&](std::size_t k) { return poses[k].translation - poses[k - 1].translation; };
    if (step(i).head<2>().norm() < 0.02) {
      ++i;
      continue;
    }
    std::size_t end = i;
    double length = 0.0;
    while (end < poses.size() && step(end).head<2>().norm() >= 0.02)
      length += step(end++).head<2>().norm();
    if (length > faced_from_m)
      for (std::size_t k = i; k < end; ++k) {
        ++moving;
        short_moving += length <= c.executor.turn_min_distance_m;
        long_moving += length > c.executor.turn_min_distance_m + 0.1;
        const Eigen::Vector3d d = step(k);
        const double off = std::abs(std::remainder(
            std::atan2(d.y(), d.x()) - yaw_of(poses[k].rotation_matrix()), 2.0 * std::numbers::pi));
        EXPECT_LE(off, c.executor.look_ahead_half_angle_rad + 0.05)
            << "t = " << 0.1 * double(k) << " s";
        // (A short move already inside the cone is flown without a turn.)
        if (length > c.executor.turn_min_distance_m + 0.1) off_axis += off > 0.3;
      }
    i = end;
  }
  EXPECT_GT(moving, 100u);
  if (GetParam().faces_short_moves) {
    EXPECT_GT(short_moving, 0u);  // short moves were checked
  }
  // Yawing while flying turns the camera off the motion axis on the way;
  // flying facing the move keeps it on the axis (but for moves that began
  // inside the cone, which turn to the axis on the way).
  if (GetParam().expect_off_axis) {
    EXPECT_GT(off_axis, long_moving / 5);
  } else {
    EXPECT_LT(off_axis, long_moving / 10);
  }
}

// The textured test walls give far more than 12 landmarks in view; a gate no
// count reaches makes the MAV face every move, short ones too, and fly
// straight, as with yaw_while_flying off.
INSTANTIATE_TEST_SUITE_P(
    YawWhileFlying, ExploreLookAhead,
    ::testing::Values(LookAheadCase{false, 12, false, false}, LookAheadCase{true, 12, true, false},
                      LookAheadCase{true, std::numeric_limits<std::size_t>::max(), false, true}));

TEST(ObservedArea, ADepthImageOfOneWallMarksItsCells) {
  floorplan::EnvironmentPlan env;
  env.plan.free.outer = {{{0, 0}, {12, 0}, {12, 9}, {0, 9}}};
  const World world(std::move(env), {}, 7);
  ObservedArea observed(world.plan(), 0.1, 1);
  // At (1.5, 1.5, 1.5) looking along -x: the 90 deg camera sees the wall x = 0 from
  // y = 0 to y = 3 (30 cells of 0.1 m); its outermost rays end in the corner.
  const render::DepthCamera camera(render::DepthCameraConfig{});
  const geometry::SE3 T_W_B(Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ())),
                            Eigen::Vector3d(1.5, 1.5, 1.5));
  const geometry::SE3 T_W_C = T_W_B * default_camera_in_body();
  observed.add_scan(T_W_C, camera.render(world.scene(), T_W_C), camera);
  const double seen = observed.wall_fraction() * double(observed.wall_cells());
  EXPECT_GE(seen, 30.0 - 0.5);
  EXPECT_LE(seen, 32.0 + 0.5);  // the corner cells of the bottom wall may be grazed
}

}  // namespace
}  // namespace fpx::explorer
