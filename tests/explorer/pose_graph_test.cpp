#include "fpx/explorer/sim/pose_graph.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace fpx::explorer {
namespace {

constexpr double kPi = std::numbers::pi;

PoseGraphEdge edge(std::uint32_t i, std::uint32_t j, Eigen::Vector3d t, double yaw, double st,
                   double sy) {
  PoseGraphEdge e;
  e.i = i;
  e.j = j;
  e.t_ij = t;
  e.yaw_ij = yaw;
  e.sigma_translation = Eigen::Vector3d::Constant(st);
  e.sigma_yaw = sy;
  return e;
}

double wrap(double a) { return std::remainder(a, 2 * kPi); }

// Converged to the optimum (the online defaults stop at 1e-6 relative decrease).
PoseGraphConfig tight() {
  PoseGraphConfig c;
  c.max_iterations = 100;
  c.function_tolerance = 1e-14;
  return c;
}

// Four poses turning in place by 90 deg each; the odometry over-reports each
// turn by 0.04 rad, the loop edge 3 -> 0 is exact. The cycle misclosure
// c = 3 * 0.04 = 0.12 rad is split over the edges in proportion to their
// variances: each odometry edge absorbs c * s_o^2 / (3 s_o^2 + s_l^2).
TEST(PoseGraph, YawLoopDistributesMisclosureByVariance) {
  for (const double s_loop : {0.1, 0.01}) {
    const double s_odo = 0.1, c = 0.12;
    std::vector<PoseGraphEdge> edges;
    for (std::uint32_t k = 0; k < 3; ++k)
      edges.push_back(edge(k, k + 1, Eigen::Vector3d::Zero(), kPi / 2 + 0.04, 1.0, s_odo));
    edges.push_back(edge(3, 0, Eigen::Vector3d::Zero(), kPi / 2, 1.0, s_loop));
    std::vector<Pose4> poses(4);
    for (int k = 0; k < 4; ++k) poses[std::size_t(k)].yaw = wrap(k * (kPi / 2 + 0.04));
    const auto res = optimize_pose_graph(poses, edges, tight());
    ASSERT_TRUE(res.usable);
    const double absorbed = c * s_odo * s_odo / (3 * s_odo * s_odo + s_loop * s_loop);
    for (int k = 0; k < 4; ++k) {
      const double expect = wrap(k * (kPi / 2 + 0.04 - absorbed));
      EXPECT_NEAR(wrap(poses[std::size_t(k)].yaw - expect), 0.0, 1e-7)
          << "s_loop " << s_loop << " node " << k;
      EXPECT_NEAR(poses[std::size_t(k)].position.norm(), 0.0, 1e-9);
    }
    EXPECT_LT(res.final_cost, res.initial_cost);
  }
}

// A square flown without turning (yaw 0, made stiff): translation-only, so
// linear. Equal weights: every edge's residual is -c/4 with c the sum of the
// measurements around the cycle, so p1 = m01 - c/4, p2 = p1 + m12 - c/4, ...
TEST(PoseGraph, TranslationLoopSplitsMisclosureEqually) {
  const Eigen::Vector3d m01(1.0, 0.05, 0.0), m12(0.02, 1.0, 0.01), m23(-1.0, 0.05, 0.0),
      m30(0.0, -1.0, 0.0);
  const Eigen::Vector3d c = m01 + m12 + m23 + m30;
  std::vector<PoseGraphEdge> edges = {edge(0, 1, m01, 0, 0.1, 1e-5), edge(1, 2, m12, 0, 0.1, 1e-5),
                                      edge(2, 3, m23, 0, 0.1, 1e-5), edge(3, 0, m30, 0, 0.1, 1e-5)};
  std::vector<Pose4> poses(4);
  poses[1].position = m01;
  poses[2].position = m01 + m12;
  poses[3].position = m01 + m12 + m23;
  ASSERT_TRUE(optimize_pose_graph(poses, edges, tight()).usable);
  const Eigen::Vector3d p1 = m01 - c / 4, p2 = p1 + m12 - c / 4, p3 = p2 + m23 - c / 4;
  EXPECT_NEAR((poses[0].position).norm(), 0.0, 1e-12);  // fixed gauge
  EXPECT_NEAR((poses[1].position - p1).norm(), 0.0, 1e-6);
  EXPECT_NEAR((poses[2].position - p2).norm(), 0.0, 1e-6);
  EXPECT_NEAR((poses[3].position - p3).norm(), 0.0, 1e-6);
  for (const Pose4& p : poses) EXPECT_NEAR(p.yaw, 0.0, 1e-6);
}

TEST(PoseGraph, RelativeEdgeIsConsistentAndApplyKeepsRollPitch) {
  const Pose4 a{{1, 2, 3}, 0.7}, b{{-1, 4, 2}, -2.9};
  const PoseGraphEdge e = relative_edge(0, 1, a, b);
  std::vector<Pose4> poses = {a, b};
  // A consistent graph is at its optimum: nothing moves.
  const auto res = optimize_pose_graph(poses, {e}, tight());
  EXPECT_NEAR(res.final_cost, 0.0, 1e-20);
  EXPECT_NEAR((poses[1].position - b.position).norm(), 0.0, 1e-12);
  EXPECT_NEAR(wrap(poses[1].yaw - b.yaw), 0.0, 1e-12);

  const Eigen::Matrix3d r = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  const geometry::SE3 pose(r, Eigen::Vector3d(1, 1, 1));
  EXPECT_NEAR(yaw_of(r), 0.3, 1e-12);
  const geometry::SE3 moved = apply_pose4(pose, {{5, 6, 7}, -1.0});
  const Eigen::Matrix3d expect = (Eigen::AngleAxisd(-1.0, Eigen::Vector3d::UnitZ()) *
                                  Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()) *
                                  Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitX()))
                                     .toRotationMatrix();
  EXPECT_NEAR((moved.rotation_matrix() - expect).norm(), 0.0, 1e-12);
  EXPECT_EQ(moved.translation, Eigen::Vector3d(5, 6, 7));
}

}  // namespace
}  // namespace fpx::explorer
