#include "fpx/floorplan/vector_plan.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <ostream>

#include "fpx/floorplan/plan.hpp"
#include "fpx/geometry/input_error.hpp"
#include "fpx/geometry/validate.hpp"

namespace fpx::floorplan {
namespace {

Polyline rect(double x0, double y0, double x1, double y1) {
  return {{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, true, "walls"};
}

TEST(VectorPlan, ClosedRectangleIsOneRoom) {
  VectorInput in;
  in.walls.push_back(rect(0, 0, 4, 3));
  const auto regions = vector_free_regions(in, {}, "t");
  ASSERT_EQ(regions.size(), 1u);
  EXPECT_DOUBLE_EQ(geometry::area(regions[0]), 12.0);
  EXPECT_TRUE(regions[0].holes.empty());
}

TEST(VectorPlan, CrossingWallsSplitIntoFaces) {
  // A 4x4 square cut by a full-length line at x = 1: rooms of 4 and 12 m^2.
  VectorInput in;
  in.walls.push_back(rect(0, 0, 4, 4));
  in.walls.push_back({{{1, -1}, {1, 5}}, false, "walls"});
  const auto regions = vector_free_regions(in, {}, "t");
  ASSERT_EQ(regions.size(), 2u);
  EXPECT_DOUBLE_EQ(geometry::area(regions[0]), 12.0);
  EXPECT_DOUBLE_EQ(geometry::area(regions[1]), 4.0);
}

TEST(VectorPlan, PillarBecomesHoleAndRoomPicksStart) {
  VectorInput in;
  in.walls.push_back(rect(0, 0, 10, 10));
  in.walls.push_back(rect(4, 4, 5, 5));
  const auto regions = vector_free_regions(in, {}, "t");
  ASSERT_EQ(regions.size(), 2u);  // the room and the pillar's inside
  const Plan plan = assemble_plan(regions, {geometry::Point2(1, 1)}, "t");
  ASSERT_EQ(plan.free.holes.size(), 1u);
  EXPECT_DOUBLE_EQ(geometry::area(plan.free), 99.0);
  EXPECT_FALSE(geometry::find_polygon_problem(plan.free));
  const Plan inside = assemble_plan(regions, {geometry::Point2(4.5, 4.5)}, "t");
  EXPECT_DOUBLE_EQ(geometry::area(inside.free), 1.0);
  EXPECT_THROW(assemble_plan(regions, {geometry::Point2(20, 20)}, "t"), geometry::InputError);
}

TEST(VectorPlan, DanglingWallIsCutAsThinObstacle) {
  // A partition from the left wall to the middle of a 10 x 4 room.
  VectorInput in;
  in.walls.push_back(rect(0, 0, 10, 4));
  in.walls.push_back({{{0, 2}, {5, 2}}, false, "walls"});
  VectorPlanConfig config;
  config.dangling_wall_thickness_m = 0.1;
  const auto regions = vector_free_regions(in, config, "t");
  ASSERT_EQ(regions.size(), 1u);
  EXPECT_FALSE(geometry::find_polygon_problem(regions[0]));
  // Removed: a 0.1 m strip from x = 0 to 5.05 (the free end extends by half the thickness).
  EXPECT_NEAR(geometry::area(regions[0]), 40.0 - 0.1 * 5.05, 1e-9);
}

TEST(VectorPlan, FreeAreasAreUnioned) {
  VectorInput in;
  in.free_areas.push_back({{{0, 0}, {2, 0}, {2, 2}, {0, 2}}});
  in.free_areas.push_back({{{1, 1}, {1, 3}, {3, 3}, {3, 1}}});  // clockwise on purpose
  const auto regions = vector_free_regions(in, {}, "t");
  ASSERT_EQ(regions.size(), 1u);
  EXPECT_DOUBLE_EQ(geometry::area(regions[0]), 7.0);
}

TEST(VectorPlan, SelfIntersectingFreeAreaIsAnInputError) {
  VectorInput in;
  in.free_areas.push_back({{{0, 0}, {2, 2}, {2, 0}, {0, 2}}});
  EXPECT_THROW(vector_free_regions(in, {}, "t"), geometry::InputError);
}

TEST(VectorPlan, OpenWallsEncloseNothing) {
  VectorInput in;
  in.walls.push_back({{{0, 0}, {5, 0}, {5, 5}}, false, "walls"});
  EXPECT_THROW(vector_free_regions(in, {}, "t"), geometry::InputError);
  EXPECT_THROW(vector_free_regions(VectorInput{}, {}, "t"), geometry::InputError);
}

VectorInput walls(std::vector<Polyline> lines) {
  VectorInput in;
  in.walls = std::move(lines);
  return in;
}

Polyline segment(double x0, double y0, double x1, double y1) {
  return {{{x0, y0}, {x1, y1}}, false, "walls"};
}

geometry::PolygonWithHoles box(double x0, double y0, double x1, double y1) {
  return {{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}}, {}};
}

TEST(VectorPlan, SolidsLessOpeningsAreCutFromWallRooms) {
  // A 10 x 4 room with a solid (hatched) wall across it at x in [4, 6]; a door
  // [4, 6] x [1, 2] through that wall joins the two halves again.
  VectorInput in = walls({rect(0, 0, 10, 4)});
  in.solids.push_back(box(4, 0, 6, 4));
  const auto halves = vector_free_regions(in, {}, "t");
  ASSERT_EQ(halves.size(), 2u);
  EXPECT_NEAR(geometry::area(halves[0]), 16.0, 1e-12);
  EXPECT_NEAR(geometry::area(halves[1]), 16.0, 1e-12);
  in.openings.push_back(box(4, 1, 6, 2));
  const auto joined = vector_free_regions(in, {}, "t");
  ASSERT_EQ(joined.size(), 1u);
  EXPECT_NEAR(geometry::area(joined[0]), 40.0 - 8.0 + 2.0, 1e-12);
  EXPECT_FALSE(geometry::find_polygon_problem(joined[0]));
}

TEST(VectorPlan, WallEndsMissingByRoundingAreSnapped) {
  // A 4 x 3 room whose last corner misses the first wall by 1e-12 m (a block
  // rotation's rounding), and a partition stopping 1e-9 m short of the far wall.
  const VectorInput in = walls(
      {{{{0, 0}, {4, 0}, {4, 3}, {1e-12, 3}, {0, 1e-12}}, false, "w"}, segment(2, 0, 2, 3 - 1e-9)});
  const auto rooms = vector_free_regions(in, {}, "t");
  ASSERT_EQ(rooms.size(), 2u);
  // The top wall now bends through the partition's end: 2e-9 m^2 less.
  EXPECT_NEAR(geometry::area(rooms[0]) + geometry::area(rooms[1]), 12.0, 1e-8);
  VectorPlanConfig exact;
  exact.snap_distance_m = 0.0;
  EXPECT_THROW(vector_free_regions(in, exact, "t"), geometry::InputError);  // the room leaks
}

TEST(VectorPlan, InvalidSolidIsAnInputError) {
  VectorInput in = walls({rect(0, 0, 10, 4)});
  in.solids.push_back({{{{1, 1}, {3, 3}, {3, 1}, {1, 3}}}, {}});  // a bow tie
  EXPECT_THROW(vector_free_regions(in, {}, "t"), geometry::InputError);
}

// The area computed about `origin`: exact to rounding far from the plan's origin too.
double area_about(const geometry::PolygonWithHoles& p, const geometry::Point2& origin) {
  auto moved = [&](const geometry::Ring& r) {
    geometry::Ring out;
    for (const geometry::Point2& v : r.points) out.points.push_back(v - origin);
    return out;
  };
  geometry::PolygonWithHoles q{moved(p.outer), {}};
  for (const geometry::Ring& h : p.holes) q.holes.push_back(moved(h));
  return geometry::area(q);
}

// Inputs that once reached CGAL's Boolean operations as polygons that are not
// simple (a release build skips CGAL's preconditions and dies in the sweep).
// Each either imports into valid regions of the expected total area or is an
// InputError.
struct HostileCase {
  std::string name;
  VectorInput input;
  std::optional<double> area_m2;  // nullopt: an InputError is expected
  double tolerance_m2 = 1e-9;
  VectorPlanConfig config = {};
};

// Readable in gtest's failure messages (instead of a byte dump).
void PrintTo(const HostileCase& c, std::ostream* os) { *os << c.name; }

class HostileWalls : public ::testing::TestWithParam<HostileCase> {};

TEST_P(HostileWalls, ValidRegionsOrInputError) {
  const HostileCase& c = GetParam();
  if (!c.area_m2) {
    EXPECT_THROW(vector_free_regions(c.input, c.config, "t"), geometry::InputError);
    return;
  }
  const auto regions = vector_free_regions(c.input, c.config, "t");
  double total = 0.0;
  const geometry::Point2 origin = regions.at(0).outer.points.at(0);
  for (const auto& r : regions) {
    EXPECT_FALSE(geometry::find_polygon_problem(r)) << *geometry::find_polygon_problem(r);
    total += area_about(r, origin);
  }
  EXPECT_NEAR(total, *c.area_m2, c.tolerance_m2);
  EXPECT_NO_THROW(assemble_plan(regions, {}, "t"));  // shrinks the other regions
}

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

VectorInput free_area_with_walls(const std::vector<Polyline>& lines) {
  VectorInput in = walls(lines);
  in.free_areas.push_back({{{0, 0}, {10, 0}, {10, 4}, {0, 4}}});
  return in;
}

// The room 10 x 4 with a partition from (0, 2) to (5, 2), all moved by (d, d).
VectorInput shifted_partition(double d) {
  return walls({rect(d, d, d + 10, d + 4), segment(d, d + 2, d + 5, d + 2)});
}

VectorPlanConfig thickness(double t) {
  VectorPlanConfig c;
  c.dangling_wall_thickness_m = t;
  return c;
}

// A wall drawn from (x, 3.5) down to a slanted wall spanning the 10 x 4 room, ending
// at the crossing as computed in doubles: it may overshoot the exact crossing by less
// than one ulp, leaving a dangling stub whose exact end points round to one double
// (the old wall rectangle then had four equal corners and CGAL crashed). With or
// without snapping the dangling part removes a 0.05 m wide strip up to 3.5 + 0.025.
std::vector<HostileCase> overshoot_cases() {
  std::vector<HostileCase> cases;
  for (int k = 0; k < 40; ++k) {
    const double y0 = 0.9 + 0.01 * k, y1 = 1.1 + 0.003 * k, x = 3.0 + 0.1 * k;
    const double y = y0 + (y1 - y0) * (x / 10.0);
    const VectorInput in =
        walls({rect(0, 0, 10, 4), segment(0, y0, 10, y1), segment(x, 3.5, x, y)});
    VectorPlanConfig no_snap;
    no_snap.snap_distance_m = 0.0;
    cases.push_back({"wall_ending_on_a_slanted_wall_" + std::to_string(k), in,
                     40.0 - 0.05 * (3.525 - y), 1e-9});
    cases.push_back({"wall_ending_on_a_slanted_wall_unsnapped_" + std::to_string(k), in,
                     40.0 - 0.05 * (3.525 - y), 1e-9, no_snap});
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Overshoot, HostileWalls, ::testing::ValuesIn(overshoot_cases()),
                         [](const auto& info) { return info.param.name; });

INSTANTIATE_TEST_SUITE_P(
    Cases, HostileWalls,
    ::testing::Values(
        // A dangling wall 1e-300 m long: its direction underflows when normalized
        // (the old rectangle had four equal corners). Rounding noise, no wall.
        HostileCase{"dangling_wall_1e_300_long",
                    walls({rect(0, 0, 10, 4), segment(0, 2, 1e-300, 2)}), 40.0},
        HostileCase{"wall_through_free_area_1e_10_long",
                    free_area_with_walls({segment(5, 1, 5 + 1e-10, 1)}), 40.0},
        // 1e-5 m is no noise: a wall of that length blocks a 0.05 m square.
        HostileCase{"wall_through_free_area_1e_5_long",
                    free_area_with_walls({segment(5, 1, 5 + 1e-5, 1)}),
                    40.0 - 0.05 * (0.05 + 1e-5)},
        // At 1e17 m the 0.025 m offsets of a wall rectangle vanish in rounding.
        HostileCase{"dangling_wall_at_1e17_m", shifted_partition(1e17), std::nullopt},
        HostileCase{"partition_at_1e6_m", shifted_partition(1e6), 40.0 - 0.1 * 5.05, 1e-6,
                    thickness(0.1)},
        HostileCase{"nan_wall_point", walls({rect(0, 0, 10, 4), segment(0, 2, kNan, 2)}),
                    std::nullopt},
        HostileCase{"infinite_wall_point", walls({rect(0, 0, 10, 4), segment(0, 2, HUGE_VAL, 2)}),
                    std::nullopt},
        HostileCase{"nan_solid",
                    [] {
                      VectorInput in = walls({rect(0, 0, 10, 4)});
                      in.solids.push_back(box(1, 1, kNan, 2));
                      return in;
                    }(),
                    std::nullopt},
        // The same room drawn twice (once reversed), a wall in overlapping pieces
        // and a zero-length line.
        HostileCase{"duplicate_and_overlapping_walls",
                    walls({rect(0, 0, 4, 3),
                           {{{0, 3}, {4, 3}, {4, 0}, {0, 0}}, true, "walls"},
                           segment(0, 0, 3, 0),
                           segment(1, 0, 4, 0),
                           segment(2, 2, 2, 2)}),
                    12.0},
        // A wall doubled 1e-13 m apart: a sliver room between the two lines.
        HostileCase{"wall_doubled_1e_13_apart",
                    walls({rect(0, 0, 4, 3), segment(0, 1.5, 4, 1.5),
                           segment(0, 1.5 + 1e-13, 4, 1.5 + 1e-13)}),
                    12.0, 1e-6},
        // Walls crossing at an angle of 1e-13 rad: needle-shaped faces.
        HostileCase{
            "walls_crossing_at_1e_13_rad",
            walls({rect(0, 0, 10, 4), segment(0, 1, 10, 1 + 1e-12), segment(0, 1 + 1e-12, 10, 1)}),
            40.0, 1e-6},
        // Three walls almost through one point: tiny triangles in the middle.
        HostileCase{"nearly_concurrent_walls",
                    walls({rect(0, 0, 10, 10), segment(0, 0, 10, 10), segment(0, 10, 10, 0),
                           segment(5 - 1e-12, 0, 5 + 1e-12, 10)}),
                    100.0, 1e-6},
        // A pillar (a diamond of area 2) touching the outer wall at one vertex: the
        // room's boundary touches itself there.
        HostileCase{"pillar_touching_the_wall",
                    walls({rect(0, 0, 10, 10), {{{5, 0}, {6, 1}, {5, 2}, {4, 1}}, true, "walls"}}),
                    100.0},
        // Two rooms touching at one corner only, and a self-intersecting outline.
        HostileCase{"rooms_touching_at_a_corner", walls({rect(0, 0, 2, 2), rect(2, 2, 4, 4)}), 8.0},
        HostileCase{"bow_tie_outline", walls({{{{0, 0}, {2, 2}, {2, 0}, {0, 2}}, true, "walls"}}),
                    2.0},
        // Dangling stubs 1e-15 m long off a partition's end and middle.
        HostileCase{"dangling_stubs_1e_15_long",
                    walls({rect(0, 0, 10, 4), segment(0, 2, 5, 2), segment(5, 2, 5 + 1e-15, 2),
                           segment(2.5, 2, 2.5, 2 + 1e-15)}),
                    40.0 - 0.05 * 5.025, 1e-9},
        HostileCase{"zero_thickness_config", walls({rect(0, 0, 10, 4)}), std::nullopt, 0.0,
                    thickness(0.0)}),
    [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace fpx::floorplan
