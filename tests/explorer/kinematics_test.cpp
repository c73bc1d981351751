#include "fpx/explorer/sim/kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace fpx::explorer {
namespace {

TEST(TrapezoidProfile, AnalyticTimes) {
  // L >= v^2/a: T = L/v + v/a.
  const auto p = TrapezoidProfile::make(10.0, 1.0, 1.0);
  EXPECT_DOUBLE_EQ(p.t_total, 11.0);
  EXPECT_DOUBLE_EQ(p.distance(0.5), 0.125);
  EXPECT_DOUBLE_EQ(p.distance(5.0), 4.5);
  EXPECT_DOUBLE_EQ(p.distance(10.5), 10.0 - 0.125);
  EXPECT_DOUBLE_EQ(p.speed(3.0), 1.0);
  // Short segment: triangle, v_peak = sqrt(a L), T = 2 sqrt(L / a).
  const auto q = TrapezoidProfile::make(0.5, 1.0, 2.0);
  EXPECT_DOUBLE_EQ(q.v_peak, 1.0);
  EXPECT_DOUBLE_EQ(q.t_total, 1.0);
  EXPECT_DOUBLE_EQ(q.distance(0.5), 0.25);
}

TEST(WaypointFollower, StraightSegmentFollowsTrapezoid) {
  KinematicsConfig cfg;
  WaypointFollower f(cfg, {Eigen::Vector3d(1, 2, 1.5), 0.0});
  f.push({Eigen::Vector3d(11, 2, 1.5), 0.0});
  // Analytic: s(t) = t^2/2 (t < 1), t - 1/2 (1 <= t <= 10), 10 - (11 - t)^2/2; T = 11 s.
  for (int k = 1; k <= 230; ++k) {
    const MavState& s = f.step();
    const double t = k * cfg.dt;
    const double expect = t < 1.0     ? 0.5 * t * t
                          : t <= 10.0 ? t - 0.5
                          : t < 11.0  ? 10.0 - 0.5 * (11.0 - t) * (11.0 - t)
                                      : 10.0;
    ASSERT_NEAR(s.T_W_B.translation.x(), 1.0 + expect, 1e-9) << "tick " << k;
    ASSERT_NEAR(s.T_W_B.translation.y(), 2.0, 1e-12);
    ASSERT_NEAR(s.T_W_B.translation.z(), 1.5, 1e-12);
    if (k == 219) {
      EXPECT_FALSE(f.idle());
    }
  }
  EXPECT_TRUE(f.idle());
}

TEST(WaypointFollower, YawOnlySegmentTakesAngleOverRateAndWrapsShortWay) {
  KinematicsConfig cfg;
  WaypointFollower f(cfg, {Eigen::Vector3d::Zero(), 3.0});
  f.push({Eigen::Vector3d::Zero(), -3.0});  // short way is +0.2832 rad through pi
  const double dyaw = 2.0 * std::numbers::pi - 6.0;
  const double T = dyaw / cfg.yaw_rate_max;
  int ticks = 0;
  while (!f.idle()) {
    f.step();
    ++ticks;
    ASSERT_LT(ticks, 1000);
  }
  EXPECT_NEAR(ticks * cfg.dt, T, cfg.dt + 1e-9);
  EXPECT_NEAR(f.state().yaw, 3.0 + dyaw, 1e-12);
}

TEST(WaypointFollower, BoundsHoldOnRandomWaypoints) {
  KinematicsConfig cfg;
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-5.0, 5.0), uy(-3.1, 3.1);
  WaypointFollower f(cfg, {Eigen::Vector3d::Zero(), 0.0});
  for (int i = 0; i < 40; ++i) f.push({Eigen::Vector3d(u(rng), u(rng), 0.2 * u(rng)), uy(rng)});
  std::vector<Eigen::Vector3d> p{Eigen::Vector3d::Zero()};
  std::vector<double> yaw{0.0};
  while (!f.idle()) {
    const MavState& s = f.step();
    p.push_back(s.T_W_B.translation);
    yaw.push_back(s.yaw);
    EXPECT_LE(s.velocity.norm(), cfg.v_max + 1e-12);
    EXPECT_LE(std::abs(s.yaw_rate), cfg.yaw_rate_max + 1e-12);
    // Roll and pitch are zero: body z stays world z.
    EXPECT_NEAR((s.T_W_B.rotation_matrix().col(2) - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
    ASSERT_LT(p.size(), 100000u);
  }
  const double h = cfg.dt;
  double vmax = 0, amax = 0, ymax = 0;
  for (std::size_t k = 1; k < p.size(); ++k) {
    vmax = std::max(vmax, (p[k] - p[k - 1]).norm() / h);
    ymax = std::max(ymax, std::abs(yaw[k] - yaw[k - 1]) / h);
    if (k + 1 < p.size()) amax = std::max(amax, (p[k + 1] - 2 * p[k] + p[k - 1]).norm() / (h * h));
  }
  EXPECT_LE(vmax, cfg.v_max + 1e-9);
  EXPECT_LE(ymax, cfg.yaw_rate_max + 1e-9);
  EXPECT_LE(amax, cfg.a_max + 1e-6);
  EXPECT_GT(vmax, 0.9 * cfg.v_max);  // the bounds are actually reached
  EXPECT_GT(amax, 0.9 * cfg.a_max);
}

TEST(WaypointFollower, NoTimeLostAtJoins) {
  KinematicsConfig cfg;
  cfg.dt = 0.07;  // not a divisor of the segment times
  WaypointFollower f(cfg, {Eigen::Vector3d::Zero(), 0.0});
  f.push({Eigen::Vector3d(2, 0, 0), 0.0});  // 3 s
  f.push({Eigen::Vector3d(2, 2, 0), 0.0});  // 3 s
  int ticks = 0;
  while (!f.idle()) {
    f.step();
    ++ticks;
  }
  EXPECT_EQ(ticks, int(std::ceil(6.0 / cfg.dt)));
  EXPECT_NEAR((f.state().T_W_B.translation - Eigen::Vector3d(2, 2, 0)).norm(), 0.0, 1e-12);
}

// A motion is cut to what the MAV can follow: the point moves max_m along the
// motion's own displacement, and the rotation turns by the same share.
TEST(LimitMotionAt, CutsTheDisplacementOfThePointToTheLimit) {
  const Eigen::Vector3d p(10.0, 0.0, 1.0);
  const geometry::SE3 small(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0.03, 0.0, 0.0));
  EXPECT_FALSE(limit_motion_at(small, p, 0.05).has_value());
  // A quarter turn about the origin moves p by 10 sqrt(2) m.
  const geometry::SE3 turn(
      Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ())),
      Eigen::Vector3d::Zero());
  const std::optional<geometry::SE3> part = limit_motion_at(turn, p, 0.5);
  ASSERT_TRUE(part.has_value());
  const Eigen::Vector3d moved = *part * p - p;
  EXPECT_NEAR(moved.norm(), 0.5, 1e-12);
  EXPECT_LT((moved.normalized() - Eigen::Vector3d(-1, 1, 0).normalized()).norm(), 1e-12);
  const double s = 0.5 / (10.0 * std::sqrt(2.0));
  EXPECT_NEAR(geometry::rotation_angle(part->rotation), s * std::numbers::pi / 2, 1e-12);
}

}  // namespace
}  // namespace fpx::explorer
