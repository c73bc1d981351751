#include "fpx/floorplan/environment.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "fpx/floorplan/import.hpp"
#include "fpx/geometry/input_error.hpp"
#include "fpx/geometry/validate.hpp"
#include "temp_path.hpp"

namespace fpx::floorplan {
namespace {

TEST(Environment, BuiltinMazeIsFortyByFortyWithCorridors) {
  const auto path = builtin_environment_path("maze");
  ASSERT_TRUE(path);
  const Environment env = read_environment(*path);
  EXPECT_EQ(env.name, "maze");
  EXPECT_DOUBLE_EQ(env.world.wall_height_m, 3.0);
  const Plan plan = import_plan("maze");
  const auto box = geometry::bounding_box(plan.free);
  EXPECT_NEAR(box.sizes().x(), 39.8, 1e-9);  // 40 m minus the 0.1 m half walls
  EXPECT_NEAR(box.sizes().y(), 39.8, 1e-9);
  EXPECT_GT(plan.free.holes.size(), 5u);  // free-standing wall clusters: the loops
  const StartPose start = start_pose(env, plan);
  EXPECT_TRUE(geometry::contains(plan.free, Eigen::Vector2d(start.position.head<2>())));
}

TEST(Environment, WarehouseHasShelvesAMavCanFlyOver) {
  const Plan plan = import_plan("warehouse");
  const Environment env = read_environment(*builtin_environment_path("warehouse"));
  EXPECT_NEAR(geometry::area(plan.free), 20.0 * 35.0, 1e-9);
  ASSERT_EQ(plan.obstacles.size(), 8u);
  for (const auto& shelf : plan.obstacles) {
    EXPECT_GE(shelf.height_m, 5.0);
    EXPECT_LE(shelf.height_m, 6.0);
  }
  EXPECT_GT(flight_bounds(env, plan).max().z(), 5.5);  // above the shelves
  EXPECT_EQ(env.world.wall_texture, geometry::TextureClass::kSparse);
}

TEST(Environment, UnknownKeysAreErrorsListingTheValidOnes) {
  const auto dir = fpx::test::temp_path("environment_test");
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "env.yaml") << "plan: x.dxf\nwall_hieght_m: 3\n";
  try {
    read_environment((dir / "env.yaml").string());
    FAIL() << "accepted an unknown key";
  } catch (const geometry::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("wall_hieght_m"), std::string::npos) << what;
    EXPECT_NE(what.find("wall_height_m"), std::string::npos) << what;  // the valid keys are listed
  }
  EXPECT_TRUE(is_environment_yaml((dir / "env.yaml").string()));
  std::ofstream(dir / "map.yaml") << "image: m.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n";
  EXPECT_FALSE(is_environment_yaml((dir / "map.yaml").string()));
  std::filesystem::remove_all(dir);
}

TEST(Environment, NamesAreOnlyBuiltins) {
  EXPECT_FALSE(builtin_environment_path("no-such-environment"));
  EXPECT_FALSE(builtin_environment_path("../plans/maze"));
  EXPECT_THROW(import_plan("no-such-environment"), geometry::InputError);
}

}  // namespace
}  // namespace fpx::floorplan
