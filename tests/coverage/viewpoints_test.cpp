// Wall samples, sample visibility and the greedy viewpoint cover against
// analytic cases and a brute-force segment-crossing visibility test.

#include "fpx/coverage/viewpoints.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "fpx/geometry/offset.hpp"
#include "fpx/geometry/validate.hpp"
#include "route_test_plans.hpp"

namespace {

using fpx::coverage::SensorModel;
using fpx::coverage::ViewpointConfig;
using fpx::coverage::WallVisibility;
using fpx::geometry::Point2;

double cross(const Point2& a, const Point2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Independent visibility: no boundary edge properly crosses [p, q] (random
/// configurations have no touching cases) and the midpoint is in free space.
bool brute_visible(const fpx::geometry::PolygonWithHoles& region, const Point2& p,
                   const Point2& q) {
  for (const auto& s : fpx::geometry::boundary_segments(region)) {
    const double d1 = cross(q - p, s.a - p), d2 = cross(q - p, s.b - p);
    const double d3 = cross(s.b - s.a, p - s.a), d4 = cross(s.b - s.a, q - s.a);
    if (d1 * d2 < 0.0 && d3 * d4 < 0.0) return false;
  }
  return fpx::geometry::contains(region, 0.5 * (p + q));
}

TEST(WallSamples, WeightsSumToTheBoundaryLengthAndLieInFreeSpace) {
  const auto plan = fpx::test::room(7.3, 5.1, {{2, 2}, {5, 3}}, 1.1);
  const auto samples = fpx::coverage::wall_samples(plan.free, 0.25);
  double sum = 0.0;
  for (const auto& s : samples) {
    sum += s.length_m;
    EXPECT_LE(s.length_m, 0.25 + 1e-12);
    EXPECT_TRUE(fpx::geometry::contains(plan.free, s.position));
  }
  EXPECT_NEAR(sum, fpx::geometry::boundary_length(plan.free), 1e-9);
  // 2 * (7.3 + 5.1) = 24.8 m outer: ceil(7.3 / .25) = 30, ceil(5.1 / .25) = 21; holes 4 * 5 each.
  EXPECT_EQ(samples.size(), 2u * (30 + 21) + 2u * 4u * 5u);
}

TEST(WallVisibility, AgreesWithBruteForceRangeAndLineOfSight) {
  const auto plan = fpx::test::room(10, 8, {{3, 3}, {6.5, 5}, {7, 2}}, 1.4);
  const fpx::geometry::VisibilityComputer vis(plan.free);
  SensorModel sensor;
  sensor.range_m = 4.0;
  const WallVisibility walls(vis, fpx::coverage::wall_samples(plan.free, 0.25), sensor);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> ux(0.1, 9.9), uy(0.1, 7.9);
  int tested = 0;
  while (tested < 30) {
    const Point2 p(ux(rng), uy(rng));
    if (!fpx::geometry::contains(plan.free, p)) continue;
    ++tested;
    const auto seen = walls.seen_all_around(p);
    std::vector<std::size_t> truth;
    for (std::size_t i = 0; i < walls.samples().size(); ++i) {
      const Point2& q = walls.samples()[i].position;
      if ((q - p).norm() <= 4.0 && brute_visible(plan.free, p, q)) truth.push_back(i);
    }
    EXPECT_EQ(seen, truth);
  }
}

TEST(WallVisibility, FieldOfViewAndIncidenceLimits) {
  const auto plan = fpx::test::room(10, 10);
  const fpx::geometry::VisibilityComputer vis(plan.free);
  SensorModel sensor;
  sensor.range_m = 100.0;
  sensor.fov_rad = std::numbers::pi / 2.0;
  const WallVisibility walls(vis, fpx::coverage::wall_samples(plan.free, 0.25), sensor);
  // From the centre facing +x, 90 deg: exactly the east wall (x = 10, |y - 5| <= 5).
  const auto seen = walls.seen({{5, 5}, 0.0});
  ASSERT_FALSE(seen.empty());
  double length = 0.0;
  for (auto i : seen) {
    EXPECT_GT(walls.samples()[i].position.x(), 9.99);
    length += walls.samples()[i].length_m;
  }
  EXPECT_NEAR(length, 10.0, 1e-9);

  SensorModel grazing;
  grazing.range_m = 100.0;
  grazing.max_incidence_rad = std::numbers::pi / 4.0;
  const WallVisibility w2(vis, fpx::coverage::wall_samples(plan.free, 0.25), grazing);
  // From (5, 1), 1 m from the south wall, within 45 deg of its normal: |x - 5| <= 1.
  for (auto i : w2.seen_all_around({5, 1})) {
    const auto& s = w2.samples()[i];
    if (s.position.y() < 0.01) {
      EXPECT_LE(std::abs(s.position.x() - 5.0), 1.0 + 1e-3);
    }
  }
}

TEST(SelectViewpoints, ConvexRoomNeedsOneViewpoint) {
  const auto plan = fpx::test::room(6, 4);
  const fpx::geometry::VisibilityComputer vis(plan.free);
  ViewpointConfig config;
  config.sensor.range_m = 100.0;
  const WallVisibility walls(vis, fpx::coverage::wall_samples(plan.free, 0.25), config.sensor);
  const auto reachable = fpx::geometry::shrink(plan.free, config.robot_radius_m);
  ASSERT_EQ(reachable.size(), 1u);
  const auto candidates = fpx::coverage::viewpoint_candidates(plan.free, reachable[0], config);
  const auto sel = fpx::coverage::select_viewpoints(walls, candidates, std::nullopt, config);
  EXPECT_EQ(sel.viewpoints.size(), 1u);
  EXPECT_DOUBLE_EQ(sel.coverable_fraction, 1.0);
  // With the start inside the convex room, it sees everything itself.
  const auto from_start = fpx::coverage::select_viewpoints(walls, candidates, Point2(3, 2), config);
  EXPECT_TRUE(from_start.viewpoints.empty());
}

TEST(SelectViewpoints, CoversEverythingCoverableWithRangeAndFov) {
  const auto plan = fpx::test::two_rooms();
  const fpx::geometry::VisibilityComputer vis(plan.free);
  for (double fov_deg : {360.0, 120.0}) {
    ViewpointConfig config;
    config.sensor.range_m = 3.0;
    config.sensor.fov_rad = fov_deg * std::numbers::pi / 180.0;
    const WallVisibility walls(vis, fpx::coverage::wall_samples(plan.free, 0.25), config.sensor);
    const auto reachable = fpx::geometry::shrink(plan.free, config.robot_radius_m);
    ASSERT_EQ(reachable.size(), 1u);
    const auto candidates = fpx::coverage::viewpoint_candidates(plan.free, reachable[0], config);
    for (const auto& c : candidates) EXPECT_TRUE(fpx::geometry::contains(reachable[0], c));
    const auto sel = fpx::coverage::select_viewpoints(walls, candidates, std::nullopt, config);
    EXPECT_GT(sel.coverable_fraction, 0.99) << fov_deg;
    EXPECT_NEAR(fpx::coverage::seen_wall_fraction(walls, sel.viewpoints), sel.coverable_fraction,
                1e-12)
        << fov_deg;
    // Every chosen pose is needed: dropping any one loses wall.
    for (std::size_t k = 0; k < sel.viewpoints.size(); ++k) {
      auto fewer = sel.viewpoints;
      fewer.erase(fewer.begin() + static_cast<long>(k));
      EXPECT_LT(fpx::coverage::seen_wall_fraction(walls, fewer), sel.coverable_fraction);
    }
    // 16 x 6 m plan with 3 m range: at least the area-bound number of viewpoints.
    EXPECT_GE(sel.viewpoints.size(), 4u);
  }
}

TEST(PosesAlongPath, StepsAndHeadings) {
  const auto poses = fpx::coverage::poses_along_path({{0, 0}, {1, 0}, {1, 2}}, 0.5);
  ASSERT_EQ(poses.size(), 2u + 4u + 1u);
  EXPECT_NEAR(poses[1].position.x(), 0.5, 1e-12);
  EXPECT_NEAR(poses[0].heading_rad, 0.0, 1e-12);
  EXPECT_NEAR(poses[3].heading_rad, std::numbers::pi / 2.0, 1e-12);
  EXPECT_EQ(poses.back().position, Point2(1, 2));
}

}  // namespace
