#include "fpx/explorer/loop_closure.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

namespace fpx::explorer {
namespace {

TEST(RansacRelativePose, RecoversTransformDespiteOutliers) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, 0.03);
  std::uniform_real_distribution<double> u(-4.0, 4.0);
  const geometry::SE3 T(
      Eigen::Quaterniond(Eigen::AngleAxisd(0.8, Eigen::Vector3d(0.1, 0.2, 1).normalized())),
      Eigen::Vector3d(1.5, -0.7, 0.2));
  const int n = 60, outliers = 20;
  Eigen::Matrix3Xd pa(3, n), pb(3, n);
  for (int k = 0; k < n; ++k) {
    pb.col(k) = Eigen::Vector3d(u(rng), u(rng), u(rng));
    pa.col(k) =
        T * Eigen::Vector3d(pb.col(k)) + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    if (k < outliers) pa.col(k) += Eigen::Vector3d(u(rng), u(rng), u(rng));
  }
  LoopClosureConfig cfg;
  cfg.min_inlier_ratio = 0.5;
  std::mt19937_64 r2(3);
  const auto est = ransac_relative_pose(pa, pb, cfg, r2);
  ASSERT_TRUE(est.ok);
  EXPECT_GE(est.inliers, std::size_t(n - outliers));
  EXPECT_LE(est.inliers, std::size_t(n - outliers + 3));  // a few outliers may land near truth
  EXPECT_NEAR((est.T_a_b.translation - T.translation).norm(), 0.0, 0.05);
  EXPECT_NEAR(geometry::rotation_angle(est.T_a_b.rotation.inverse() * T.rotation), 0.0, 0.02);
  for (int k = outliers; k < n; ++k) EXPECT_TRUE(est.inlier_mask[std::size_t(k)]);
  // Mostly outliers: rejected by the inlier ratio.
  Eigen::Matrix3Xd qa = pa;
  for (int k = 0; k < n; ++k) qa.col(k) = Eigen::Vector3d(u(rng), u(rng), u(rng));
  EXPECT_FALSE(ransac_relative_pose(qa, pb, cfg, r2).ok);
}

Keyframe keyframe(std::uint32_t id, double time, std::vector<std::uint32_t> ids) {
  Keyframe kf;
  kf.id = id;
  kf.time = time;
  for (auto i : ids) kf.measurements.push_back({i, Eigen::Vector3d(i, 0, 0), 0.01});
  return kf;
}

TEST(LoopCandidateIndex, PicksMostSharedAmongOldEnoughKeyframes) {
  LoopClosureConfig cfg;
  cfg.min_keyframe_gap = 3;
  cfg.min_time_gap = 2.0;
  cfg.min_shared_landmarks = 3;
  std::vector<Keyframe> kfs = {keyframe(0, 0, {1, 2, 3, 4}), keyframe(1, 1, {1, 2, 3, 4, 5}),
                               keyframe(2, 2, {1, 2, 3, 4, 5, 6}),
                               keyframe(3, 3, {1, 2, 3, 4, 5, 6}),
                               keyframe(4, 4, {1, 2, 3, 4, 5, 6})};
  LoopCandidateIndex index;
  for (const auto& k : kfs) index.add(k);
  // Query 4: gap allows keyframes <= 1, time gap allows time <= 2 -> kf 1 (5 shared).
  EXPECT_EQ(index.best_candidate(kfs[4], kfs, cfg), std::optional<std::uint32_t>(1));
  cfg.min_shared_landmarks = 6;
  EXPECT_EQ(index.best_candidate(kfs[4], kfs, cfg), std::nullopt);
  Eigen::Matrix3Xd a, b;
  shared_measurements(kfs[0], kfs[4], a, b);
  EXPECT_EQ(a.cols(), 4);
  EXPECT_EQ(a, b);
}

}  // namespace
}  // namespace fpx::explorer
