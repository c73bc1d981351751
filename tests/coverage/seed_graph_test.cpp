// Occupancy grid rasterization and the seed's random-sample graph against
// brute force (exact point location, per-pair Bresenham, Floyd-Warshall).

#include "fpx/coverage/seed_graph.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "fpx/geometry/validate.hpp"
#include "route_test_plans.hpp"

namespace {

using fpx::coverage::build_seed_graph;
using fpx::coverage::PlanGridConfig;
using fpx::coverage::rasterize_plan;
using fpx::coverage::SeedGraphConfig;
using fpx::geometry::Point2;

double segment_distance(const Point2& p, const Point2& a, const Point2& b) {
  const Point2 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

TEST(PlanGrid, SquareRoomHasTheAnalyticFreeCellCount) {
  // 4 m room, 0.1 m cells, 0.3 m clearance: centres 0.35 .. 3.65 are free, 34 per axis.
  const auto grid = rasterize_plan(fpx::test::room(4, 4), {0.1, 0.3, true});
  EXPECT_EQ(grid.free_cells(), 34u * 34u);
}

TEST(PlanGrid, MatchesExactPointLocationAndDistanceOnEveryCell) {
  const auto plan = fpx::test::room(7, 5, {{2, 2}, {5, 3}}, 1.3);
  const auto grid = rasterize_plan(plan, {0.1, 0.25, true});
  const auto segments = fpx::geometry::boundary_segments(plan.free);
  std::size_t mismatches = 0;
  for (int y = 0; y < grid.height; ++y)
    for (int x = 0; x < grid.width; ++x) {
      const Point2 c = grid.center({x, y});
      double d = std::numeric_limits<double>::infinity();
      for (const auto& s : segments) d = std::min(d, segment_distance(c, s.a, s.b));
      const bool free = fpx::geometry::contains(plan.free, c) && d >= 0.25;
      if (free == static_cast<bool>(grid.blocked[grid.index(x, y)])) ++mismatches;
    }
  EXPECT_EQ(mismatches, 0u);
}

TEST(PlanGrid, ObstaclesAreBlockedOrOnlyMarked) {
  auto plan = fpx::test::room(6, 4);
  plan.obstacles.push_back({fpx::test::rect(2, 1, 4, 3), 2.0, "shelf"});
  const auto blocked = rasterize_plan(plan, {0.1, 0.3, true});
  const auto marked = rasterize_plan(plan, {0.1, 0.3, false});
  const auto c = blocked.cell_of({3.0, 2.0});
  EXPECT_TRUE(blocked.blocked[blocked.index(c.x, c.y)]);
  EXPECT_FALSE(marked.blocked[marked.index(c.x, c.y)]);
  EXPECT_TRUE(marked.obstacle[marked.index(c.x, c.y)]);
  // 2 x 2 m footprint: 400 obstacle cells.
  EXPECT_EQ(std::count(marked.obstacle.begin(), marked.obstacle.end(), 1), 400);
}

TEST(SeedGraph, EdgesAreExactlyTheFreeBresenhamPairs) {
  const auto plan = fpx::test::room(8, 6, {{3, 3}, {5.5, 2}}, 1.2);
  const auto grid = rasterize_plan(plan, {});
  std::mt19937_64 rng(7);
  SeedGraphConfig config;
  config.samples = 60;
  const auto g = build_seed_graph(grid, {0.5, 0.5}, config, rng);
  ASSERT_EQ(g.points.size(), 61u);
  EXPECT_EQ(g.points[0], Point2(0.5, 0.5));
  std::set<std::pair<int, int>> cells;
  for (const auto& c : g.cells) {
    EXPECT_FALSE(grid.view().blocked(c.x, c.y));
    cells.insert({c.x, c.y});
  }
  EXPECT_EQ(cells.size(), g.cells.size()) << "samples must be distinct cells";
  std::size_t edges = 0;
  for (std::size_t i = 0; i < g.points.size(); ++i)
    for (std::size_t j = i + 1; j < g.points.size(); ++j) {
      const bool los = fpx::geometry::grid_line_of_sight(grid.view(), g.cells[i], g.cells[j]);
      const auto& adj = g.adjacency[i];
      const auto it =
          std::find_if(adj.begin(), adj.end(), [&](const auto& e) { return e.to == j; });
      EXPECT_EQ(los, it != adj.end()) << i << " " << j;
      if (it != adj.end()) {
        ++edges;
        EXPECT_DOUBLE_EQ(it->length_m, (g.points[i] - g.points[j]).norm());
        EXPECT_DOUBLE_EQ(it->cost, it->length_m);
      }
    }
  EXPECT_EQ(g.edge_count(), edges);
  EXPECT_GT(edges, 0u);
}

TEST(SeedGraph, DeterministicForASeedAndDifferentAcrossSeeds) {
  const auto grid = rasterize_plan(fpx::test::room(8, 6, {{4, 3}}), {});
  SeedGraphConfig config;
  config.samples = 40;
  std::mt19937_64 a(3), b(3), c(4);
  const auto ga = build_seed_graph(grid, {1, 1}, config, a);
  const auto gb = build_seed_graph(grid, {1, 1}, config, b);
  const auto gc = build_seed_graph(grid, {1, 1}, config, c);
  EXPECT_EQ(ga.points, gb.points);
  EXPECT_NE(ga.points, gc.points);
}

TEST(SeedGraph, ObstacleCrossingCostsTheFactorInside) {
  // A 10 x 2 m corridor with a 2 m shelf across it: without flying, the two
  // ends are disconnected; flying, the edge costs L (1 + (f - 1) k / m).
  auto plan = fpx::test::room(10, 2);
  plan.obstacles.push_back({fpx::test::rect(4, 0, 6, 2), 2.0, "shelf"});
  SeedGraphConfig config;
  config.samples = 0;
  config.obstacle_cost_factor = 3.0;
  std::mt19937_64 rng(1);
  {
    auto grid = rasterize_plan(plan, {0.1, 0.3, true});
    const auto g = build_seed_graph(grid, {1.05, 1.05}, config, rng);
    EXPECT_TRUE(g.adjacency[0].empty());
  }
  const auto grid = rasterize_plan(plan, {0.1, 0.3, false});
  config.samples = 8;
  const auto g = build_seed_graph(grid, {1.05, 1.05}, config, rng);
  bool checked = false;
  for (std::size_t i = 0; i < g.points.size(); ++i)
    for (const auto& e : g.adjacency[i]) {
      const auto line = fpx::geometry::bresenham_cells(g.cells[i].x, g.cells[i].y, g.cells[e.to].x,
                                                       g.cells[e.to].y);
      std::size_t k = 0;
      for (const auto& c : line) k += grid.obstacle[grid.index(c.x, c.y)];
      const double share = static_cast<double>(k) / static_cast<double>(line.size());
      EXPECT_NEAR(e.cost, e.length_m * (1.0 + 2.0 * share), 1e-12);
      if (k > 0) checked = true;
    }
  EXPECT_TRUE(checked) << "no edge crossed the shelf";
}

TEST(SeedGraph, DijkstraAgreesWithFloydWarshall) {
  const auto grid = rasterize_plan(fpx::test::room(8, 6, {{2.5, 3}, {5.5, 3}}, 1.5), {});
  SeedGraphConfig config;
  config.samples = 40;
  std::mt19937_64 rng(11);
  const auto g = build_seed_graph(grid, {0.5, 0.5}, config, rng);
  const std::size_t n = g.points.size();
  std::vector<double> d(n * n, std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < n; ++i) {
    d[i * n + i] = 0.0;
    for (const auto& e : g.adjacency[i]) d[i * n + e.to] = e.cost;
  }
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j)
        d[i * n + j] = std::min(d[i * n + j], d[i * n + k] + d[k * n + j]);
  for (std::size_t s : {std::size_t{0}, std::size_t{7}}) {
    const auto p = fpx::coverage::shortest_paths(g, s);
    for (std::size_t t = 0; t < n; ++t) {
      EXPECT_NEAR(p.cost[t], d[s * n + t], 1e-9);
      const auto nodes = fpx::coverage::extract_path(p, s, t);
      ASSERT_FALSE(nodes.empty());
      double sum = 0.0;
      for (std::size_t h = 0; h + 1 < nodes.size(); ++h) {
        const auto& adj = g.adjacency[nodes[h]];
        const auto it = std::find_if(adj.begin(), adj.end(),
                                     [&](const auto& e) { return e.to == nodes[h + 1]; });
        ASSERT_NE(it, adj.end());
        sum += it->cost;
      }
      EXPECT_NEAR(sum, p.cost[t], 1e-9);
    }
  }
}

TEST(SeedGraph, BlockedStartThrows) {
  const auto grid = rasterize_plan(fpx::test::room(4, 4), {});
  std::mt19937_64 rng(1);
  EXPECT_THROW(build_seed_graph(grid, {0.1, 0.1}, {}, rng), std::invalid_argument);
}

}  // namespace
