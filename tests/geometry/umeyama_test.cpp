// Umeyama and position+yaw alignment: exact recovery from noiseless points,
// Eigen::umeyama as an independent oracle on noisy points, degenerate input.

#include "fpx/geometry/umeyama.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <numbers>
#include <random>

namespace fpx::geometry {
namespace {

Eigen::Quaterniond random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  return Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized();
}

Eigen::Matrix3Xd random_points(std::mt19937_64& rng, int n) {
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  Eigen::Matrix3Xd p(3, n);
  for (int i = 0; i < n; ++i) p.col(i) = Eigen::Vector3d(u(rng), u(rng), u(rng));
  return p;
}

Eigen::Matrix3Xd apply(const Sim3& t, const Eigen::Matrix3Xd& x) {
  Eigen::Matrix3Xd y(3, x.cols());
  for (Eigen::Index i = 0; i < x.cols(); ++i) y.col(i) = t * Eigen::Vector3d(x.col(i));
  return y;
}

TEST(Umeyama, RecoversKnownSim3AndSE3FromNoiselessPoints) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> scale(0.1, 10.0);
  for (int k = 0; k < 20; ++k) {
    const Eigen::Matrix3Xd x = random_points(rng, 3 + k);
    const Sim3 truth(scale(rng), random_rotation(rng), Eigen::Vector3d(1.0, -2.0, 0.5) * k);
    const Sim3 sim = umeyama_alignment(x, apply(truth, x), true);
    EXPECT_NEAR(sim.scale, truth.scale, 1e-10 * truth.scale);
    EXPECT_TRUE(sim.matrix().isApprox(truth.matrix(), 1e-10));

    const Sim3 rigid(1.0, truth.rotation, truth.translation);
    const Sim3 se3 = umeyama_alignment(x, apply(rigid, x), false);
    EXPECT_EQ(se3.scale, 1.0);
    EXPECT_TRUE(se3.matrix().isApprox(rigid.matrix(), 1e-10));
  }
}

TEST(Umeyama, PlanarPointsStillGiveAProperRotation) {
  // Coplanar points (rank 2): the reflection fix must pick det(R) = +1.
  std::mt19937_64 rng(3);
  Eigen::Matrix3Xd x = random_points(rng, 10);
  x.row(2).setZero();
  const Sim3 truth(2.0, random_rotation(rng), Eigen::Vector3d(0.3, 0.2, 0.1));
  const Sim3 sim = umeyama_alignment(x, apply(truth, x), true);
  EXPECT_NEAR(sim.rotation_matrix().determinant(), 1.0, 1e-12);
  EXPECT_TRUE(sim.matrix().isApprox(truth.matrix(), 1e-10));
}

TEST(Umeyama, AgreesWithEigenUmeyamaOnNoisyPoints) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0.0, 0.05);
  for (int k = 0; k < 20; ++k) {
    const Eigen::Matrix3Xd x = random_points(rng, 30);
    const Sim3 truth(1.5, random_rotation(rng), Eigen::Vector3d(4.0, 0.0, -1.0));
    Eigen::Matrix3Xd y = apply(truth, x);
    for (Eigen::Index i = 0; i < y.size(); ++i) y.data()[i] += noise(rng);
    for (bool with_scale : {true, false}) {
      const Eigen::Matrix4d oracle = Eigen::umeyama(x, y, with_scale);
      EXPECT_TRUE(umeyama_alignment(x, y, with_scale).matrix().isApprox(oracle, 1e-10))
          << "with_scale " << with_scale;
    }
  }
}

TEST(Umeyama, ReflectedDataStillGivesARotation) {
  // Mirror images: the unconstrained optimum is a reflection; Umeyama's fix
  // returns the best proper rotation instead, as Eigen::umeyama does.
  std::mt19937_64 rng(9);
  const Eigen::Matrix3Xd x = random_points(rng, 12);
  Eigen::Matrix3Xd y = x;
  y.row(0) *= -1.0;
  const Sim3 sim = umeyama_alignment(x, y, false);
  EXPECT_NEAR(sim.rotation_matrix().determinant(), 1.0, 1e-12);
  EXPECT_TRUE(sim.matrix().isApprox(Eigen::umeyama(x, y, false), 1e-10));
}

