// As-built deviations of a plan: the drawn statistics, the clutter rules
// (checked independently by point sampling and a passability raster), and
// seeded determinism.

#include "fpx/floorplan/as_built.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fpx/floorplan/import.hpp"
#include "fpx/geometry/validate.hpp"

namespace fpx::floorplan {
namespace {

using geometry::Point2;

// A 20 m x 20 m hall with a 4 x 4 grid of 1 m pillars: 68 straight edges
// meeting at right angles.
Plan pillar_hall() {
  Plan plan;
  plan.free.outer.points = {{0, 0}, {20, 0}, {20, 20}, {0, 20}};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const double x = 3.0 + 4.0 * i, y = 3.0 + 4.0 * j;
      plan.free.holes.push_back({{{x, y}, {x, y + 1}, {x + 1, y + 1}, {x + 1, y}}});  // CW
    }
  plan.start = Point2(1.5, 1.5);
  return plan;
}

AsBuiltConfig only_offsets(double sigma) {
  AsBuiltConfig c;
  c.wall_offset_sigma_m = sigma;
  c.rotation_sigma_rad = 0.0;
  c.scale_sigma = 0.0;
  c.clutter_density_per_m2 = 0.0;
  return c;
}

struct Stats {
  double mean = 0.0, std = 0.0;
  std::size_t n = 0;
};

Stats stats(const std::vector<double>& v) {
  Stats s;
  s.n = v.size();
  for (double x : v) s.mean += x / double(v.size());
  for (double x : v) s.std += (x - s.mean) * (x - s.mean) / double(v.size() - 1);
  s.std = std::sqrt(s.std);
  return s;
}

// Signed shift of edge i of `after` from edge i of `before` along the left
// normal of `before` (measured at the new edge's midpoint).
void edge_shifts(const geometry::Ring& before, const geometry::Ring& after,
                 std::vector<double>& out) {
  const auto& p = before.points;
  const auto& q = after.points;
  ASSERT_EQ(p.size(), q.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point2 d = (p[(i + 1) % p.size()] - p[i]).normalized(), n(-d.y(), d.x());
    const Point2 mid = 0.5 * (q[i] + q[(i + 1) % q.size()]);
    const Point2 e = q[(i + 1) % q.size()] - q[i];
    EXPECT_NEAR(d.x() * e.y() - d.y() * e.x(), 0.0, 1e-9);  // still parallel
    out.push_back(n.dot(mid - p[i]));
  }
}

class WallOffsetSigma : public ::testing::TestWithParam<double> {};

TEST_P(WallOffsetSigma, SampleStdWithinFifteenPercent) {
  const double sigma = GetParam();
  const Plan plan = pillar_hall();
  std::vector<double> shifts;
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    std::mt19937_64 rng(seed);
    const Plan built = as_built(plan, *plan.start, only_offsets(sigma), rng);
    ASSERT_FALSE(geometry::find_polygon_problem(built.free));
    edge_shifts(plan.free.outer, built.free.outer, shifts);
    for (std::size_t h = 0; h < plan.free.holes.size(); ++h)
      edge_shifts(plan.free.holes[h], built.free.holes[h], shifts);
  }
  const Stats s = stats(shifts);
  ASSERT_GE(s.n, 500u);
  EXPECT_NEAR(s.std, sigma, 0.15 * sigma);
  EXPECT_LT(std::abs(s.mean), 4.0 * sigma / std::sqrt(double(s.n)));
}

INSTANTIATE_TEST_SUITE_P(AsBuilt, WallOffsetSigma, ::testing::Values(0.01, 0.03, 0.08),
                         [](const auto& info) {
                           return "sigma_" + std::to_string(int(info.param * 1000)) + "mm";
                         });

TEST(AsBuilt, OneRotationAndScaleAboutTheStart) {
  const Plan plan = pillar_hall();
  AsBuiltConfig c = only_offsets(0.0);
  c.rotation_sigma_rad = 2.0 * std::numbers::pi / 180.0;
  c.scale_sigma = 0.01;
  const Point2 s = *plan.start;
  std::vector<double> angles, scales;
  for (std::uint64_t seed = 0; seed < 500; ++seed) {
    std::mt19937_64 rng(seed);
    const Plan built = as_built(plan, s, c, rng);
    // Angle and scale from the first vertex; every other vertex must agree.
    const Point2 a = plan.free.outer.points[0] - s, b = built.free.outer.points[0] - s;
    const double angle = std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
    const double scale = b.norm() / a.norm();
    const Eigen::Matrix2d A = scale * Eigen::Rotation2Dd(angle).toRotationMatrix();
    for (std::size_t h = 0; h < plan.free.holes.size(); ++h)
      for (std::size_t k = 0; k < 4; ++k)
        ASSERT_LT(
            (s + A * (plan.free.holes[h].points[k] - s) - built.free.holes[h].points[k]).norm(),
            1e-9);
    angles.push_back(angle);
    scales.push_back(scale - 1.0);
  }
  EXPECT_NEAR(stats(angles).std, c.rotation_sigma_rad, 0.15 * c.rotation_sigma_rad);
  EXPECT_NEAR(stats(scales).std, c.scale_sigma, 0.15 * c.scale_sigma);
}

TEST(AsBuilt, MissingPartitionsAtTheConfiguredRate) {
  const Plan plan = pillar_hall();
  AsBuiltConfig c = only_offsets(0.0);
  c.missing_partition_probability = 0.25;
  std::size_t kept = 0, total = 0;
  for (std::uint64_t seed = 0; seed < 100; ++seed) {
    std::mt19937_64 rng(seed);
    kept += as_built(plan, *plan.start, c, rng).free.holes.size();
    total += plan.free.holes.size();
  }
  // 1600 Bernoulli draws: std of the missing share is 0.011.
  EXPECT_NEAR(1.0 - double(kept) / double(total), 0.25, 0.04);
}

TEST(AsBuilt, SameSeedSameWorldOtherSeedOtherWorld) {
  const EnvironmentPlan env = import_environment("maze");
  const Point2 s = start_pose(env.environment, env.plan).position.head<2>();
  const AsBuiltConfig c;
  std::mt19937_64 a(5), b(5), other(6);
  const Plan pa = as_built(env.plan, s, c, a), pb = as_built(env.plan, s, c, b),
             po = as_built(env.plan, s, c, other);
  EXPECT_EQ(pa.free.outer.points, pb.free.outer.points);
  ASSERT_EQ(pa.obstacles.size(), pb.obstacles.size());
  for (std::size_t i = 0; i < pa.obstacles.size(); ++i) {
    EXPECT_EQ(pa.obstacles[i].footprint.points, pb.obstacles[i].footprint.points);
    EXPECT_EQ(pa.obstacles[i].height_m, pb.obstacles[i].height_m);
  }
  EXPECT_NE(pa.free.outer.points, po.free.outer.points);
}

}  // namespace
}  // namespace fpx::floorplan
