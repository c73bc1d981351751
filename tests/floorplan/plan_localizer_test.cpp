// Floor-plan localization on synthetic plans: the depth camera is simulated
// independently (rays cast against the plan's segments at several heights,
// floor and ceiling points included), placed with a wrong estimate; the
// localizer must recover known offsets, reject a corridor seen along its axis
// and give no update without walls in view.

#include "fpx/floorplan/plan_localizer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <ostream>

namespace fpx::floorplan {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

geometry::Ring ring(std::vector<geometry::Point2> points) { return {std::move(points)}; }

// An L-shaped hall with two pillars (CCW outer, CW holes).
Plan hall() {
  Plan p;
  p.free.outer = ring({{0, 0}, {10, 0}, {10, 8}, {4, 8}, {4, 5}, {0, 5}});
  p.free.holes.push_back(ring({{6, 3}, {6, 4}, {7, 4}, {7, 3}}));
  p.free.holes.push_back(ring({{2, 1.5}, {2, 2.5}, {2.8, 2.5}, {2.8, 1.5}}));
  return p;
}

Plan rectangle(double w, double h) {
  Plan p;
  p.free.outer = ring({{0, 0}, {w, 0}, {w, h}, {0, h}});
  return p;
}

// First hit of the ray c + s d on the plan's walls (s > 0), or -1.
double cast(const Plan& plan, const Eigen::Vector2d& c, const Eigen::Vector2d& d) {
  double best = -1.0;
  auto test_ring = [&](const geometry::Ring& r) {
    for (std::size_t k = 0; k < r.points.size(); ++k) {
      const Eigen::Vector2d a = r.points[k], b = r.points[(k + 1) % r.points.size()];
      const Eigen::Vector2d e = b - a;
      const double den = d.x() * e.y() - d.y() * e.x();
      if (std::abs(den) < 1e-12) continue;
      const Eigen::Vector2d w = a - c;
      const double s = (w.x() * e.y() - w.y() * e.x()) / den;
      const double u = (w.x() * d.y() - w.y() * d.x()) / den;
      if (s > 1e-9 && u >= 0.0 && u <= 1.0 && (best < 0.0 || s < best)) best = s;
    }
  };
  test_ring(plan.free.outer);
  for (const auto& h : plan.free.holes) test_ring(h);
  return best;
}

// Depth points of a camera at the true pose (90 deg, 5 m, rays every 0.25
// deg at heights 0.8-2.0 m, plus floor and ceiling returns), placed with the
// estimated pose: p_est = T_est T_true^-1 p_true.
std::vector<Eigen::Vector3f> depth_points(const Plan& plan, const Pose2& truth, const Pose2& est) {
  std::vector<Eigen::Vector3f> out;
  const Eigen::Vector2d c(truth.x, truth.y);
  const Eigen::Rotation2Dd R(est.yaw - truth.yaw);
  const Eigen::Vector2d t = Eigen::Vector2d(est.x, est.y) - R * c;
  auto place = [&](const Eigen::Vector2d& p, double z) {
    const Eigen::Vector2d q = R * p + t;
    out.emplace_back(float(q.x()), float(q.y()), float(z));
  };
  for (double a = -45.0; a <= 45.0; a += 0.25) {
    const Eigen::Vector2d d(std::cos(truth.yaw + a * kDeg), std::sin(truth.yaw + a * kDeg));
    const double s = cast(plan, c, d);
    if (s > 0.0 && s <= 5.0)
      for (double z : {0.8, 1.2, 1.6, 2.0}) place(c + s * d, z);
    place(c + 1.5 * d, 0.0);  // floor
    place(c + 2.0 * d, 2.9);  // ceiling
  }
  return out;
}

struct Offset {
  double dx, dy, dyaw_deg;
};

// Readable in gtest's failure messages (instead of a byte dump).
void PrintTo(const Offset& c, std::ostream* os) {
  *os << "dx " << c.dx << " m, dy " << c.dy << " m, dyaw " << c.dyaw_deg << " deg";
}

class KnownOffset : public ::testing::TestWithParam<Offset> {};

TEST_P(KnownOffset, IsRecoveredWithin2CmAndHalfADegree) {
  const Plan plan = hall();
  const PlanLocalizer localizer(plan);
  const Pose2 truth{7.5, 1.6, 120.0 * kDeg};
  const Offset o = GetParam();
  const Pose2 est{truth.x + o.dx, truth.y + o.dy, truth.yaw + o.dyaw_deg * kDeg};
  // Camera = body here (the camera's pose is what the target needs).
  const LocalizationUpdate u = localizer.localize(depth_points(plan, truth, est), est, est);
  ASSERT_TRUE(u.accepted()) << to_string(u.status) << " rmse " << u.rmse_m << " inliers "
                            << u.inlier_fraction << " info " << u.min_information;
  EXPECT_LT(std::hypot(u.T_W_B.x - truth.x, u.T_W_B.y - truth.y), 0.02);
  EXPECT_LT(std::abs(std::remainder(u.T_W_B.yaw - truth.yaw, 2 * std::numbers::pi)), 0.5 * kDeg);
}

INSTANTIATE_TEST_SUITE_P(UpToOneMetreAndTenDegrees, KnownOffset,
                         ::testing::Values(Offset{0.0, 0.0, 0.0}, Offset{0.3, -0.2, 3.0},
                                           Offset{-0.6, 0.4, -6.0}, Offset{0.7, 0.7, 0.0},
                                           Offset{0.0, -1.0, 10.0}, Offset{-0.5, 0.0, -10.0}));

TEST(PlanLocalizer, SourceKeepsTheWallBandOnly) {
  const Plan plan = hall();
  const PlanLocalizer localizer(plan);
  const Pose2 truth{7.5, 1.6, 120.0 * kDeg};
  const auto points = depth_points(plan, truth, truth);
  const auto source = localizer.source_cloud(points);
  ASSERT_FALSE(source.empty());
  // Every kept point lies on a wall (floor points at 1.5 m, ceiling at 2 m do not).
  for (const auto& p : source) {
    const Eigen::Vector2d d = p - Eigen::Vector2d(truth.x, truth.y);
    const double s = cast(plan, {truth.x, truth.y}, d.normalized());
    EXPECT_NEAR(s, d.norm(), 1e-3);
  }
}

TEST(PlanLocalizer, ACorridorAlongItsAxisIsDegenerateAndRejected) {
  const Plan plan = rectangle(30.0, 2.0);
  const PlanLocalizer localizer(plan);
  const Pose2 truth{10.0, 1.0, 0.0};
  const Pose2 est{10.4, 1.0, 0.0};  // off along the axis: the walls cannot tell
  const LocalizationUpdate u = localizer.localize(depth_points(plan, truth, est), est, est);
  EXPECT_EQ(u.status, LocalizationStatus::kDegenerate) << to_string(u.status);
  EXPECT_FALSE(u.accepted());
  EXPECT_DOUBLE_EQ(u.T_W_B.x, est.x);  // the odometry stands
}

TEST(PlanLocalizer, NoWallsInViewGivesNoUpdate) {
  const Plan plan = rectangle(30.0, 30.0);
  const PlanLocalizer localizer(plan);
  const Pose2 est{15.0, 15.0, 0.3};
  EXPECT_TRUE(localizer.target_cloud(est).points.empty());
  const LocalizationUpdate u = localizer.localize({}, est, est);
  EXPECT_EQ(u.status, LocalizationStatus::kNoWallsInView);
  EXPECT_FALSE(u.accepted());
}

TEST(PlanLocalizer, TargetIsTheVisibleWallsInTheSector) {
  // Facing +x from (1, 1) in a 10 x 2 corridor with 5 m range: the two long
  // walls from x = 1 to where the 90 deg sector leaves them (x = 2), plus up
  // to the range... both walls are 1 m away: the sector (+-45 deg plus the
  // margin) meets them between x = 1 + 1/tan(45 deg + margin) and the range.
  const Plan plan = rectangle(10.0, 2.0);
  PlanLocalizerConfig c;
  c.fov_margin_rad = 0.0;
  const PlanLocalizer localizer(plan, c);
  const auto target = localizer.target_cloud({1.0, 1.0, 0.0});
  ASSERT_FALSE(target.points.empty());
  const double x_far = 1.0 + std::sqrt(25.0 - 1.0);
  double visible_length = 0.0;
  for (const auto& p : target.points) {
    EXPECT_TRUE(std::abs(p.y()) < 1e-9 || std::abs(p.y() - 2.0) < 1e-9);
    EXPECT_GE(p.x(), 2.0 - 1e-6);
    EXPECT_LE(p.x(), x_far + 1e-6);
    visible_length += c.spacing_m;
  }
  // Two walls of (x_far - 2) each, one sample per spacing.
  EXPECT_NEAR(visible_length, 2.0 * (x_far - 2.0), 2.0 * c.spacing_m);
}

TEST(PlanLocalizer, NonFinitePointsAndPosesAreNoUpdateNotACrash) {
  // A diverged estimator can hand over NaN or infinite coordinates.
  const Plan plan = hall();
  const PlanLocalizer localizer(plan);
  const Pose2 truth{7.5, 1.6, 120.0 * kDeg};
  auto points = depth_points(plan, truth, truth);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t k = 0; k < points.size(); k += 3) points[k].x() = nan;
  points.emplace_back(std::numeric_limits<float>::infinity(), 1.0f, 1.0f);
  const LocalizationUpdate ok = localizer.localize(points, truth, truth);
  EXPECT_TRUE(ok.accepted()) << to_string(ok.status);  // the finite two thirds still match
  const Pose2 lost{std::nan(""), 1.0, 0.0};
  EXPECT_FALSE(localizer.localize(points, lost, lost).accepted());
}

TEST(LocalizationTrigger, FiresEveryThirtyCentimetresOrThirtyDegrees) {
  LocalizationTrigger trigger;
  EXPECT_TRUE(trigger.due({0, 0, 0}));
  trigger.reset({0, 0, 0});
  EXPECT_FALSE(trigger.due({0.2, 0.0, 0.0}));
  EXPECT_TRUE(trigger.due({0.2, 0.25, 0.0}));
  EXPECT_FALSE(trigger.due({0.0, 0.0, 29.0 * kDeg}));
  EXPECT_TRUE(trigger.due({0.0, 0.0, -31.0 * kDeg}));
}

}  // namespace
}  // namespace fpx::floorplan
