// SE3 / Sim3 algebra and rotation_angle, checked against Eigen's matrix algebra
// and closed-form angles.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "fpx/geometry/se3.hpp"
#include "fpx/geometry/sim3.hpp"

namespace fpx::geometry {
namespace {

Eigen::Quaterniond random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  return Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized();
}

Eigen::Vector3d random_vector(std::mt19937_64& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return {u(rng), u(rng), u(rng)};
}

TEST(SE3, ComposeInverseAndActMatchHomogeneousMatrices) {
  std::mt19937_64 rng(7);
  for (int k = 0; k < 50; ++k) {
    const SE3 a(random_rotation(rng), random_vector(rng, 5.0));
    const SE3 b(random_rotation(rng), random_vector(rng, 5.0));
    const Eigen::Vector3d p = random_vector(rng, 3.0);
    EXPECT_TRUE((a * b).matrix().isApprox(a.matrix() * b.matrix(), 1e-12));
    EXPECT_TRUE(a.inverse().matrix().isApprox(a.matrix().inverse(), 1e-12));
    EXPECT_TRUE((a * a.inverse()).matrix().isApprox(Eigen::Matrix4d::Identity(), 1e-12));
    const Eigen::Vector4d ph = a.matrix() * p.homogeneous();
    EXPECT_TRUE((a * p).isApprox(ph.head<3>(), 1e-12));
    const SE3 back = SE3::from_matrix(a.matrix());
    EXPECT_TRUE(back.matrix().isApprox(a.matrix(), 1e-12));
  }
}

TEST(SE3, FromMatrixProjectsOntoRotations) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() =
      Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  m(0, 0) += 1e-6;  // as printed with few digits in a text file
  const Eigen::Matrix3d r = SE3::from_matrix(m).rotation_matrix();
  EXPECT_NEAR((r.transpose() * r - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-14);
  EXPECT_NEAR(r.determinant(), 1.0, 1e-14);
  EXPECT_NEAR((r - m.topLeftCorner<3, 3>()).norm(), 0.0, 2e-6);
}

TEST(RotationAngle, ExactAcrossTheWholeRange) {
  const Eigen::Vector3d axis = Eigen::Vector3d(0.2, -0.5, 0.8).normalized();
  for (double theta : {0.0, 1e-12, 1e-9, 1e-6, 0.1, 1.0, 2.0, 3.0, std::numbers::pi - 1e-6,
                       std::numbers::pi - 1e-9, std::numbers::pi}) {
    const Eigen::AngleAxisd aa(theta, axis);
    const Eigen::Matrix3d r = aa.toRotationMatrix();
    // Absolute accuracy near 0 must also be relative (acos would give ~1e-8 here).
    EXPECT_NEAR(rotation_angle(r), theta, 1e-15 + 1e-12 * theta) << theta;
    EXPECT_NEAR(rotation_angle(Eigen::Quaterniond(aa)), theta, 1e-15 + 1e-12 * theta) << theta;
  }
  // q and -q are the same rotation.
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.4, axis));
  EXPECT_NEAR(rotation_angle(Eigen::Quaterniond(-q.coeffs())), 0.4, 1e-15);
}

TEST(Sim3, ComposeInverseAndActMatchHomogeneousMatrices) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> scale(0.2, 5.0);
  for (int k = 0; k < 50; ++k) {
    const Sim3 a(scale(rng), random_rotation(rng), random_vector(rng, 5.0));
    const Sim3 b(scale(rng), random_rotation(rng), random_vector(rng, 5.0));
    const Eigen::Vector3d p = random_vector(rng, 3.0);
    EXPECT_TRUE((a * b).matrix().isApprox(a.matrix() * b.matrix(), 1e-12));
    EXPECT_TRUE(a.inverse().matrix().isApprox(a.matrix().inverse(), 1e-12));
    const Eigen::Vector4d ph = a.matrix() * p.homogeneous();
    EXPECT_TRUE((a * p).isApprox(ph.head<3>(), 1e-12));
    // A transformed pose keeps the rotation R R_p and moves the position by s R t + t.
    const SE3 pose(random_rotation(rng), random_vector(rng, 2.0));
    const SE3 moved = a * pose;
    EXPECT_TRUE(
        moved.rotation_matrix().isApprox(a.rotation_matrix() * pose.rotation_matrix(), 1e-12));
    EXPECT_TRUE(moved.translation.isApprox(a * pose.translation, 1e-12));
  }
}

}  // namespace
}  // namespace fpx::geometry
