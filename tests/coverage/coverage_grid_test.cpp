// The grid (Bresenham) method agrees with the exact method.

#include "fpx/coverage/coverage_grid.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "fpx/coverage/coverage_exact.hpp"

namespace fpx::coverage {
namespace {

geometry::Ring box(double x0, double y0, double x1, double y1, bool ccw) {
  geometry::Ring r{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
  if (!ccw) std::reverse(r.points.begin(), r.points.end());
  return r;
}

TEST(CoverageGrid, PillarShadowMatchesTheHandComputedArea) {
  floorplan::Plan plan;
  plan.free.outer = box(0, 0, 10, 10, true);
  plan.free.holes = {box(4, 4, 6, 6, false)};
  GridCoverageConfig config;
  config.sensor.range_m = 100.0;
  config.sensor.fov_rad = 2.0 * std::numbers::pi;
  const auto grid = compute_grid_coverage(plan, {{0.0, 0.0, {2.02, 5.01}, 0.0}}, config);
  EXPECT_EQ(grid.free_cells, 200u * 200u - 40u * 40u);
  EXPECT_NEAR(grid.area_fraction, 70.0 / 96.0, 0.01);
}

TEST(CoverageGrid, AgreesWithTheExactMethodAlongALoop) {
  floorplan::Plan plan;
  plan.free.outer = {{{0, 0}, {14, 0}, {14, 9}, {6, 9}, {6, 6}, {0, 6}}};
  plan.free.holes = {box(3, 2, 4.5, 3.5, false), box(8, 3, 11, 5, false)};
  Trajectory t;
  t.poses = {{0, {1, 1}, 0},        {10, {12.5, 1}, 1.57}, {16, {12.5, 7.5}, 3.14},
             {22, {7, 7.5}, -1.57}, {26, {7, 4}, 3.14},    {30, {1, 4.5}, -1.57}};
  const auto samples = sample_trajectory(t, {});
  for (const double fov_deg : {90.0, 360.0}) {
    CoverageConfig exact_config;
    exact_config.sensor.range_m = 4.0;
    exact_config.sensor.fov_rad = fov_deg * std::numbers::pi / 180.0;
    exact_config.sensor.max_chord_error_m = 0.001;
    const auto exact = compute_coverage(plan, samples, exact_config);
    GridCoverageConfig grid_config;
    grid_config.sensor = exact_config.sensor;
    grid_config.cell_m = 0.05;
    const auto grid = compute_grid_coverage(plan, samples, grid_config);
    EXPECT_GT(exact.area_fraction, 0.3);
    if (fov_deg < 360.0) {
      EXPECT_LT(exact.area_fraction, 0.95);
    }
    EXPECT_NEAR(grid.area_fraction, exact.area_fraction, 0.015) << fov_deg;
    EXPECT_NEAR(grid.wall_fraction, exact.wall_fraction, 0.04) << fov_deg;
  }
}

}  // namespace
}  // namespace fpx::coverage
