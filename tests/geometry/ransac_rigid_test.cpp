#include "fpx/geometry/ransac_rigid.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

namespace fpx::geometry {
namespace {

TEST(RansacRigid, RecoversTransformDespiteOutliers) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, 0.03);
  std::uniform_real_distribution<double> u(-4.0, 4.0);
  const SE3 T(Eigen::Quaterniond(Eigen::AngleAxisd(0.8, Eigen::Vector3d(0.1, 0.2, 1).normalized())),
              Eigen::Vector3d(1.5, -0.7, 0.2));
  const int n = 60, outliers = 20;
  Eigen::Matrix3Xd pa(3, n), pb(3, n);
  for (int k = 0; k < n; ++k) {
    pb.col(k) = Eigen::Vector3d(u(rng), u(rng), u(rng));
    pa.col(k) =
        T * Eigen::Vector3d(pb.col(k)) + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    if (k < outliers) pa.col(k) += Eigen::Vector3d(u(rng), u(rng), u(rng));
  }
  RansacRigidConfig cfg;
  cfg.min_inlier_ratio = 0.5;
  std::mt19937_64 r2(3);
  const auto est = ransac_rigid(pa, pb, cfg, r2);
  ASSERT_TRUE(est.ok);
  EXPECT_GE(est.inliers, std::size_t(n - outliers));
  EXPECT_LE(est.inliers, std::size_t(n - outliers + 3));  // a few outliers may land near truth
  EXPECT_NEAR((est.T_a_b.translation - T.translation).norm(), 0.0, 0.05);
  EXPECT_NEAR(rotation_angle(est.T_a_b.rotation.inverse() * T.rotation), 0.0, 0.02);
  for (int k = outliers; k < n; ++k) EXPECT_TRUE(est.inlier_mask[std::size_t(k)]);
  // Mostly outliers: rejected by the inlier ratio.
  Eigen::Matrix3Xd qa = pa;
  for (int k = 0; k < n; ++k) qa.col(k) = Eigen::Vector3d(u(rng), u(rng), u(rng));
  EXPECT_FALSE(ransac_rigid(qa, pb, cfg, r2).ok);
}

}  // namespace
}  // namespace fpx::geometry
