// The simulator's world: Embree line of sight against the exact box oracle,
// landmark observation in the built-in maze, and the true world (as built,
// furnished) beside the plan the agent is given.

#include "fpx/explorer/sim/world.hpp"

#include <gtest/gtest.h>

#include <ostream>
#include <random>

#include "box_world.hpp"
#include "fpx/explorer/sim/scene_line_of_sight.hpp"
#include "fpx/floorplan/extrude.hpp"
#include "fpx/geometry/validate.hpp"

namespace fpx::explorer {
namespace {

TEST(SceneLineOfSight, AgreesWithExactBoxOcclusion) {
  // A 10 x 8 x 3 room with two solid pillars.
  const std::vector<test::Box> pillars{{{3, 2, 0}, {4, 5, 3}}, {{6, 4, 0}, {7.5, 6, 2}}};
  geometry::TriangleMesh mesh;
  test::add_box_faces(mesh, {{0, 0, 0}, {10, 8, 3}}, true, geometry::TextureClass::kTextured,
                      geometry::TextureClass::kSparse);
  for (const auto& p : pillars)
    test::add_box_faces(mesh, p, false, geometry::TextureClass::kTextured,
                        geometry::TextureClass::kTextured);
  const render::Scene scene(mesh);
  const SceneLineOfSight embree(scene);
  const test::BoxLineOfSight exact(pillars);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> x(0.1, 9.9), y(0.1, 7.9), z(0.1, 2.9);
  std::vector<Eigen::Vector3d> to;
  for (int i = 0; i < 2000; ++i) to.emplace_back(x(rng), y(rng), z(rng));
  std::size_t disagree = 0, blocked = 0;
  for (int k = 0; k < 20; ++k) {
    const Eigen::Vector3d from(x(rng), y(rng), z(rng));
    bool inside = false;
    for (const auto& p : pillars)
      inside |= (from.array() >= p.lo.array()).all() && (from.array() <= p.hi.array()).all();
    if (inside) continue;
    std::vector<std::uint8_t> a(to.size()), b(to.size());
    embree.visible(from, to, a);
    exact.visible(from, to, b);
    for (std::size_t i = 0; i < to.size(); ++i) {
      bool target_inside = false;
      for (const auto& p : pillars)
        target_inside |=
            (to[i].array() > p.lo.array()).all() && (to[i].array() < p.hi.array()).all();
      if (target_inside) continue;
      disagree += a[i] != b[i];
      blocked += b[i] == 0;
    }
  }
  EXPECT_GT(blocked, 1000u);  // the pillars do occlude
  EXPECT_EQ(disagree, 0u);
}

TEST(World, MazeStartPoseSeesTexturedWalls) {
  const World world(floorplan::import_environment("maze"), {}, 0);
  EXPECT_GT(world.landmarks().landmarks().size(), 5000u);
  const auto& s = world.start();
  const geometry::SE3 T_W_B(
      Eigen::Quaterniond(Eigen::AngleAxisd(s.yaw_rad, Eigen::Vector3d::UnitZ())), s.position);
  const SceneLineOfSight los(world.scene());
  ObservationConfig config;
  LandmarkObserver observer(config, world.landmarks(), los);
  std::mt19937_64 rng(1);
  std::size_t best = 0;
  // Turn on the spot: some heading must face a wall within range.
  for (int k = 0; k < 8; ++k) {
    const double yaw = s.yaw_rad + k * std::numbers::pi / 4.0;
    const geometry::SE3 T(Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())),
                          s.position);
    std::vector<ObservedLandmark> seen;
    observer.observe(T, rng, seen);
    best = std::max(best, seen.size());
  }
  EXPECT_GE(best, 10u) << "start " << s.position.transpose();
  (void)T_W_B;
}

void expect_same_mesh(const geometry::TriangleMesh& a, const geometry::TriangleMesh& b) {
  EXPECT_EQ(a.vertices, b.vertices);
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.texture, b.texture);
  EXPECT_EQ(a.surface, b.surface);
}