TEST(Umeyama, DegenerateInputIsRejected) {
  std::mt19937_64 rng(1);
  const Eigen::Matrix3Xd two = random_points(rng, 2);
  EXPECT_THROW(umeyama_alignment(two, two, true), DegenerateAlignment);
  Eigen::Matrix3Xd line(3, 5);
  for (int i = 0; i < 5; ++i) line.col(i) = Eigen::Vector3d(1.0, 2.0, 3.0) * i;
  EXPECT_THROW(umeyama_alignment(line, line, false), DegenerateAlignment);
  const Eigen::Matrix3Xd same = Eigen::Matrix3Xd::Ones(3, 4);
  EXPECT_THROW(umeyama_alignment(same, same, true), DegenerateAlignment);
  const Eigen::Matrix3Xd three = random_points(rng, 3);
  EXPECT_THROW(umeyama_alignment(three, random_points(rng, 4), true), std::invalid_argument);
}

TEST(PositionYaw, RecoversKnownYawAndTranslation) {
  std::mt19937_64 rng(13);
  for (double yaw : {-3.0, -1.0, 0.0, 0.5, 2.5, 3.1}) {
    const Eigen::Matrix3Xd x = random_points(rng, 8);
    const Sim3 truth(1.0, Eigen::Matrix3d(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())),
                     Eigen::Vector3d(1.0, 2.0, -0.5));
    const Sim3 est = position_yaw_alignment(x, apply(truth, x));
    EXPECT_TRUE(est.matrix().isApprox(truth.matrix(), 1e-10)) << yaw;
  }
}

TEST(PositionYaw, IsTheBestYawOnNoisyPoints) {
  // Brute force over yaw: the closed form must not be beaten.
  std::mt19937_64 rng(17);
  std::normal_distribution<double> noise(0.0, 0.2);
  const Eigen::Matrix3Xd x = random_points(rng, 25);
  Eigen::Matrix3Xd y = apply(
      Sim3(1.0, Eigen::Matrix3d(Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.1, 0.1, 1).normalized())),
           Eigen::Vector3d(0.5, 0.0, 1.0)),
      x);
  for (Eigen::Index i = 0; i < y.size(); ++i) y.data()[i] += noise(rng);
  const auto cost = [&](const Sim3& t) { return (apply(t, x) - y).squaredNorm(); };
  const Sim3 best = position_yaw_alignment(x, y);
  const double best_cost = cost(best);
  for (int k = 0; k < 3600; ++k) {
    const Eigen::Matrix3d r(
        Eigen::AngleAxisd(k * 2.0 * std::numbers::pi / 3600.0, Eigen::Vector3d::UnitZ()));
    const Eigen::Vector3d t = y.rowwise().mean() - r * x.rowwise().mean();
    EXPECT_LE(best_cost, cost(Sim3(1.0, r, t)) + 1e-12);
  }
  // The rotation is about z only.
  EXPECT_NEAR((best.rotation_matrix() * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ()).norm(),
              0.0, 1e-15);
}

TEST(PositionYaw, DegenerateInputIsRejected) {
  Eigen::Matrix3Xd vertical(3, 4);
  for (int i = 0; i < 4; ++i) vertical.col(i) = Eigen::Vector3d(1.0, 2.0, i);
  EXPECT_THROW(position_yaw_alignment(vertical, vertical), DegenerateAlignment);
  EXPECT_THROW(position_yaw_alignment(Eigen::Matrix3Xd::Zero(3, 1), Eigen::Matrix3Xd::Zero(3, 1)),
               DegenerateAlignment);
}

}  // namespace
}  // namespace fpx::geometry
