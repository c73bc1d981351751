#include "fpx/explorer/sim/odometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numbers>

#include "box_world.hpp"
#include "fpx/explorer/sim/kinematics.hpp"
#include "fpx/explorer/sim/pose_graph.hpp"

namespace fpx::explorer {
namespace {

using geometry::TextureClass;
constexpr double kPi = std::numbers::pi;

struct World {
  geometry::TriangleMesh mesh;
  std::vector<test::Box> solids;
};

// 12 x 12 x 3 m room around a solid 6 x 6 m pillar: a 3 m wide square
// corridor loop of 36 m along its centre line. Textured walls.
World loop_world() {
  World w;
  test::add_box_faces(w.mesh, {{0, 0, 0}, {12, 12, 3}}, true, TextureClass::kTextured,
                      TextureClass::kSparse);
  const test::Box pillar{{3, 3, 0}, {9, 9, 3}};
  test::add_box_faces(w.mesh, pillar, false, TextureClass::kTextured, TextureClass::kUntextured);
  w.solids = {pillar};
  return w;
}

World corridor_world(TextureClass t) {
  World w;
  test::add_box_faces(w.mesh, {{0, 0, 0}, {30, 3, 3}}, true, t, t);
  return w;
}

struct Flight {
  std::vector<geometry::SE3> truth, est;
  std::vector<double> distance;  // travelled [m]
  std::vector<Keyframe> keyframes;
  std::vector<OdometryEvent> events;
  double error(std::size_t k) const { return (est[k].translation - truth[k].translation).norm(); }
};

Flight fly(const World& world, const std::vector<Waypoint>& path, std::uint64_t seed,
           const OdometryConfig& cfg) {
  std::mt19937_64 lm_rng(seed * 7 + 1);
  const LandmarkGrid grid(sample_landmarks(world.mesh, {}, lm_rng));
  const test::BoxLineOfSight los(world.solids);
  WaypointFollower follower({}, path.front());
  for (std::size_t i = 1; i < path.size(); ++i) follower.push(path[i]);
  OdometrySimulator odo(cfg, grid, los, OdometryRngs::from_seed(seed), follower.state().T_W_B);
  Flight f;
  f.truth.push_back(follower.state().T_W_B);
  f.est.push_back(odo.estimate());
  f.distance.push_back(0.0);
  while (!follower.idle()) {
    const MavState& s = follower.step();
    const OdometryStep r = odo.step(s.tick, s.T_W_B);
    f.distance.push_back(f.distance.back() +
                         (s.T_W_B.translation - f.truth.back().translation).norm());
    f.truth.push_back(s.T_W_B);
    f.est.push_back(r.T_W_B_est);
  }
  f.keyframes = odo.keyframes();
  f.events = odo.events();
  return f;
}

// Around the pillar, facing forward: 1 lap plus the first corridor again.
std::vector<Waypoint> loop_path() {
  const Eigen::Vector3d c[4] = {
      {1.5, 1.5, 1.5}, {10.5, 1.5, 1.5}, {10.5, 10.5, 1.5}, {1.5, 10.5, 1.5}};
  const double yaw[4] = {0.0, kPi / 2, kPi, -kPi / 2};
  std::vector<Waypoint> p = {{c[0], 0.0}};
  for (int leg = 0; leg < 6; ++leg) {
    const int from = leg % 4, to = (leg + 1) % 4;
    p.push_back({c[to], yaw[from]});
    p.push_back({c[to], yaw[to]});
  }
  return p;
}

std::size_t index_at_distance(const Flight& f, double d) {
  std::size_t k = 0;
  while (k + 1 < f.distance.size() && f.distance[k] < d) ++k;
  return k;
}

TEST(Odometry, DriftGrowsWithDistance) {
  const World w = loop_world();
  OdometryConfig cfg;
  cfg.enable_loop_closure = false;
  double e_near = 0, e_far = 0;
  const int seeds = 6;
  for (int s = 1; s <= seeds; ++s) {
    const Flight f = fly(w, loop_path(), std::uint64_t(s), cfg);
    EXPECT_TRUE(f.events.empty());  // neither closures nor divergence
    EXPECT_EQ(f.error(0), 0.0);
    e_near += f.error(index_at_distance(f, 5.0)) / seeds;
    e_far += f.error(index_at_distance(f, 50.0)) / seeds;
  }
  // Random-walk position drift alone would grow like sqrt(d) (x3.2 for 10x
  // the distance); yaw drift adds d^1.5. Require at least x3.
  if (std::getenv("FPX_DEBUG")) std::printf("error at 5 m %.3f m, at 50 m %.3f m\n", e_near, e_far);
  EXPECT_GT(e_far, 3.0 * e_near) << "near " << e_near << " far " << e_far;
  EXPECT_GT(e_far, 0.05);
}

TEST(Odometry, LoopClosureFiresAndShrinksTheError) {
  const World w = loop_world();
  OdometryConfig with, without;
  without.enable_loop_closure = false;
  double before = 0, after = 0, end_with = 0, end_without = 0, kf_with = 0, kf_without = 0;
  const int seeds = 4;
  for (int s = 1; s <= seeds; ++s) {
    const Flight f = fly(w, loop_path(), std::uint64_t(s), with);
    const Flight g = fly(w, loop_path(), std::uint64_t(s), without);
    ASSERT_FALSE(f.events.empty()) << "seed " << s;
    const OdometryEvent& e = f.events.front();
    ASSERT_EQ(e.kind, OdometryEvent::Kind::kLoopClosure);
    // Closes the lap: the new keyframe is back at the start (turning into corridor 1),
    // the matched one in the first pass (t < 12 s).
    EXPECT_GT(f.distance[std::size_t(e.tick)], 35.0);
    EXPECT_LT(f.keyframes[e.matched_keyframe].time, 12.0);
    EXPECT_GE(e.inliers, with.loop_closure.ransac.min_inliers);
    // Same seed, same raw odometry until the closure.
    EXPECT_EQ(f.error(std::size_t(e.tick) - 1), g.error(std::size_t(e.tick) - 1));
    before += f.error(std::size_t(e.tick) - 1) / seeds;
    after += f.error(std::size_t(e.tick)) / seeds;
    end_with += f.error(f.est.size() - 1) / seeds;
    end_without += g.error(g.est.size() - 1) / seeds;
    for (const Keyframe& kf : f.keyframes)
      kf_with += (kf.T_W_B.translation - kf.truth.T_W_B.translation).norm() / seeds;
    for (const Keyframe& kf : g.keyframes)
      kf_without += (kf.T_W_B.translation - kf.truth.T_W_B.translation).norm() / seeds;
  }
  // The pose graph moved the keyframes towards the truth on average (the
  // first lap's keyframes are fixed or barely move, so the gain is modest).
  EXPECT_LT(kf_with, kf_without) << "keyframe error with " << kf_with << " without " << kf_without;
  if (std::getenv("FPX_DEBUG"))
    std::printf("error before closure %.3f m, after %.3f m; final with %.3f m, without %.3f m\n",
                before, after, end_with, end_without);
  EXPECT_LT(after, 0.5 * before) << "before " << before << " after " << after;
  EXPECT_LT(end_with, 0.8 * end_without) << "with " << end_with << " without " << end_without;
}

TEST(Odometry, AFloorPlanFixPullsTheEstimateOntoThePlanPose) {
  // Pure VIO along the loop: drift grows to decimetres. A fix at the true
  // planar pose (what an exact floor-plan localization gives) moves the
  // current estimate and the newest keyframe onto it, within the fix's sigma.
  const World w = loop_world();
  std::mt19937_64 lm_rng(3);
  const LandmarkGrid grid(sample_landmarks(w.mesh, {}, lm_rng));
  const test::BoxLineOfSight los(w.solids);
  for (const bool enabled : {false, true}) {
    OdometryConfig cfg;
    cfg.enable_loop_closure = false;
    cfg.floorplan_fix.enabled = enabled;
    const std::vector<Waypoint> path = loop_path();
    WaypointFollower follower({}, path.front());
    for (std::size_t i = 1; i < 5; ++i) follower.push(path[i]);  // half a lap
    OdometrySimulator odo(cfg, grid, los, OdometryRngs::from_seed(5), follower.state().T_W_B);
    geometry::SE3 truth;
    while (!follower.idle()) {
      const MavState& st = follower.step();
      odo.step(st.tick, st.T_W_B);
      truth = st.T_W_B;
    }
    const double before = (odo.estimate().translation - truth.translation).head<2>().norm();
    ASSERT_GT(before, 0.05) << "no drift to correct";
    const Pose4 fix{truth.translation + Eigen::Vector3d(0, 0, 5.0),
                    yaw_of(truth.rotation_matrix())};
    const double z_before = odo.estimate().translation.z();
    EXPECT_EQ(odo.add_floorplan_fix(fix), enabled);
    const double after = (odo.estimate().translation - truth.translation).head<2>().norm();
    if (!enabled) {
      EXPECT_EQ(after, before);
      continue;
    }
    EXPECT_LT(after, 0.05) << "before " << before;
    EXPECT_NEAR(odo.estimate().translation.z(), z_before, 0.05);  // the plan has no height
    EXPECT_NEAR(std::remainder(yaw_of(odo.estimate().rotation_matrix()) - fix.yaw, 2 * kPi), 0.0,
                0.02);
    const Keyframe& k = odo.keyframes().back();
    EXPECT_LT((k.T_W_B.translation - k.truth.T_W_B.translation).head<2>().norm(), 0.06);
    EXPECT_EQ(odo.floorplan_fixes(), 1u);
    EXPECT_FALSE(odo.add_floorplan_fix(fix));  // one fix per min_keyframes_between keyframes
  }
}

TEST(Odometry, TexturelessCorridorDiverges) {
  const std::vector<Waypoint> path = {{{1, 1.5, 1.5}, 0.0}, {{29, 1.5, 1.5}, 0.0}};
  const OdometryConfig cfg;
  const Flight f = fly(corridor_world(TextureClass::kUntextured), path, 3, cfg);
  ASSERT_EQ(f.events.size(), 1u);
  EXPECT_EQ(f.events[0].kind, OdometryEvent::Kind::kDivergence);
  // n_tracked = 0 from the start: flagged once the low-landmark time exceeds T.
  EXPECT_NEAR(f.events[0].time, cfg.divergence.min_duration, 2 * cfg.dt + 1e-9);
  EXPECT_GT(f.error(f.est.size() - 1), 1.0);

  // The same corridor with texture neither diverges nor drifts far.
  const Flight g = fly(corridor_world(TextureClass::kTextured), path, 3, cfg);
  EXPECT_TRUE(g.events.empty());
  EXPECT_LT(g.error(g.est.size() - 1), 0.5);
  EXPECT_LT(g.error(g.est.size() - 1), f.error(f.est.size() - 1));
}

bool bitwise_equal(const geometry::SE3& a, const geometry::SE3& b) {
  return std::memcmp(a.translation.data(), b.translation.data(), 3 * sizeof(double)) == 0 &&
         std::memcmp(a.rotation.coeffs().data(), b.rotation.coeffs().data(), 4 * sizeof(double)) ==
             0;
}

TEST(Odometry, SameSeedGivesBitwiseIdenticalEstimates) {
  const World w = loop_world();
  const OdometryConfig cfg;
  const Flight a = fly(w, loop_path(), 9, cfg), b = fly(w, loop_path(), 9, cfg);
  ASSERT_EQ(a.est.size(), b.est.size());
  for (std::size_t k = 0; k < a.est.size(); ++k)
    ASSERT_TRUE(bitwise_equal(a.est[k], b.est[k])) << k;
  ASSERT_EQ(a.keyframes.size(), b.keyframes.size());
  for (std::size_t k = 0; k < a.keyframes.size(); ++k) {
    ASSERT_TRUE(bitwise_equal(a.keyframes[k].T_W_B, b.keyframes[k].T_W_B));
    ASSERT_EQ(a.keyframes[k].measurements.size(), b.keyframes[k].measurements.size());
    for (std::size_t m = 0; m < a.keyframes[k].measurements.size(); ++m)
      ASSERT_EQ(a.keyframes[k].measurements[m].p_B, b.keyframes[k].measurements[m].p_B);
  }
  ASSERT_EQ(a.events.size(), b.events.size());
  const Flight c = fly(w, loop_path(), 10, cfg);
  EXPECT_FALSE(bitwise_equal(a.est.back(), c.est.back()));
}

TEST(Odometry, RollAndPitchStayExactKeyframesFollowMotion) {
  // A tilted body flown straight: the estimate keeps the true gravity direction.
  const World w = corridor_world(TextureClass::kTextured);
  std::mt19937_64 lm_rng(1);
  const LandmarkGrid grid(sample_landmarks(w.mesh, {}, lm_rng));
  const test::BoxLineOfSight los({});
  const OdometryConfig cfg;
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(-0.15, Eigen::Vector3d::UnitX()));
  geometry::SE3 pose(q, Eigen::Vector3d(1, 1.5, 1.5));
  OdometrySimulator odo(cfg, grid, los, OdometryRngs::from_seed(4), pose);
  for (int k = 1; k <= 400; ++k) {
    pose.translation.x() += 0.05;
    const OdometryStep r = odo.step(k, pose);
    const Eigen::Vector3d g_est =
        r.T_W_B_est.rotation_matrix().transpose() * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d g_true = pose.rotation_matrix().transpose() * Eigen::Vector3d::UnitZ();
    ASSERT_NEAR((g_est - g_true).norm(), 0.0, 1e-9) << k;
  }
  // 20 m at 0.5 m spacing: about 40 keyframes after keyframe 0.
  EXPECT_NEAR(double(odo.keyframes().size()), 41.0, 3.0);
  EXPECT_FALSE(odo.keyframes().back().measurements.empty());
}

}  // namespace
}  // namespace fpx::explorer