// Today's world, built by hand: the plan extruded, landmarks from mt19937_64(seed).
void expect_world_is_the_plan(const World& world, const floorplan::EnvironmentPlan& env,
                              std::uint64_t seed) {
  const geometry::TriangleMesh mesh = floorplan::extrude(env.plan, env.environment.world);
  expect_same_mesh(world.mesh(), mesh);
  std::mt19937_64 rng(seed);
  const auto landmarks = sample_landmarks(mesh, WorldConfig{}.landmarks, rng);
  ASSERT_EQ(world.landmarks().landmarks().size(), landmarks.size());
  for (std::size_t i = 0; i < landmarks.size(); ++i)
    ASSERT_EQ(world.landmarks().landmarks()[i].position, landmarks[i].position);
  EXPECT_TRUE(world.world_is_plan());
}

struct PlanWorldCase {
  const char* name;
  const char* input;
  TrueWorld truth;
};

// Readable in gtest's failure messages (instead of a byte dump).
void PrintTo(const PlanWorldCase& c, std::ostream* os) { *os << c.name; }

class WorldIsThePlan : public ::testing::TestWithParam<PlanWorldCase> {};

TEST_P(WorldIsThePlan, MeshAndLandmarksAreThePlansExtrusion) {
  const auto env =
      floorplan::import_environment(std::string(FPX_SOURCE_DIR) + "/" + GetParam().input);
  WorldConfig config;
  config.truth = GetParam().truth;
  const World world(env, config, 4);
  expect_world_is_the_plan(world, env, 4);
}

INSTANTIATE_TEST_SUITE_P(
    World, WorldIsThePlan,
    ::testing::Values(
        PlanWorldCase{"maze_kPlan", "assets/environments/maze.yaml", TrueWorld::kPlan},
        PlanWorldCase{"office_kPlan", "assets/environments/office.yaml", TrueWorld::kPlan},
        PlanWorldCase{"plain_plan_no_world_section", "assets/plans/apartment.dxf",
                      TrueWorld::kEnvironment}),
    [](const auto& info) { return std::string(info.param.name); });

// No probe of a 0.3 m sphere around the start touches the true world.
void expect_start_free(const World& world) {
  const SceneLineOfSight los(world.scene());
  const Eigen::Vector3d s = world.start().position;
  std::vector<Eigen::Vector3d> probes;
  for (int k = 0; k < 26; ++k) {
    const Eigen::Vector3d d((k % 3) - 1.0, ((k / 3) % 3) - 1.0, (k / 9) - 1.0);
    if (d.norm() > 0.0) probes.push_back(s + 0.3 * d.normalized());
  }
  std::vector<std::uint8_t> visible(probes.size());
  los.visible(s, probes, visible);
  for (std::size_t i = 0; i < probes.size(); ++i)
    EXPECT_TRUE(visible[i]) << "probe " << probes[i].transpose();
}

TEST(World, MazeAsBuiltIsNotThePlanButKeepsWhatTheAgentIsGiven) {
  const auto env = floorplan::import_environment("maze");
  const World world(env, {}, 0);
  EXPECT_FALSE(world.world_is_plan());
  ASSERT_TRUE(world.has_true_plan());
  EXPECT_EQ(world.plan().free.outer.points, env.plan.free.outer.points);
  EXPECT_NE(world.true_plan().free.outer.points, env.plan.free.outer.points);
  std::size_t clutter = 0;
  for (const auto& o : world.true_plan().obstacles) clutter += o.label == "clutter";
  EXPECT_GT(clutter, 5u);
  EXPECT_GT(world.mesh().triangles.size(),
            floorplan::extrude(env.plan, env.environment.world).triangles.size());
  EXPECT_EQ(world.flight_bounds().min(), floorplan::flight_bounds(env.environment, env.plan).min());
  expect_start_free(world);
  // The as-built draws come from the world seed: the same seed, the same world.
  expect_same_mesh(World(env, {}, 0).mesh(), world.mesh());
}

TEST(World, OfficeFliesThroughTheFurnishedMap) {
  const World world(floorplan::import_environment("office"), {}, 0);
  EXPECT_FALSE(world.world_is_plan());
  EXPECT_TRUE(world.plan().obstacles.empty());
  EXPECT_GE(world.true_plan().obstacles.size(), 20u);
  expect_start_free(world);
}

}  // namespace
}  // namespace fpx::explorer
