// Exact coverage against hand-computed areas and wall lengths.

#include "fpx/coverage/coverage_exact.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace fpx::coverage {
namespace {

using geometry::Point2;
using geometry::Ring;

Ring box(double x0, double y0, double x1, double y1, bool ccw) {
  Ring r{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
  if (!ccw) std::reverse(r.points.begin(), r.points.end());
  return r;
}

floorplan::Plan room(double w, double h, std::vector<Ring> holes = {}) {
  floorplan::Plan plan;
  plan.free.outer = box(0, 0, w, h, true);
  plan.free.holes = std::move(holes);
  return plan;
}

PoseSample pose(double x, double y, double yaw = 0.0, double t = 0.0, double d = 0.0) {
  return {t, d, {x, y}, yaw};
}

CoverageConfig config(double range, double fov_deg) {
  CoverageConfig c;
  c.sensor.range_m = range;
  c.sensor.fov_rad = fov_deg * std::numbers::pi / 180.0;
  c.min_unseen_area_m2 = 0.01;
  return c;
}

TEST(CoverageExact, OnePoseAllAroundSeesTheWholeSquareRoom) {
  const auto result = compute_coverage(room(10, 10), {pose(5, 5)}, config(20.0, 360.0));
  EXPECT_NEAR(result.free_area_m2, 100.0, 1e-12);
  EXPECT_NEAR(result.area_fraction, 1.0, 1e-9);
  EXPECT_NEAR(result.wall_length_m, 40.0, 1e-12);
  EXPECT_NEAR(result.wall_fraction, 1.0, 1e-9);
  EXPECT_TRUE(result.unseen_regions.empty());
  ASSERT_EQ(result.samples.size(), 1u);
  EXPECT_EQ(result.poses_outside, 0u);
}

TEST(CoverageExact, SquarePillarCastsTheHandComputedShadow) {
  // Room [0,10]^2, pillar [4,6]^2, viewpoint (2,5). The rays through the
  // pillar corners (4,4) and (4,6) hit x = 10 at y = 1 and y = 9: the shadow
  // is the trapezoid (4,4) (10,1) (10,9) (4,6) (area (2 + 8) / 2 * 6 = 30)
  // minus the pillar (4): 26 m^2, centroid (30 * 7.6 - 4 * 5) / 26 = 8 in x.
  // Unseen walls: three pillar faces (6 m) and x = 10 for y in [1, 9] (8 m).
  const auto plan = room(10, 10, {box(4, 4, 6, 6, false)});
  const auto result = compute_coverage(plan, {pose(2, 5)}, config(100.0, 360.0));
  EXPECT_NEAR(result.free_area_m2, 96.0, 1e-12);
  EXPECT_NEAR(result.seen_area_m2, 70.0, 1e-9);
  EXPECT_NEAR(result.area_fraction, 70.0 / 96.0, 1e-9);
  EXPECT_NEAR(result.wall_length_m, 48.0, 1e-12);
  EXPECT_NEAR(result.seen_wall_length_m, 34.0, 1e-9);
  ASSERT_EQ(result.unseen_regions.size(), 1u);
  EXPECT_NEAR(result.unseen_regions[0].area_m2, 26.0, 1e-9);
  EXPECT_NEAR(result.unseen_regions[0].centroid.x(), 8.0, 1e-9);
  EXPECT_NEAR(result.unseen_regions[0].centroid.y(), 5.0, 1e-9);
}

TEST(CoverageExact, RangeLimitedDiscAndSector) {
  // A disc of radius 3 in open space: pi r^2, minus at most arc length * chord
  // error for the inscribed polygon; a 90 deg sector is a quarter of it.
  auto c = config(3.0, 360.0);
  c.sensor.max_chord_error_m = 1e-4;
  const auto disc = compute_coverage(room(20, 20), {pose(10, 10)}, c);
  const double circle = std::numbers::pi * 9.0;
  EXPECT_LE(disc.seen_area_m2, circle);
  EXPECT_GE(disc.seen_area_m2, circle - 2.0 * std::numbers::pi * 3.0 * 1e-4);
  EXPECT_DOUBLE_EQ(disc.seen_wall_length_m, 0.0);
  c.sensor.fov_rad = std::numbers::pi / 2.0;
  const auto sector = compute_coverage(room(20, 20), {pose(10, 10, 1.0)}, c);
  EXPECT_LE(sector.seen_area_m2, circle / 4.0);
  EXPECT_GE(sector.seen_area_m2, circle / 4.0 - 0.5 * std::numbers::pi * 3.0 * 1e-4);
}

TEST(CoverageExact, MountYawTurnsTheSector) {
  // Carrier facing +x, sensor mounted at +90 deg: it looks along +y. From
  // (5,1) in [0,10]^2 the wedge |x - 5| <= y - 1 covers a triangle of base 10
  // and height 5 (25 m^2) below y = 6 and full rows above (4 x 10 = 40 m^2).
  auto c = config(20.0, 90.0);
  c.sensor.mount_yaw_rad = std::numbers::pi / 2.0;
  const auto result = compute_coverage(room(10, 10), {pose(5, 1, 0.0)}, c);
  EXPECT_NEAR(result.seen_area_m2, 65.0, 1e-9);
}

TEST(CoverageExact, CorridorWalkedEndToEndWithNinetyDegreeFov) {
  // Corridor [0,20] x [0,2] walked along y = 1 from x = 0.5 to 19.5 facing +x.
  // The first pose's wedge |y - 1| <= x - 0.5 leaves the strip x < 0.5 (1 m^2)
  // and two unit right triangles (0.5 m^2 each) unseen; everything else is seen
  // by some later pose. Walls: y = 0 and y = 2 are seen from x = 1.5 on
  // (2 x 18.5 m), the far end wall (2 m) too, the near end wall not: 39 of 44 m.
  Trajectory t;
  t.poses = {{0.0, {0.5, 1.0}, 0.0}, {19.0, {19.5, 1.0}, 0.0}};
  const auto result = compute_coverage(room(20, 2), sample_trajectory(t, {}), config(5.0, 90.0));
  EXPECT_NEAR(result.seen_area_m2, 38.0, 1e-9);
  EXPECT_NEAR(result.area_fraction, 0.95, 1e-9);
  EXPECT_NEAR(result.seen_wall_length_m, 39.0, 1e-9);
  EXPECT_NEAR(result.wall_fraction, 39.0 / 44.0, 1e-9);
  EXPECT_NEAR(result.path_length_m, 19.0, 1e-12);
  EXPECT_NEAR(result.duration_s, 19.0, 1e-12);
  ASSERT_EQ(result.samples.size(), 77u);  // 19 m / 0.25 m + 1
  for (std::size_t i = 1; i < result.samples.size(); ++i) {
    EXPECT_GE(result.samples[i].area_fraction, result.samples[i - 1].area_fraction);
    EXPECT_GE(result.samples[i].wall_fraction, result.samples[i - 1].wall_fraction);
    EXPECT_GT(result.samples[i].distance_m, result.samples[i - 1].distance_m);
  }
  // The unseen region at the start: 2 m^2 (strip plus two triangles).
  ASSERT_EQ(result.unseen_regions.size(), 1u);
  EXPECT_NEAR(result.unseen_regions[0].area_m2, 2.0, 1e-9);
}

TEST(CoverageExact, PosesOutsideTheFreeRegionSeeNothingAndAreCounted) {
  const auto plan = room(10, 10, {box(4, 4, 6, 6, false)});
  const auto result =
      compute_coverage(plan, {pose(5, 5), pose(-3, 2), pose(2, 5)}, config(100.0, 360.0));
  EXPECT_EQ(result.poses_outside, 2u);
  EXPECT_FALSE(result.samples[0].inside);
  EXPECT_DOUBLE_EQ(result.samples[1].area_fraction, 0.0);
  EXPECT_NEAR(result.samples[2].area_fraction, 70.0 / 96.0, 1e-9);
}

TEST(CoverageExact, TileSizeDoesNotChangeTheExactUnion) {
  // Many overlapping sectors along a loop: the tiled union must not depend on
  // the tile size (tiles are a speed device only).
  const auto plan = room(12, 8, {box(3, 3, 5, 5, false), box(7, 2, 9, 6, false)});
  Trajectory t;
  t.poses = {{0, {1, 1}, 0},
             {10, {11, 1}, 1.57},
             {16, {11, 7}, 3.14},
             {26, {1, 7}, -1.57},
             {32, {1, 1.5}, 0}};
  const auto samples = sample_trajectory(t, {});
  auto c = config(4.0, 90.0);
  c.tile_m = 1.5;
  const auto small = compute_coverage(plan, samples, c);
  c.tile_m = 100.0;
  const auto one = compute_coverage(plan, samples, c);
  EXPECT_NEAR(small.seen_area_m2, one.seen_area_m2, 1e-9);
  double merged = 0.0;
  for (const auto& p : small.seen) merged += geometry::area(p);
  EXPECT_NEAR(merged, small.seen_area_m2, 1e-6);
  double unseen = 0.0;
  for (const auto& r : small.unseen_regions) unseen += r.area_m2;
  EXPECT_LE(unseen, small.free_area_m2 - small.seen_area_m2 + 1e-6);
}

TEST(CoverageExact, HeatMapCountsHowOftenEachCellWasSeen) {
  // Two all-around poses in an empty room: every free cell seen twice.
  auto c = config(100.0, 360.0);
  c.heat_cell_m = 0.5;
  const auto result = compute_coverage(room(4, 2), {pose(1, 1), pose(3, 1)}, c);
  const HeatMap& h = result.heat;
  ASSERT_GT(h.cols, 0);
  std::size_t free = 0;
  for (std::size_t k = 0; k < h.counts.size(); ++k) {
    if (h.free[k]) {
      ++free;
      EXPECT_EQ(h.counts[k], 2u);
    } else {
      EXPECT_EQ(h.counts[k], 0u);
    }
  }
  EXPECT_EQ(free, 32u);  // 8 x 4 cells of 0.5 m
  EXPECT_EQ(h.max_count(), 2u);
}

TEST(CoverageExact, TurningInPlaceAndRevisitingChangeOnlyTheHeatMap) {
  // A pose repeated (turning in place with an all-around sensor) and a second
  // pass through already-seen space (full tiles are skipped) must give the
  // same exact union as a single pass, and the heat map must still count
  // every pose.
  const auto plan = room(12, 8, {box(3, 3, 5, 5, false), box(7, 2, 9, 6, false)});
  auto c = config(3.0, 360.0);
  c.tile_m = 2.0;
  c.heat_cell_m = 0.5;
  const std::vector<PoseSample> once{pose(1, 1),  pose(6, 1), pose(11, 1),
                                     pose(11, 7), pose(6, 7), pose(1, 7)};
  std::vector<PoseSample> twice;
  for (int pass = 0; pass < 2; ++pass)
    for (const auto& p : once) {
      twice.push_back(p);
      twice.push_back(pose(p.position.x(), p.position.y(), 1.0));  // turned in place
    }
  const auto a = compute_coverage(plan, once, c);
  const auto b = compute_coverage(plan, twice, c);
  EXPECT_NEAR(a.seen_area_m2, b.seen_area_m2, 1e-9);
  EXPECT_NEAR(a.seen_wall_length_m, b.seen_wall_length_m, 1e-9);
  ASSERT_EQ(a.heat.counts.size(), b.heat.counts.size());
  for (std::size_t k = 0; k < a.heat.counts.size(); ++k)
    EXPECT_EQ(b.heat.counts[k], 4 * a.heat.counts[k]);
}

}  // namespace
}  // namespace fpx::coverage
