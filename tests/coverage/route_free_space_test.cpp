// Visibility routes on real SLAM maps stay in the source map's free pixels:
// an independent raster check (source_raster.hpp) of the route sampled every 1 cm.

#include <gtest/gtest.h>

#include "fpx/coverage/route.hpp"
#include "fpx/floorplan/import.hpp"
#include "source_raster.hpp"
#include "test_data.hpp"

namespace {

constexpr double kStep_m = 0.01;
constexpr double kRobotRadius_m = 0.3;

void expect_route_in_free_pixels(const fpx::floorplan::Plan& plan,
                                 const fpx::test::SourceRaster& raster) {
  const auto start = fpx::coverage::resolve_route_start(plan, std::nullopt, kRobotRadius_m);
  ASSERT_TRUE(start.point) << start.problem;
  fpx::coverage::RouteConfig config;
  config.robot_radius_m = kRobotRadius_m;
  config.coverage_step_m = 0.0;
  const auto route = fpx::coverage::plan_visibility_route(plan, *start.point, config);
  ASSERT_GT(route.viewpoints.size(), 1u);
  const auto check = fpx::test::check_path(raster, route.path, kStep_m, 1.0);
  EXPECT_EQ(check.occupied, 0u) << "of " << check.samples << " samples";
  EXPECT_EQ(check.unknown, 0u) << "of " << check.samples << " samples";
  // The route keeps the robot radius from the plan's walls, and the plan's
  // obstacles contain every pixel that is not free.
  EXPECT_GE(check.min_clearance_m, kRobotRadius_m - 1e-6);
}

TEST(RouteFreeSpace, SlamMapLabAAtTenCentimetres) {
  FPX_REQUIRE_DATA("maps/ipa/lab_a.png");
  const auto image = fpx::test::data_dir() / "maps/ipa/lab_a.png";
  fpx::floorplan::ImportConfig import;
  import.image_resolution_m = 0.1;
  const auto plan = fpx::floorplan::import_plan(image.string(), import);
  const auto raster = fpx::test::read_source_raster(image, 0.1, {0.0, 0.0}, 0.65, 0.196, false);
  expect_route_in_free_pixels(plan, raster);
}

TEST(RouteFreeSpace, SlamMapAwsSmallHouse) {
  FPX_REQUIRE_DATA("maps/aws_small_house/map.yaml");
  const auto yaml = fpx::test::data_dir() / "maps/aws_small_house/map.yaml";
  const auto plan = fpx::floorplan::import_plan(yaml.string());
  expect_route_in_free_pixels(plan, fpx::test::read_source_map(yaml));
}

}  // namespace
