// The import's simplification gives up free space only: no occupied cell ever
// lies in a simplified free region (tested on random grids and a real SLAM map).

#include <gtest/gtest.h>

#include <random>

#include "fpx/floorplan/grid_vectorize.hpp"
#include "fpx/floorplan/import.hpp"
#include "fpx/floorplan/ros_map.hpp"
#include "fpx/geometry/validate.hpp"
#include "fpx/geometry/visibility.hpp"
#include "test_data.hpp"

namespace fpx::floorplan {
namespace {

// Points of a 4 x 4 lattice strictly inside cell (x, y), 1 % of a cell from its edges.
std::vector<geometry::Point2> inner_points(const OccupancyGrid& g, int x, int y) {
  std::vector<geometry::Point2> out;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      out.push_back(g.corner_to_world(x + 0.01 + 0.98 * i / 3.0, y + 0.01 + 0.98 * j / 3.0));
  return out;
}

// Occupied (and unknown) cells with a point in the closed free space `contains`.
template <class Contains>
std::size_t obstacle_cells_in(const OccupancyGrid& g, Contains&& contains) {
  std::size_t count = 0;
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      if (g.at(x, y) == OccupancyGrid::kFree) continue;
      bool inside = false;
      for (const auto& p : inner_points(g, x, y)) inside = inside || contains(p);
      count += inside;
    }
  return count;
}

std::size_t obstacle_cells_in_free(const OccupancyGrid& g, const GridRegions& r) {
  return obstacle_cells_in(g, [&](const geometry::Point2& p) {
    for (const auto& region : r.regions)
      if (geometry::contains(region, p)) return true;
    return false;
  });
}

class InwardSimplify : public ::testing::TestWithParam<int> {};

TEST_P(InwardSimplify, NoObstacleCellBecomesFreeAndPolygonsStayValid) {
  std::mt19937_64 rng{std::uint64_t(GetParam())};
  OccupancyGrid g;
  g.width = 30 + 5 * GetParam();
  g.height = 25;
  g.resolution_m = 0.05;
  g.data.resize(std::size_t(g.width * g.height));
  std::bernoulli_distribution obstacle(0.25);
  for (auto& v : g.data) v = obstacle(rng) ? OccupancyGrid::kOccupied : OccupancyGrid::kFree;
  for (double tol : {0.05, 0.1, 0.3}) {
    GridVectorizeConfig c;
    c.simplify_tolerance_m = tol;
    const GridRegions r = vectorize_grid(g, c, "t");
    for (const auto& region : r.regions)
      EXPECT_FALSE(geometry::find_polygon_problem(region))
          << *geometry::find_polygon_problem(region);
    EXPECT_EQ(obstacle_cells_in_free(g, r), 0u) << "tolerance " << tol;
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, InwardSimplify, ::testing::Range(1, 9));

TEST(InwardSimplify, StaircaseBecomesChordsThroughTheObstacleCorners) {
  // A 45-degree staircase of 20 steps at 0.05 m: the free region's convex
  // step corners go, the obstacle corners stay and collinear ones merge.
  OccupancyGrid g;
  g.width = g.height = 22;
  g.resolution_m = 0.05;
  g.data.assign(std::size_t(g.width * g.height), OccupancyGrid::kOccupied);
  for (int y = 1; y < 21; ++y)
    for (int x = 1; x <= y; ++x) g.at(x, y) = OccupancyGrid::kFree;
  GridVectorizeConfig exact;
  exact.simplify_tolerance_m = 0.0;
  GridVectorizeConfig c;
  const auto raw = vectorize_grid(g, exact, "t");
  const auto simple = vectorize_grid(g, c, "t");
  ASSERT_EQ(simple.regions.size(), 1u);
  EXPECT_LT(simple.regions[0].outer.points.size(), 8u);
  EXPECT_LT(geometry::area(simple.regions[0]), geometry::area(raw.regions[0]));
  EXPECT_EQ(obstacle_cells_in_free(g, simple), 0u);
}

TEST(InwardSimplify, RealSlamMapKeepsEveryObstacleCell) {
  const auto path = test::data_dir() / "maps/aws_small_house/map.yaml";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared test data not found: " << path;
  const OccupancyGrid grid = load_ros_map(path.string());
  const GridRegions r = vectorize_grid(grid, GridVectorizeConfig{}, path.string());
  // Every region, each with an indexed point-in-region test.
  std::vector<geometry::VisibilityComputer> regions;
  for (const auto& region : r.regions) regions.emplace_back(region);
  EXPECT_EQ(obstacle_cells_in(grid,
                              [&](const geometry::Point2& p) {
                                for (const auto& v : regions)
                                  if (v.contains(p)) return true;
                                return false;
                              }),
            0u);
}

}  // namespace
}  // namespace fpx::floorplan
