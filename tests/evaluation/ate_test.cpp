// ATE on synthetic trajectories with known answers.

#include "fpx/evaluation/metrics/ate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "fpx/geometry/umeyama.hpp"

namespace fpx::evaluation {
namespace {

geometry::Trajectory helix(std::size_t n) {
  geometry::Trajectory t;
  for (std::size_t i = 0; i < n; ++i) {
    const double s = 0.1 * static_cast<double>(i);
    const Eigen::Quaterniond q(Eigen::AngleAxisd(s, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(0.3 * std::sin(s), Eigen::Vector3d::UnitX()));
    t.push_back(s, geometry::SE3(q, Eigen::Vector3d(std::cos(s), std::sin(s), 0.05 * s)));
  }
  return t;
}

TEST(Ate, Sim3AlignmentUndoesAKnownSimilarity) {
  const geometry::Trajectory gt = helix(100);
  const geometry::Sim3 s(
      0.5, Eigen::Quaterniond(Eigen::AngleAxisd(1.0, Eigen::Vector3d(1, 1, 0).normalized())),
      Eigen::Vector3d(3.0, -1.0, 2.0));
  const geometry::Trajectory est = transform(gt, s);

  const AteResult sim = compute_ate(gt, est, {.alignment = Alignment::sim3});
  EXPECT_NEAR(sim.alignment.scale, 2.0, 1e-12);
  EXPECT_NEAR(sim.translation.max, 0.0, 1e-12);
  EXPECT_NEAR(sim.rotation_deg.max, 0.0, 1e-6);
  EXPECT_TRUE(sim.alignment.matrix().isApprox(s.inverse().matrix(), 1e-12));

  // Without alignment each error is |p - s(p)|, and the angle is the 1 rad rotation.
  const AteResult raw = compute_ate(gt, est, {.alignment = Alignment::none});
  for (std::size_t i = 0; i < gt.size(); ++i)
    EXPECT_NEAR(raw.translation_errors[i],
                (gt.poses[i].translation - s * gt.poses[i].translation).norm(), 1e-12);
  EXPECT_NEAR(raw.rotation_deg.min, 180.0 / std::numbers::pi, 1e-9);
  EXPECT_NEAR(raw.rotation_deg.max, 180.0 / std::numbers::pi, 1e-9);
}

TEST(Ate, PosYawRecoversAYawOffsetButNotATilt) {
  const geometry::Trajectory gt = helix(80);
  const geometry::Sim3 yaw(1.0,
                           Eigen::Quaterniond(Eigen::AngleAxisd(0.8, Eigen::Vector3d::UnitZ())),
                           Eigen::Vector3d(1.0, 2.0, 3.0));
  EXPECT_NEAR(compute_ate(gt, transform(gt, yaw), {.alignment = Alignment::posyaw}).translation.max,
              0.0, 1e-12);
  const geometry::Sim3 tilt(1.0,
                            Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX())),
                            Eigen::Vector3d::Zero());
  const geometry::Trajectory tilted = transform(gt, tilt);
  const double posyaw = compute_ate(gt, tilted, {.alignment = Alignment::posyaw}).translation.rmse;
  const double se3 = compute_ate(gt, tilted, {.alignment = Alignment::se3}).translation.rmse;
  EXPECT_GT(posyaw, 1e-3);
  EXPECT_NEAR(se3, 0.0, 1e-12);
}

TEST(Ate, Se3AlignmentIsOptimalUnderNoise) {
  // The rmse after SE3 alignment cannot be improved by perturbing the alignment.
  std::mt19937_64 rng(21);
  std::normal_distribution<double> noise(0.0, 0.02);
  const geometry::Trajectory gt = helix(60);
  geometry::Trajectory est = gt;
  for (auto& p : est.poses) p.translation += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
  const AteResult r = compute_ate(gt, est, {.alignment = Alignment::se3});
  for (int k = 0; k < 6; ++k) {
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    d(k % 3) = k < 3 ? 1e-3 : -1e-3;
    const geometry::Sim3 nudged(1.0, r.alignment.rotation, r.alignment.translation + d);
    const AteResult worse = compute_ate(gt, transform(est, nudged), {.alignment = Alignment::none});
    EXPECT_GT(worse.translation.rmse, r.translation.rmse);
  }
}

TEST(Ate, BadInputIsRejected) {
  const geometry::Trajectory gt = helix(10);
  EXPECT_THROW(compute_ate(gt, helix(9)), std::invalid_argument);
  EXPECT_THROW(compute_ate(geometry::Trajectory{}, geometry::Trajectory{}), std::invalid_argument);
  EXPECT_THROW(compute_ate(helix(2), helix(2), {.alignment = Alignment::se3}),
               geometry::DegenerateAlignment);
  EXPECT_EQ(compute_ate(helix(2), helix(2), {.alignment = Alignment::none}).pairs, 2u);
  EXPECT_EQ(parse_alignment("posyaw"), Alignment::posyaw);
  EXPECT_THROW(parse_alignment("sim2"), std::invalid_argument);
}

}  // namespace
}  // namespace fpx::evaluation
