// The solver's alpha-nearness (internal: coverage/src/tsp_cost.hpp) against a
// brute-force oracle: the longest edge on the spanning tree's path found by a
// depth-first search from each node.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "tsp_cost.hpp"

namespace fpx::coverage::detail {
namespace {

TEST(TspAlphaNearness, MatchesTheLongestEdgeOnTheTreePath) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 50.0);
  std::vector<geometry::Point2> points(40);
  for (auto& p : points) p = {u(rng), u(rng)};
  const auto distances = TspDistances::euclidean(points);
  const TspCost cost(distances, kNone, kNone, 5000);
  const SpanningTree tree = spanning_tree(cost);
  const auto n = static_cast<std::int32_t>(points.size());
  ASSERT_EQ(static_cast<std::int32_t>(tree.order.size()), n);
  std::vector<std::vector<std::int32_t>> adjacent(points.size());
  for (std::int32_t v = 0; v < n; ++v)
    if (tree.parent[v] != kNone) {
      adjacent[v].push_back(tree.parent[v]);
      adjacent[tree.parent[v]].push_back(v);
    }
  std::vector<double> beta(points.size()), alpha(points.size());
  std::vector<std::int32_t> mark(points.size(), kNone);
  for (std::int32_t i = 0; i < n; ++i) {
    alpha_row(cost, tree, i, beta, mark, alpha);
    // Oracle: longest edge from i to every node along the tree.
    std::vector<double> longest(points.size(), -1.0);
    std::vector<std::int32_t> stack{i};
    longest[i] = 0.0;
    while (!stack.empty()) {
      const std::int32_t v = stack.back();
      stack.pop_back();
      for (std::int32_t w : adjacent[v])
        if (longest[w] < 0.0) {
          longest[w] = std::max(longest[v], cost(v, w));
          stack.push_back(w);
        }
    }
    for (std::int32_t j = 0; j < n; ++j) {
      if (j == i) continue;
      EXPECT_NEAR(alpha[j], cost(i, j) - longest[j], 1e-12) << i << " " << j;
      EXPECT_GE(alpha[j], -1e-12);  // the tree is minimal
      if (tree.parent[j] == i || tree.parent[i] == j) {
        EXPECT_NEAR(alpha[j], 0.0, 1e-12);
      }
    }
  }
}

}  // namespace
}  // namespace fpx::coverage::detail
