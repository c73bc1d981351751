// RPE on a synthetic trajectory with a known constant drift per frame.
//
// Ground truth moves 1 m along x per frame without rotating: G = (I, (1,0,0)).
// The estimate moves by G D per frame with D = (Rx(delta), (eps,0,0)). G and D
// commute (a translation along x and a rotation about x), so over k frames
// E = G^-k (G D)^k = D^k = (Rx(k delta), (k eps, 0, 0)): the translation error is
// exactly k eps and the rotation error k delta.

#include "fpx/evaluation/metrics/rpe.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace fpx::evaluation {
namespace {

constexpr double kEps = 0.01;     // [m] per frame
constexpr double kDrift = 0.002;  // [rad] per frame
constexpr double kDeg = 180.0 / std::numbers::pi;

struct Drifting {
  geometry::Trajectory gt, est;
};

Drifting drifting(std::size_t n) {
  const geometry::SE3 g(Eigen::Quaterniond::Identity(), Eigen::Vector3d(1.0, 0.0, 0.0));
  const geometry::SE3 d(Eigen::Quaterniond(Eigen::AngleAxisd(kDrift, Eigen::Vector3d::UnitX())),
                        Eigen::Vector3d(kEps, 0.0, 0.0));
  Drifting out;
  geometry::SE3 q, p;
  for (std::size_t i = 0; i < n; ++i) {
    out.gt.push_back(0.1 * static_cast<double>(i), q);
    out.est.push_back(0.1 * static_cast<double>(i), p);
    q = q * g;
    p = p * g * d;
  }
  return out;
}

TEST(Rpe, ConstantDriftInFrames) {
  const Drifting t = drifting(101);
  for (int k : {1, 3, 10}) {
    const RpeResult r = compute_rpe(t.gt, t.est, {.delta = static_cast<double>(k)});
    EXPECT_EQ(r.pairs, 100u / static_cast<std::size_t>(k));
    EXPECT_NEAR(r.translation.min, k * kEps, 1e-9);
    EXPECT_NEAR(r.translation.max, k * kEps, 1e-9);
    EXPECT_NEAR(r.translation.rmse, k * kEps, 1e-9);
    EXPECT_NEAR(r.translation.std, 0.0, 1e-9);
    EXPECT_NEAR(r.rotation_deg.min, k * kDrift * kDeg, 1e-7);
    EXPECT_NEAR(r.rotation_deg.max, k * kDrift * kDeg, 1e-7);
    EXPECT_EQ(r.ids.front(), std::make_pair(std::size_t{0}, static_cast<std::size_t>(k)));
  }
}

TEST(Rpe, ConstantDriftInMetres) {
  // The estimate travels 1.01 m per frame; with delta 3.5 m the path reaches it
  // every 4 frames, first at index 4 (evo starts counting at pose 0 and takes
  // the index where the path first reaches delta): pairs (4,8), (8,12), ...
  const Drifting t = drifting(101);
  const RpeResult r = compute_rpe(t.gt, t.est, {.delta = 3.5, .unit = DeltaUnit::metres});
  ASSERT_FALSE(r.ids.empty());
  EXPECT_EQ(r.ids.front(), std::make_pair(std::size_t{4}, std::size_t{8}));
  EXPECT_EQ(r.pairs, 24u);  // ids 4, 8, ..., 100
  EXPECT_NEAR(r.translation.rmse, 4 * kEps, 1e-9);
  EXPECT_NEAR(r.rotation_deg.rmse, 4 * kDrift * kDeg, 1e-7);
}

TEST(Rpe, RigidAlignmentDoesNotChangeItScaleDoes) {
  // A curved ground truth (1 m steps turning 0.1 rad about z; a straight line
  // would leave the alignment undetermined) and an estimate drifting per step.
  const geometry::SE3 g(Eigen::Quaterniond(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ())),
                        Eigen::Vector3d(1.0, 0.0, 0.0));
  const geometry::SE3 d(Eigen::Quaterniond(Eigen::AngleAxisd(0.01, Eigen::Vector3d::UnitY())),
                        Eigen::Vector3d(0.0, 0.02, 0.0));
  geometry::Trajectory gt, est;
  geometry::SE3 q, p;
  for (int i = 0; i < 50; ++i) {
    gt.push_back(i, q);
    est.push_back(i, p);
    q = q * g;
    p = p * g * d;
  }
  const RpeResult none = compute_rpe(gt, est, {.delta = 2});
  const RpeResult se3 = compute_rpe(gt, est, {.delta = 2, .alignment = Alignment::se3});
  EXPECT_GT(none.translation.rmse, 0.01);
  EXPECT_NEAR(se3.translation.rmse, none.translation.rmse, 1e-12);
  EXPECT_NEAR(se3.rotation_deg.rmse, none.rotation_deg.rmse, 1e-9);
  // A pure scale error, est = 2 gt: each 1 m step is off by 1 m without
  // alignment and not at all once sim3 rescales it.
  geometry::Trajectory scaled = gt;
  for (auto& pose : scaled.poses) pose.translation *= 2.0;
  EXPECT_NEAR(compute_rpe(gt, scaled, {.delta = 1}).translation.max, 1.0, 1e-12);
  EXPECT_NEAR(compute_rpe(gt, scaled, {.delta = 1}).translation.min, 1.0, 1e-12);
  const RpeResult sim = compute_rpe(gt, scaled, {.delta = 1, .alignment = Alignment::sim3});
  EXPECT_NEAR(sim.alignment.scale, 0.5, 1e-12);
  EXPECT_NEAR(sim.translation.max, 0.0, 1e-9);
}

TEST(Rpe, BadDeltaIsRejected) {
  const Drifting t = drifting(10);
  EXPECT_THROW(compute_rpe(t.gt, t.est, {.delta = 0.5}), std::invalid_argument);
  EXPECT_THROW(compute_rpe(t.gt, t.est, {.delta = 20}), std::invalid_argument);  // no pair
  EXPECT_THROW(compute_rpe(t.gt, t.est, {.delta = -1.0, .unit = DeltaUnit::metres}),
               std::invalid_argument);
}

}  // namespace
}  // namespace fpx::evaluation
