#include "fpx/explorer/sim/corner_path.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "fpx/explorer/sim/kinematics.hpp"

namespace fpx::explorer {
namespace {

// Distance from p to the polyline through `points`.
double distance_to_polyline(const Eigen::Vector3d& p, const std::vector<Eigen::Vector3d>& points) {
  double best = (p - points.front()).norm();
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const Eigen::Vector3d d = points[i + 1] - points[i];
    const double s = std::clamp((p - points[i]).dot(d) / d.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (p - (points[i] + s * d)).norm());
  }
  return best;
}

// Rest-to-rest time of a straight leg from va to vb with v_max, a_max.
double leg_time(double length, double va, double vb, double v_max, double a) {
  const double peak = std::min(v_max, std::sqrt(a * length + 0.5 * (va * va + vb * vb)));
  const double d_up = (peak * peak - va * va) / (2 * a), d_down = (peak * peak - vb * vb) / (2 * a);
  return (peak - va) / a + (length - d_up - d_down) / peak + (peak - vb) / a;
}

// Checks the path's invariants on a fine time grid: within the limits,
// continuous, within the cut of the polyline, at rest at both ends.
void expect_sound(const CornerPath& path, const KinematicsConfig& k, const CornerPathConfig& c,
                  const std::vector<Eigen::Vector3d>& points) {
  for (const CornerPath::Piece& p : path.pieces()) {
    EXPECT_LE(p.acc.norm(), k.a_max + 1e-9);
    EXPECT_LE(p.v0.norm(), k.v_max + 1e-9);
    const double tau = p.duration;
    const Eigen::Vector3d end = p.p0 + p.v0 * tau + 0.5 * p.acc * tau * tau;
    const CornerPath::Sample next = path.at(p.t0 + p.duration + 1e-12);
    EXPECT_NEAR((end - next.position).norm(), 0.0, 1e-6) << "jump at t " << p.t0 + p.duration;
    EXPECT_NEAR((p.v0 + p.acc * tau - next.velocity).norm(), 0.0, 1e-6);
  }
  EXPECT_NEAR((path.at(0.0).position - points.front()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(path.at(0.0).velocity.norm(), 0.0, 1e-12);
  EXPECT_NEAR((path.at(path.duration()).position - points.back()).norm(), 0.0, 1e-9);
  for (double t = 0.0; t <= path.duration(); t += 0.01) {
    const CornerPath::Sample s = path.at(t);
    ASSERT_LE(s.velocity.norm(), k.v_max + 1e-9) << "t " << t;
    ASSERT_LE(distance_to_polyline(s.position, points), c.corner_deviation_max_m + 1e-9)
        << "t " << t;
  }
}

TEST(CornerPath, CollinearWaypointsAreOneTrapezoid) {
  const KinematicsConfig k;
  const CornerPathConfig c;
  const CornerPath path(k, c, {{0, 0, 1}, 0.0}, {{{2, 0, 1}, 0.0}, {{5, 0, 1}, 0.0}}, 0.5);
  ASSERT_EQ(path.corner_speeds().size(), 1u);
  EXPECT_DOUBLE_EQ(path.corner_speeds()[0], k.v_max);
  // T = L / v + v / a for L >= v^2 / a.
  EXPECT_NEAR(path.duration(), 5.0 / k.v_max + k.v_max / k.a_max, 1e-9);
  expect_sound(path, k, c, {{0, 0, 1}, {5, 0, 1}});
}

TEST(CornerPath, RightAngleCornerAtTheSpeedItsCutAllows) {
  const KinematicsConfig k;
  CornerPathConfig c;
  c.look_half_angle_rad = std::numbers::pi;  // no corner is blind
  // No flight cone: the camera faces each leg.
  const CornerPath path(k, c, {{0, 0, 1}, 0.0}, {{{5, 0, 1}, 0.0}, {{5, 5, 1}, 0.0}}, 0.0);
  // A 90 deg corner with w = 1.57 rad/s: the yaw needs t_b = (pi/2) / w, so
  // the cut dv t_b / 8 = d gives dv = 8 d w / (pi / 2) and v = dv / (2 sin 45 deg).
  const double tb = (std::numbers::pi / 2) / k.yaw_rate_max;
  const double dv = 8.0 * c.corner_deviation_max_m / tb;
  ASSERT_LT(dv / k.a_max, tb);  // the yaw, not a_max, sets the blend's duration
  const double v = dv / (2.0 * std::sin(std::numbers::pi / 4));
  ASSERT_EQ(path.corner_speeds().size(), 1u);
  EXPECT_NEAR(path.corner_speeds()[0], v, 1e-12);
  const double half = 0.5 * v * tb;
  const double expect = 2.0 * leg_time(5.0 - half, 0.0, v, k.v_max, k.a_max) + tb;
  EXPECT_NEAR(path.duration(), expect, 1e-9);
  // Faster than stopping at the corner: 2 (5 + 1) s plus the quarter turn.
  EXPECT_LT(path.duration(), 2.0 * (5.0 + 1.0) + tb - 0.5);
  // The cut: at the blend's middle, dv t_b / 8 from the corner.
  const double t_mid = leg_time(5.0 - half, 0.0, v, k.v_max, k.a_max) + 0.5 * tb;
  EXPECT_NEAR((path.at(t_mid).position - Eigen::Vector3d(5, 0, 1)).norm(), c.corner_deviation_max_m,
              1e-9);
  expect_sound(path, k, c, {{0, 0, 1}, {5, 0, 1}, {5, 5, 1}});
}

TEST(CornerPath, ReversingCornerIsSlowedToTheYawTurn) {
  const KinematicsConfig k;
  const CornerPathConfig c;
  const CornerPath path(k, c, {{0, 0, 1}, 0.0}, {{{3, 0, 1}, 0.0}, {{1, 0, 1}, 0.0}}, 0.0);
  ASSERT_EQ(path.corner_speeds().size(), 1u);
  // Turning back at speed v changes the velocity by 2 v over the yaw's
  // t_b = pi / w and cuts 2 v t_b / 8 = d: v = 4 d w / pi.
  EXPECT_NEAR(path.corner_speeds()[0],
              4.0 * c.corner_deviation_max_m * k.yaw_rate_max / std::numbers::pi, 1e-12);
  expect_sound(path, k, c, {{0, 0, 1}, {3, 0, 1}, {1, 0, 1}});
}

TEST(CornerPath, ShortLegsSlowTheirCornersUntilTheyFit) {
  const KinematicsConfig k;
  const CornerPathConfig c;
  std::vector<Waypoint> zigzag;
  std::vector<Eigen::Vector3d> points{{0, 0, 1}};
  for (int i = 1; i <= 12; ++i) {
    zigzag.push_back({{0.08 * i, (i % 2) * 0.06, 1.0}, 0.0});
    points.push_back(zigzag.back().position);
  }
  const CornerPath path(k, c, {points.front(), 0.0}, zigzag, 0.5);
  expect_sound(path, k, c, points);
  for (double v : path.corner_speeds()) EXPECT_LT(v, 0.3);
}

TEST(CornerPath, RandomPolylinesKeepTheLimitsAndTheCut) {
  const KinematicsConfig k;
  for (double d : {0.05, 0.1, 0.3}) {
    CornerPathConfig c;
    c.corner_deviation_max_m = d;
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-4.0, 4.0);
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<Waypoint> w;
      std::vector<Eigen::Vector3d> points{Eigen::Vector3d::Zero()};
      for (int i = 0; i < 6; ++i) {
        w.push_back({{u(rng), u(rng), 0.1 * u(rng)}, u(rng)});
        points.push_back(w.back().position);
      }
      const CornerPath path(k, c, {points.front(), 0.0}, w, 0.5);
      SCOPED_TRACE("cut " + std::to_string(d) + ", trial " + std::to_string(trial));
      expect_sound(path, k, c, points);
    }
  }
}

TEST(CornerPath, BlindCornersAreSlowedToStopWithinCentimetres) {
  const KinematicsConfig k;
  CornerPathConfig c;
  c.corner_deviation_max_m = 0.3;  // the cut alone would allow ~0.9 m/s at 45 deg
  // Waypoint yaws face the next leg: the camera turns by at most the cone
  // before each corner. 45 deg is within its look half angle of 30 deg plus
  // the 30 deg cone; 90 deg is not.
  const double q = std::numbers::pi / 4;
  const CornerPath seen(k, c, {{0, 0, 1}, 0.0}, {{{4, 0, 1}, q}, {{8, 4, 1}, q}}, 0.52);
  const CornerPath blind(k, c, {{0, 0, 1}, 0.0}, {{{4, 0, 1}, 2 * q}, {{4, 4, 1}, 2 * q}}, 0.52);
  ASSERT_EQ(seen.corner_speeds().size(), 1u);
  ASSERT_EQ(blind.corner_speeds().size(), 1u);
  EXPECT_GT(seen.corner_speeds()[0], 0.6);
  EXPECT_DOUBLE_EQ(blind.corner_speeds()[0], c.blind_corner_speed_mps);
}

TEST(CornerPath, StartsMovingAlongItsFirstLeg) {
  const KinematicsConfig k;
  const CornerPathConfig c;
  // 0.8 m/s needs 0.32 m to stop: a 0.3 m first leg is too short.
  EXPECT_FALSE(CornerPath(k, c, {{0, 0, 1}, 0.0}, {{{0.3, 0, 1}, 0.0}}, 0.5, 0.8).feasible());
  const CornerPath path(k, c, {{0, 0, 1}, 0.0}, {{{2, 0, 1}, 0.0}, {{2, 2, 1}, 0.0}}, 0.5, 0.8);
  ASSERT_TRUE(path.feasible());
  EXPECT_NEAR((path.at(0.0).velocity - Eigen::Vector3d(0.8, 0, 0)).norm(), 0.0, 1e-12);
  // Straight on at 0.8 m/s: up to 1 m/s, cruise, down to the corner.
  const std::vector<Eigen::Vector3d> points{{0, 0, 1}, {2, 0, 1}, {2, 2, 1}};
  for (const CornerPath::Piece& p : path.pieces()) EXPECT_LE(p.acc.norm(), k.a_max + 1e-9);
  for (double t = 0.0; t <= path.duration(); t += 0.01) {
    ASSERT_LE(path.at(t).velocity.norm(), k.v_max + 1e-9);
    ASSERT_LE(distance_to_polyline(path.at(t).position, points), c.corner_deviation_max_m + 1e-9);
  }
  EXPECT_NEAR((path.at(path.duration()).position - points.back()).norm(), 0.0, 1e-9);
}

TEST(WaypointFollower, ExtendsAPathInFlightWithoutStopping) {
  KinematicsConfig k;
  WaypointFollower f(k, {{0, 0, 1}, 0.0});
  f.fly_through({{{6, 0, 1}, 0.0}}, {}, 0.5);
  // Fly until 1.5 m are left, then extend through (6, 0) to (6, 4).
  while (!f.last_leg_remaining_m() || *f.last_leg_remaining_m() > 1.5) f.step();
  ASSERT_TRUE(f.extend({{{6, 4, 1}, std::numbers::pi / 2}}, {}, 0.5));
  double slowest = 1e9;
  int ticks = 0;
  while (!f.idle() && ++ticks < 1000) {
    const MavState& s = f.step();
    if ((s.T_W_B.translation - Eigen::Vector3d(6, 0, 1)).norm() < 0.3)
      slowest = std::min(slowest, s.velocity.norm());
  }
  EXPECT_GT(slowest, 0.1);  // it did not stop at the old end
  EXPECT_NEAR((f.state().T_W_B.translation - Eigen::Vector3d(6, 4, 1)).norm(), 0.0, 1e-9);
  // Not on a straight part of the last leg (at rest): nothing to extend.
  EXPECT_FALSE(f.extend({{{0, 4, 1}, 0.0}}, {}, 0.5));
}

TEST(WaypointFollower, APathMovesWithTheTransformGiven) {
  KinematicsConfig k;
  WaypointFollower f(k, {{0, 0, 1}, 0.0});
  f.fly_through({{{3, 0, 1}, 0.0}}, {}, 0.5);
  for (int i = 0; i < 10; ++i) f.step();
  const Eigen::Vector3d before = f.state().T_W_B.translation;
  geometry::SE3 shift;
  shift.translation = Eigen::Vector3d(0.0, 0.2, 0.0);
  f.move_path(shift);
  f.step();
  EXPECT_NEAR(f.state().T_W_B.translation.y() - before.y(), 0.2, 1e-12);
  while (!f.idle()) f.step();
  EXPECT_NEAR((f.state().T_W_B.translation - Eigen::Vector3d(3, 0.2, 1)).norm(), 0.0, 1e-12);
}

TEST(WaypointFollower, FliesThroughCornersWithinTheYawRate) {
  KinematicsConfig k;
  CornerPathConfig c;
  c.look_half_angle_rad = std::numbers::pi;  // no corner is blind
  WaypointFollower f(k, {{0, 0, 1}, 0.0});
  const std::vector<Waypoint> path{{{4, 0, 1}, 0.0}, {{4, 3, 1}, 0.0}, {{1, 3, 1}, 2.0}};
  f.fly_through(path, c, 0.5);
  const CornerPath expect(k, c, {{0, 0, 1}, 0.0}, path, 0.5);
  int ticks = 0;
  double min_corner_speed = 1e9;
  while (!f.idle()) {
    const MavState& s = f.step();
    ++ticks;
    ASSERT_LT(ticks, 1000);
    EXPECT_LE(std::abs(s.yaw_rate), k.yaw_rate_max + 1e-9);
    if ((s.T_W_B.translation - Eigen::Vector3d(4, 0, 1)).norm() < 0.2)
      min_corner_speed = std::min(min_corner_speed, s.velocity.norm());
  }
  // It does not stop at the corner, ends at rest at the last waypoint facing
  // its yaw as far as the cone allows: heading pi plus clamp(2 - pi, -0.5, 0.5).
  EXPECT_GT(min_corner_speed, 0.3);
  EXPECT_NEAR(ticks * k.dt, expect.duration(), k.dt + 1e-9);
  EXPECT_NEAR((f.state().T_W_B.translation - Eigen::Vector3d(1, 3, 1)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(f.state().yaw, std::numbers::pi - 0.5, 1e-12);
  EXPECT_TRUE(f.state().velocity.isZero());
  // Waypoints queued afterwards start from where the path ended.
  f.push({{1, 3, 1}, std::numbers::pi});
  while (!f.idle()) f.step();
  EXPECT_NEAR(f.state().yaw, std::numbers::pi, 1e-12);
}

}  // namespace
}  // namespace fpx::explorer
