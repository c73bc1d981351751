// uap's uncertainty model against hand computations, and its planner on a
// hand-built SLAM map: a textured loop behind the agent, a textureless dead
// end ahead.

#include "fpx/explorer/planning/slam_uncertainty.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "fpx/explorer/planning/planner.hpp"
#include "fpx/explorer/planning/planner_preset.hpp"

namespace fpx::explorer {
namespace {

PoseGraphEdge edge(std::uint32_t i, std::uint32_t j, double sigma_m, double sigma_yaw) {
  PoseGraphEdge e;
  e.i = i;
  e.j = j;
  e.sigma_translation = Eigen::Vector3d::Constant(sigma_m);
  e.sigma_yaw = sigma_yaw;
  return e;
}

// u^2 of one edge: sigma_x^2 + sigma_y^2 + L^2 sigma_yaw^2.
double edge_u2(double sigma_m, double sigma_yaw, double lever_m) {
  return 2.0 * sigma_m * sigma_m + lever_m * lever_m * sigma_yaw * sigma_yaw;
}

// A chain of `n` keyframes 1 m apart along x, t = 10 s each.
SlamSnapshot chain(std::uint32_t n, double sigma_m, double sigma_yaw) {
  SlamSnapshot s;
  for (std::uint32_t k = 0; k < n; ++k) {
    s.keyframe_positions.emplace_back(k, 0.0, 1.0);
    s.keyframe_times.push_back(10.0 * k);
    if (k > 0) s.edges.push_back(edge(k - 1, k, sigma_m, sigma_yaw));
  }
  return s;
}

TEST(UncertaintyModel, AChainsVarianceIsTheSumOfItsEdges) {
  UncertaintyModel model({}, {});
  model.update(chain(5, 0.02, 0.004));
  const double w = edge_u2(0.02, 0.004, UncertaintyConfig{}.yaw_lever_m);
  ASSERT_EQ(model.keyframe_variances().size(), 5u);
  for (std::size_t k = 0; k < 5; ++k)
    EXPECT_NEAR(model.keyframe_variances()[k], static_cast<double>(k) * w, 1e-15);
  EXPECT_NEAR(model.variance_now(), 4.0 * w, 1e-15);
}

TEST(UncertaintyModel, ALoopEdgeGivesTheNewestKeyframeItsMoreCertainPath) {
  SlamSnapshot s = chain(10, 0.02, 0.004);
  s.edges.push_back(edge(1, 9, 0.05, 0.01));  // a loop closure back to keyframe 1
  UncertaintyModel model({}, {});
  model.update(s);
  const double L = UncertaintyConfig{}.yaw_lever_m;
  const double via_loop = edge_u2(0.02, 0.004, L) + edge_u2(0.05, 0.01, L);
  EXPECT_NEAR(model.variance_now(), std::min(9.0 * edge_u2(0.02, 0.004, L), via_loop), 1e-15);
  EXPECT_LT(model.variance_now(), 9.0 * edge_u2(0.02, 0.004, L));
}

TEST(UncertaintyModel, AnEdgeInUnmappedSpaceAddsTheDriftModelsVariance) {
  UncertaintyModel model({}, {});
  model.update(chain(2, 0.01, 0.001));
  // Far from every keyframe: the prior tracking (reference_landmarks, nothing observed yet).
  const Eigen::Vector3d a(50.0, 50.0, 1.0), b(53.0, 54.0, 1.0);  // 5 m
  const DriftModel m;
  const UncertaintyConfig c;
  const double L2 = c.yaw_lever_m * c.yaw_lever_m;
  const double f = 1.0 + m.few_landmarks_gain / c.reference_landmarks;
  const double expected = ((m.sigma_position_per_sqrt_m * m.sigma_position_per_sqrt_m +
                            L2 * m.sigma_yaw_per_sqrt_m * m.sigma_yaw_per_sqrt_m) *
                               5.0 +
                           (m.sigma_position_per_sqrt_rad * m.sigma_position_per_sqrt_rad +
                            L2 * m.sigma_yaw_per_sqrt_rad * m.sigma_yaw_per_sqrt_rad) *
                               0.5) *
                          f * f;
  EXPECT_NEAR(model.edge_variance(a, b, 0.5), expected, 1e-15);
  // One second of such flight at 5 m/s is 5 m of it without the turn.
  EXPECT_NEAR(model.reference_variance_per_s(5.0), model.edge_variance(a, b, 0.0), 1e-15);
}

// Keyframes 0 and 1 at the start saw two walls (x = +-1.5, y in [0, 2], a
// landmark every 5 cm); the
// agent went far away and is back at (0, 5): keyframe 40, t = 400 s.
SlamSnapshot textured_loop_and_dead_end(double sigma_m, double sigma_yaw) {
  SlamSnapshot s;
  for (std::uint32_t k = 0; k <= 40; ++k) {
    const Eigen::Vector3d p = k <= 1   ? Eigen::Vector3d(0.0, k, 1.0)
                              : k < 40 ? Eigen::Vector3d(30.0, 2.0 * k, 1.0)
                                       : Eigen::Vector3d(0.0, 5.0, 1.0);
    s.keyframe_positions.push_back(p);
    s.keyframe_times.push_back(10.0 * k);
    if (k > 0) s.edges.push_back(edge(k - 1, k, sigma_m, sigma_yaw));
  }
  std::uint32_t id = 0;
  for (const double x : {-1.5, 1.5})
    for (double y = 0.0; y <= 2.0 + 1e-9; y += 0.05) {
      MappedLandmark l;
      l.id = id++;
      l.p_W = {x, y, 1.0};
      l.keyframes = 2;
      l.first_keyframe = 0;
      l.last_keyframe = 1;
      s.landmarks.push_back(l);
    }
  return s;
}

TEST(UncertaintyModel, AClosureRemovesTheStdOfTheLoopEdgeBesideThePath) {
  const SlamSnapshot s = textured_loop_and_dead_end(0.05, 0.01);
  UncertaintyModel model({}, {});
  model.update(s);
  const UncertaintyConfig c;
  const Revisit r = model.revisit({0.0, 3.5, 1.0}, {});
  // By hand: u_m^2 of keyframe 0 (the anchor) is 0, r^2 = u_now^2,
  // u_post^2 = r^2 l^2 / (r^2 + l^2), p = min(1, 0.25 n_old / 10).
  const double u_now2 = model.variance_now();
  const double l2 = 2.0 * c.loop_sigma_m * c.loop_sigma_m +
                    c.yaw_lever_m * c.yaw_lever_m * c.loop_sigma_yaw_rad * c.loop_sigma_yaw_rad;
  double n_old = 0.0;  // landmarks in the cells whose centre is within 3 m of (0, 3.5)
  for (const MappedLandmark& l : s.landmarks) {
    const double cx = (std::floor(l.p_W.x()) + 0.5), cy = (std::floor(l.p_W.y()) + 0.5);
    // Cells are keyed by the floor of position / cell; the search offsets whole cells from
    // the query's own cell, whose offsets lie within the radius.
    const double qx = std::floor(0.0) + 0.5, qy = std::floor(3.5) + 0.5;
    n_old += std::hypot(cx - qx, cy - qy) <= c.loop_range_m + 1e-9;
  }
  ASSERT_GT(n_old, 0.0);
  const double p = std::min(1.0, 0.25 * n_old / c.loop_landmarks);
  const double u_post2 = u_now2 * l2 / (u_now2 + l2);
  EXPECT_NEAR(r.removed_m, p * (std::sqrt(u_now2) - std::sqrt(u_post2)), 1e-12);
  EXPECT_LT(std::abs(std::remainder(r.yaw_rad + 0.5 * M_PI, 2.0 * M_PI)), 0.3);  // facing south
  // Below revisit_min_sigma_m a closure is not worth a move; a tried place is passed over.
  UncertaintyModel certain({}, {});
  certain.update(textured_loop_and_dead_end(0.001, 0.0001));
  EXPECT_EQ(certain.revisit({0.0, 3.5, 1.0}, {}).removed_m, 0.0);
  EXPECT_EQ(model.revisit({0.0, 3.5, 1.0}, {Eigen::Vector2d(0.0, 1.0)}).removed_m, 0.0);
}

// uap's planner on the hand-built map: root at the agent (0, 5), branch 1
// back towards the textured loop (little new to see), branch 2 into the
// textureless dead end (much to see).
struct LoopOrDeadEnd {
  int best = -1;
  double loop_edge = 0.0, dead_end_edge = 0.0;
};

LoopOrDeadEnd choose(double sigma_m, double sigma_yaw) {
  const UncertaintyConfig config;
  UncertaintyModel model(config, {});
  model.update(textured_loop_and_dead_end(sigma_m, sigma_yaw));
  const PlannerConfig preset = load_planner_preset("uap");
  Planner planner(preset, 1, nullptr, std::nullopt, nullptr, &model);
  std::vector<PlannerNode> n(3);
  n[0].position = {0.0, 5.0, 1.0};
  n[0].children = {1, 2};
  n[1].position = {0.0, 3.5, 1.0};
  n[1].yaw = -0.5 * M_PI;
  n[1].gain = 0.05;
  n[2].position = {0.0, 6.5, 1.0};
  n[2].yaw = 0.5 * M_PI;
  n[2].gain = 4.0;
  for (int k : {1, 2}) {
    n[k].parent = 0;
    n[k].edge_cost = planner.edge_cost({n[0].position, n[k].yaw}, {n[k].position, n[k].yaw});
  }
  LoopOrDeadEnd out;
  out.loop_edge = n[1].edge_cost;
  out.dead_end_edge = n[2].edge_cost;
  planner.set_tree(n);
  planner.refresh_revisits();
  planner.compute_values();
  out.best = planner.best_child();
  return out;
}

TEST(UncertaintyAwarePlanner, RanksTheLoopClosingBranchFirstOnlyWhenUncertain) {
  const LoopOrDeadEnd uncertain = choose(0.05, 0.01);  // u_now = 0.49 m
  const LoopOrDeadEnd certain = choose(0.005, 0.001);  // u_now = 0.05 m
  // The same 1.5 m costs more through the textureless dead end (predicted drift).
  EXPECT_GT(uncertain.dead_end_edge, 3.0 * uncertain.loop_edge);
  EXPECT_EQ(uncertain.best, 1) << "uncertain: the loop-closing branch";
  EXPECT_EQ(certain.best, 2) << "certain: the exploring branch";
}

}  // namespace
}  // namespace fpx::explorer
