#include "fpx/floorplan/grid_vectorize.hpp"

#include <gtest/gtest.h>

#include <random>

#include "fpx/floorplan/import.hpp"
#include "fpx/geometry/input_error.hpp"
#include "fpx/geometry/validate.hpp"
#include "test_data.hpp"

namespace fpx::floorplan {
namespace {

OccupancyGrid grid_from_rows(const std::vector<std::string>& rows_top_first,
                             double resolution = 1.0) {
  OccupancyGrid g;
  g.height = int(rows_top_first.size());
  g.width = int(rows_top_first[0].size());
  g.resolution_m = resolution;
  g.data.resize(std::size_t(g.width * g.height));
  for (int r = 0; r < g.height; ++r)
    for (int x = 0; x < g.width; ++x) {
      const char c = rows_top_first[std::size_t(r)][std::size_t(x)];
      g.at(x, g.height - 1 - r) = c == '.'   ? OccupancyGrid::kFree
                                  : c == '?' ? OccupancyGrid::kUnknown
                                             : OccupancyGrid::kOccupied;
    }
  return g;
}

GridVectorizeConfig exact() {
  GridVectorizeConfig c;
  c.simplify_tolerance_m = 0.0;
  return c;
}

TEST(GridVectorize, RectangleFollowsCellEdgesExactly) {
  const auto g = grid_from_rows({"#####", "#...#", "#...#", "#####"}, 0.5);
  const GridRegions r = vectorize_grid(g, exact(), "t");
  ASSERT_EQ(r.regions.size(), 1u);
  EXPECT_DOUBLE_EQ(geometry::area(r.regions[0]), 6 * 0.25);
  const auto box = geometry::bounding_box(r.regions[0]);
  EXPECT_DOUBLE_EQ(box.min().x(), 0.5);
  EXPECT_DOUBLE_EQ(box.max().x(), 2.0);
  EXPECT_DOUBLE_EQ(box.min().y(), 0.5);
  EXPECT_DOUBLE_EQ(box.max().y(), 1.5);
  EXPECT_EQ(r.regions[0].outer.points.size(), 4u);
}

TEST(GridVectorize, SingleObstacleCellIsAHole) {
  const auto g = grid_from_rows({"#####", "#...#", "#.#.#", "#...#", "#####"});
  const GridRegions r = vectorize_grid(g, exact(), "t");
  ASSERT_EQ(r.regions.size(), 1u);
  ASSERT_EQ(r.regions[0].holes.size(), 1u);
  EXPECT_DOUBLE_EQ(geometry::area(r.regions[0]), 8.0);
  EXPECT_FALSE(geometry::find_polygon_problem(r.regions[0]));
}

TEST(GridVectorize, OneCellWallSeparatesRegions) {
  const auto g = grid_from_rows({"#######", "#..#..#", "#..#..#", "#######"});
  const GridRegions r = vectorize_grid(g, exact(), "t");
  ASSERT_EQ(r.regions.size(), 2u);
  EXPECT_DOUBLE_EQ(geometry::area(r.regions[0]), 4.0);
  EXPECT_DOUBLE_EQ(geometry::area(r.regions[1]), 4.0);
}

TEST(GridVectorize, DiagonalContactKeepsBothCellsAndStaysValid) {
  const auto g = grid_from_rows({"####", "#.##", "##.#", "####"});
  const GridRegions r = vectorize_grid(g, exact(), "t");
  EXPECT_EQ(r.diagonal_contacts, 1u);
  double area = 0.0;
  for (const auto& region : r.regions) {
    EXPECT_FALSE(geometry::find_polygon_problem(region)) << *geometry::find_polygon_problem(region);
    area += geometry::area(region);
  }
  EXPECT_NEAR(area, 2.0, 2e-6);  // both cells, less two chamfers of 1e-3 cells at most
}

// A ring of free cells around an obstacle closed only by a diagonal contact: the
// hole and the outer boundary meet at that corner, and must not touch after tracing.
TEST(GridVectorize, DiagonalContactBetweenHoleAndOuterBoundary) {
  const auto g = grid_from_rows({"######", "#...##", "#.#.##", "#..#.#", "###..#", "######"});
  const GridRegions r = vectorize_grid(g, exact(), "t");
  EXPECT_EQ(r.diagonal_contacts, 3u);
  double area = 0.0;
  for (const auto& region : r.regions) {
    EXPECT_FALSE(geometry::find_polygon_problem(region)) << *geometry::find_polygon_problem(region);
    area += geometry::area(region);
  }
  EXPECT_NEAR(area, double(r.free_cells), 1e-5);
  GridVectorizeConfig simplified;
  simplified.simplify_tolerance_m = 0.4;
  for (const auto& region : vectorize_grid(g, simplified, "t").regions)
    EXPECT_FALSE(geometry::find_polygon_problem(region));
}

TEST(GridVectorize, MinPassageWidthClosesSlitsAndSplitsAtNarrowDoors) {
  // Two 6 x 6 rooms joined by a one-cell door, a one-cell slit into the wall
  // of the left room, and a one-cell strip along the top border. A 2-cell
  // disc (the kernel for 2 m at 1 m cells) fits in both rooms but in none of
  // the one-cell features.
  const auto g = grid_from_rows({"...............",  //
                                 "###############",  //
                                 "#......#......#",  //
                                 "#......#......#",  //
                                 "#.............#",  //
                                 "#......#......#",  //
                                 "#......#......#",  //
                                 "#......#......#",  //
                                 "###.###########",  //
                                 "###.###########"});
  const GridRegions raw = vectorize_grid(g, exact(), "t");
  ASSERT_EQ(raw.regions.size(), 2u);  // the rooms (with door and slit), the strip
  EXPECT_DOUBLE_EQ(geometry::area(raw.regions[0]), 72 + 1 + 2);
  GridVectorizeConfig c = exact();
  c.min_passage_width_m = 2.0;
  const GridRegions opened = vectorize_grid(g, c, "t");
  ASSERT_EQ(opened.regions.size(), 2u);  // two rooms; door, slit and strip gone
  EXPECT_DOUBLE_EQ(geometry::area(opened.regions[0]), 36);
  EXPECT_DOUBLE_EQ(geometry::area(opened.regions[1]), 36);
  EXPECT_EQ(opened.narrow_cells_removed, 1u + 2u + 15u);
  c.min_passage_width_m = 7.0;  // no room is that wide
  EXPECT_THROW(vectorize_grid(g, c, "t"), geometry::InputError);
}

TEST(GridVectorize, UnknownCellsAreObstaclesUnlessConfigured) {
  const auto g = grid_from_rows({"#####", "#.?.#", "#####"});
  EXPECT_EQ(vectorize_grid(g, exact(), "t").regions.size(), 2u);
  GridVectorizeConfig c = exact();
  c.unknown_is_free = true;
  const GridRegions r = vectorize_grid(g, c, "t");
  ASSERT_EQ(r.regions.size(), 1u);
  EXPECT_DOUBLE_EQ(geometry::area(r.regions[0]), 3.0);
}

TEST(GridVectorize, AllOccupiedIsAnInputError) {
  const auto g = grid_from_rows({"###", "#?#"});
  EXPECT_THROW(vectorize_grid(g, exact(), "t"), geometry::InputError);
}

// Property: on random grids the exact vectorization has exactly the area of
// the free cells it kept, and every region is a valid polygon with holes.
class RandomGrid : public ::testing::TestWithParam<int> {};

TEST_P(RandomGrid, ExactAreaAndValidPolygons) {
  std::mt19937_64 rng{std::uint64_t(GetParam())};
  const int n = 8 + GetParam() * 6;
  OccupancyGrid g;
  g.width = n;
  g.height = n + 3;
  g.resolution_m = 0.1;
  g.data.resize(std::size_t(g.width * g.height));
  std::bernoulli_distribution obstacle(0.3);
  for (auto& v : g.data) v = obstacle(rng) ? OccupancyGrid::kOccupied : OccupancyGrid::kFree;
  const GridRegions r = vectorize_grid(g, exact(), "t");
  double area = 0.0;
  for (const auto& region : r.regions) {
    EXPECT_FALSE(geometry::find_polygon_problem(region)) << *geometry::find_polygon_problem(region);
    area += geometry::area(region);
  }
  EXPECT_NEAR(area, double(r.free_cells) * 0.01, 1e-8 * double(r.diagonal_contacts + 1));

  GridVectorizeConfig simplified;
  simplified.simplify_tolerance_m = 0.1;
  for (const auto& region : vectorize_grid(g, simplified, "t").regions)
    EXPECT_FALSE(geometry::find_polygon_problem(region));
}

INSTANTIATE_TEST_SUITE_P(Sizes, RandomGrid, ::testing::Range(1, 7));

// For the ROS maps, the plan's area is at most and within 3 % of
// free pixels x resolution^2. The simplification gives up free space only (the
// half-cell corners of diagonal staircases), so the plan is never larger; maps
// of a few m^2 with round walls (turtlebot3 world, 0.05 m) lose up to 2.6 %.
class RosMapArea : public ::testing::TestWithParam<const char*> {};

TEST_P(RosMapArea, PlanAreaAtMostAndWithinThreePercentOfFreePixels) {
  const auto path = test::data_dir() / "maps" / GetParam();
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared test data not found: " << path;
  const OccupancyGrid grid = load_ros_map(path.string());
  const Plan plan = import_plan(path.string());
  const double all_free_area = summarize(plan).free_area_m2;  // what fpx info reports
  const double pixel_area =
      double(grid.count(OccupancyGrid::kFree)) * grid.resolution_m * grid.resolution_m;
  EXPECT_LE(all_free_area, pixel_area * (1.0 + 1e-9));
  EXPECT_GE(all_free_area, 0.97 * pixel_area);
}

INSTANTIATE_TEST_SUITE_P(
    SharedMaps, RosMapArea,
    ::testing::Values(
        "ros1_map_server_tests/testmap.yaml", "ros1_map_server_tests/testmap2.yaml",
        "nav2_tests/testmap.yaml", "nav2_tests/TenByTen.yaml", "nav2_tests/map_circular.yaml",
        "nav2_tests/smoothers_world.yaml", "nav2_bringup/depot.yaml",
        "nav2_bringup/tb3_sandbox.yaml", "turtlebot3_world/map.yaml", "aws_small_house/map.yaml",
        "lse_arena/lse_arena.yaml", "explore_bench/blueprints/corner.yaml",
        "explore_bench/blueprints/corridor.yaml", "explore_bench/blueprints/loop.yaml",
        "explore_bench/blueprints/loop_with_corridor.yaml", "explore_bench/blueprints/room.yaml",
        "explore_bench/blueprints/room_with_corner.yaml", "grupp_maps/dummy_map_hires.yaml",
        "grupp_maps/dummy_map_lores.yaml", "grupp_maps/dummy_map_rot.yaml"));

// Maps whose free cells touch diagonally: grupp_maps/pixel_test (13 free cells of 25
// at 10 m per pixel, a checkerboard-like pattern) and nav2's depot SLAM map. Every free
// cell stays: the free area is the free cell count x resolution^2, to the chamfers.
class DiagonalContactMap : public ::testing::TestWithParam<const char*> {};

TEST_P(DiagonalContactMap, FreeAreaIsFreeCellsTimesResolutionSquared) {
  FPX_REQUIRE_DATA(std::string("maps/") + GetParam());
  const auto path = test::data_dir() / "maps" / GetParam();
  const OccupancyGrid grid = load_ros_map(path.string());
  const GridRegions r = vectorize_grid(grid, exact(), path.string());
  EXPECT_GT(r.diagonal_contacts, 0u);
  const double cell = grid.resolution_m * grid.resolution_m;
  double area = 0.0;
  for (const auto& region : r.regions) {
    EXPECT_FALSE(geometry::find_polygon_problem(region));
    area += geometry::area(region);
  }
  // The independent count: map_server's free cells of the grid itself.
  const double expected = double(grid.count(OccupancyGrid::kFree)) * cell;
  EXPECT_NEAR(area, expected, 1e-6 * cell * double(r.diagonal_contacts) + 1e-9 * expected);
}

INSTANTIATE_TEST_SUITE_P(SharedMaps, DiagonalContactMap,
                         ::testing::Values("grupp_maps/pixel_test.yaml", "nav2_bringup/depot.yaml",
                                           "aws_small_house/map.yaml"),
                         [](const auto& info) {
                           std::string name = info.param;
                           return name.substr(0, name.find('/'));
                         });

}  // namespace
}  // namespace fpx::floorplan
