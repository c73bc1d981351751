// HATCH and SOLID: boundary paths read into solids (and outline walls),
// checked against analytic areas.

#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <string>
#include <vector>

#include "dxf_test_util.hpp"
#include "fpx/floorplan/dxf_reader.hpp"
#include "fpx/floorplan/vector_plan.hpp"
#include "fpx/geometry/validate.hpp"

namespace fpx::floorplan {
namespace {

using namespace dxf_test;

// A boundary path: its group-92 flags and the pairs that follow them.
struct Path {
  int flags = 1;  // 1 external, 16 outermost, 0 default; 2 (polyline) is added for polylines
  bool polyline = true;
  Pairs body;
};

Path polyline_path(const std::vector<Point2>& points, int flags = 1,
                   const std::vector<double>& bulges = {}) {
  Path p{flags,
         true,
         {{72, bulges.empty() ? "0" : "1"}, {73, "1"}, {93, std::to_string(points.size())}}};
  for (std::size_t i = 0; i < points.size(); ++i) {
    p.body.push_back({10, num(points[i].x())});
    p.body.push_back({20, num(points[i].y())});
    if (!bulges.empty()) p.body.push_back({42, num(bulges[i])});
  }
  return p;
}

Pairs line_edge(const Point2& a, const Point2& b) {
  return {{72, "1"}, {10, num(a.x())}, {20, num(a.y())}, {11, num(b.x())}, {21, num(b.y())}};
}

// A circular arc edge as AutoCAD writes it: counter-clockwise from a0 to a1 [deg];
// a clockwise arc from a0 to a1 is stored with the angles 360 - a0, 360 - a1.
Pairs arc_edge(const Point2& c, double r, double a0, double a1, bool ccw = true) {
  if (!ccw) {
    a0 = 360.0 - a0;
    a1 = 360.0 - a1;
  }
  return {{72, "2"},     {10, num(c.x())}, {20, num(c.y())},     {40, num(r)},
          {50, num(a0)}, {51, num(a1)},    {73, ccw ? "1" : "0"}};
}

Pairs ellipse_edge(const Point2& c, const Point2& major, double ratio, double a0, double a1) {
  return {{72, "3"},
          {10, num(c.x())},
          {20, num(c.y())},
          {11, num(major.x())},
          {21, num(major.y())},
          {40, num(ratio)},
          {50, num(a0)},
          {51, num(a1)},
          {73, "1"}};
}

Path edge_path(const std::vector<Pairs>& edges, int flags = 1) {
  Path p{flags, false, {{93, std::to_string(edges.size())}}};
  for (const Pairs& e : edges) p.body = p.body + e;
  return p;
}

Pairs hatch(const std::string& layer, const std::vector<Path>& paths, int style = 0) {
  Pairs h = {{0, "HATCH"},
             {8, layer},
             {100, "AcDbHatch"},
             {10, "0"},
             {20, "0"},
             {30, "0"},
             {210, "0"},
             {220, "0"},
             {230, "1"},
             {2, "SOLID"},
             {70, "1"},
             {71, "0"},
             {91, std::to_string(paths.size())}};
  for (const Path& p : paths) {
    h.push_back({92, std::to_string(p.flags | (p.polyline ? 2 : 0))});
    h = h + p.body;
    h.push_back({97, "0"});
  }
  return h + Pairs{{75, std::to_string(style)}, {76, "1"}, {98, "0"}};
}

std::vector<Point2> square(double cx, double cy, double half) {
  return {{cx - half, cy - half},
          {cx + half, cy - half},
          {cx + half, cy + half},
          {cx - half, cy + half}};
}

double solid_area(const VectorInput& in) {
  double a = 0.0;
  for (const auto& s : in.solids) {
    EXPECT_FALSE(geometry::find_polygon_problem(s));
    a += geometry::area(s);
  }
  return a;
}

TEST(DxfHatch, PolylinePathWithAnIslandIsASolidWithAHole) {
  const VectorInput in = read(drawing(
      hatch("A-WALL", {polyline_path(square(5, 5, 5)), polyline_path(square(5, 5, 1), 0)})));
  ASSERT_EQ(in.solids.size(), 1u);
  EXPECT_EQ(in.solids[0].holes.size(), 1u);
  EXPECT_NEAR(solid_area(in), 100.0 - 4.0, 1e-12);
  ASSERT_EQ(in.walls.size(), 2u);  // both loops are outlines too
  EXPECT_TRUE(in.walls[0].closed && in.walls[1].closed);
}

TEST(DxfHatch, BulgedPolylinePathIsADisc) {
  // (-1, 0) and (1, 0) with bulge 1 each: two half circles, the unit disc.
  const VectorInput in =
      read(drawing(hatch("A-WALL", {polyline_path({{-1, 0}, {1, 0}}, 1, {1.0, 1.0})})));
  const double a = solid_area(in);
  EXPECT_LE(a, kPi);
  EXPECT_GE(a, kPi - 0.01 * 2 * kPi);
}

// A stadium: the 4 x 2 rectangle with half discs of radius 1 at both ends, area 8 + pi.
TEST(DxfHatch, LineAndArcEdgesCounterClockwiseAndClockwise) {
  const Path ccw = edge_path({line_edge({0, 0}, {4, 0}), arc_edge({4, 1}, 1, 270, 90),
                              line_edge({4, 2}, {0, 2}), arc_edge({0, 1}, 1, 90, 270)});
  // The same outline run the other way: the arcs clockwise, stored as 360 - angle.
  const Path cw = edge_path({line_edge({0, 2}, {4, 2}), arc_edge({4, 1}, 1, 90, 270, false),
                             line_edge({4, 0}, {0, 0}), arc_edge({0, 1}, 1, 270, 90, false)});
  for (const Path& path : {ccw, cw}) {
    const VectorInput in = read(drawing(hatch("A-WALL", {path})));
    const double a = solid_area(in);
    EXPECT_LE(a, 8.0 + kPi + 1e-12);
    EXPECT_GE(a, 8.0 + kPi - 0.01 * 2 * kPi);
    EXPECT_TRUE(warning_with(in, "gap").empty()) << warning_with(in, "gap");
  }
}

TEST(DxfHatch, EllipseEdgeFullAndHalf) {
  // x^2 / 4 + y^2 / 0.25 = 1: area pi a b = pi; the half from 0 to 180 deg closed by
  // its diameter has pi / 2 (at 0 and 180 deg angle and parameter agree).
  const VectorInput full =
      read(drawing(hatch("A-WALL", {edge_path({ellipse_edge({0, 0}, {2, 0}, 0.25, 0, 360)})})));
  EXPECT_LE(solid_area(full), kPi * 2 * 0.5 + 1e-12);
  EXPECT_GE(solid_area(full), kPi * 2 * 0.5 - 0.01 * 9.7);
  const VectorInput half = read(drawing(hatch(
      "A-WALL",
      {edge_path({ellipse_edge({0, 0}, {2, 0}, 0.25, 0, 180), line_edge({-2, 0}, {2, 0})})})));
  EXPECT_LE(solid_area(half), kPi / 2 + 1e-12);
  EXPECT_GE(solid_area(half), kPi / 2 - 0.01 * 5);
}

TEST(DxfHatch, SplineEdgeRationalQuarterCircle) {
  // Quarter disc of radius 2: (0,0) -> (2,0), the rational quadratic arc to (0,2), back.
  const double w = std::sqrt(0.5);
  const Pairs spline = {{72, "4"}, {94, "2"}, {73, "1"}, {74, "0"}, {95, "6"}, {96, "3"},
                        {40, "0"}, {40, "0"}, {40, "0"}, {40, "1"}, {40, "1"}, {40, "1"},
                        {10, "2"}, {20, "0"}, {42, "1"}, {10, "2"}, {20, "2"}, {42, num(w)},
                        {10, "0"}, {20, "2"}, {42, "1"}};
  const VectorInput in = read(drawing(hatch(
      "A-WALL", {edge_path({line_edge({0, 0}, {2, 0}), spline, line_edge({0, 2}, {0, 0})})})));
  EXPECT_LE(solid_area(in), kPi + 1e-12);
  EXPECT_GE(solid_area(in), kPi - 0.01 * kPi);
  for (const Point2& p : in.walls.at(0).points) {
    if (p.x() > 1e-9 && p.y() > 1e-9) {
      EXPECT_NEAR(p.norm(), 2.0, 1e-12);
    }
  }
}

// Three nested squares of 10, 6 and 2 m: external, outermost and default loops.
struct StyleCase {
  std::string name;
  int style;
  double area;
  std::size_t loops;  // the loops the style fills are outlines; the others are not
};

// Readable in gtest's failure messages (instead of a byte dump).
void PrintTo(const StyleCase& c, std::ostream* os) { *os << c.name; }

class DxfHatchStyle : public ::testing::TestWithParam<StyleCase> {};

TEST_P(DxfHatchStyle, FillsTheLoopsItsStyleSelects) {
  const VectorInput in =
      read(drawing(hatch("A-WALL",
                         {polyline_path(square(0, 0, 5), 1), polyline_path(square(0, 0, 3), 16),
                          polyline_path(square(0, 0, 1), 0)},
                         GetParam().style)));
  EXPECT_NEAR(solid_area(in), GetParam().area, 1e-12);
  EXPECT_EQ(in.walls.size(), GetParam().loops);
}

INSTANTIATE_TEST_SUITE_P(Styles, DxfHatchStyle,
                         ::testing::Values(StyleCase{"normal_odd_parity", 0, 100 - 36 + 4, 3},
                                           StyleCase{"outer", 1, 100 - 36, 2},
                                           StyleCase{"ignore", 2, 100, 1}),
                         [](const auto& info) { return info.param.name; });

TEST(DxfHatch, SolidEntityCornersInDxfOrder) {
  // SOLID corners 10, 11, 12, 13 outline as 10, 11, 13, 12: here the unit square.
  const Pairs solid = {{0, "SOLID"}, {8, "S-COLS"}, {10, "0"}, {20, "0"}, {11, "1"},
                       {21, "0"},    {12, "0"},     {22, "1"}, {13, "1"}, {23, "1"}};
  const VectorInput in = read(drawing(solid));
  EXPECT_NEAR(solid_area(in), 1.0, 1e-12);
}

TEST(DxfHatch, SelfIntersectingLoopIsAnOutlineOnly) {
  const VectorInput in =
      read(drawing(hatch("A-WALL", {polyline_path({{0, 0}, {2, 2}, {2, 0}, {0, 2}})})));
  EXPECT_TRUE(in.solids.empty());
  EXPECT_EQ(in.walls.size(), 1u);
  EXPECT_NE(warning_with(in, "self-intersecting"), "");
}

TEST(DxfHatch, GapsAreClosedAndReported) {
  // The top edge stops 0.5 m short: the loop is closed by a chord along the same line.
  const Path gap = edge_path({line_edge({0, 0}, {2, 0}), line_edge({2, 0}, {2, 2}),
                              line_edge({1.5, 2}, {0, 2}), line_edge({0, 2}, {0, 0})});
  const VectorInput in = read(drawing(hatch("A-WALL", {gap})));
  EXPECT_NEAR(solid_area(in), 4.0, 1e-12);
  EXPECT_EQ(warning_with(in, "gap"), "1 HATCH boundary loops closed across a gap between edges");
}

TEST(DxfHatch, MalformedBoundaryIsSkippedAndCounted) {
  Pairs truncated = hatch("A-WALL", {edge_path({line_edge({0, 0}, {2, 0})})});
  for (auto& [code, value] : truncated)
    if (code == 93) value = "4";  // four edges announced, one present
  const VectorInput in = read(drawing(line("A-WALL", 0, 0, 1, 0) + truncated));
  EXPECT_TRUE(in.solids.empty());
  EXPECT_EQ(warning_with(in, "malformed"), "1 HATCH entities skipped: malformed boundary data");
}

TEST(DxfHatch, HatchOnIgnoredLayerOrWithEveryLayerKeptIsNoSolid) {
  const Pairs text =
      line("A-WALL", 0, 0, 10, 0) + hatch("A-FLOR-PATT", {polyline_path(square(5, 5, 5))});
  EXPECT_TRUE(read(drawing(text)).solids.empty());  // a floor finish, not a wall
  DxfConfig all;
  all.layer_policy = DxfLayerPolicy::kAll;
  const VectorInput every = read(drawing(text), all);
  EXPECT_TRUE(every.solids.empty());
  EXPECT_EQ(every.walls.size(), 2u);  // the line and the hatch outline
  DxfConfig given;
  given.layers = {"a-flor-patt"};
  EXPECT_EQ(read(drawing(text), given).solids.size(), 1u);  // the user's layers are walls
}

TEST(DxfHatch, HatchedWallsAloneSeparateRooms) {
  // A 12 x 8 shell 0.5 m thick and a 0.2 m partition, both hatched, no lines:
  // rooms 5.5 x 7 and 5.3 x 7.
  const VectorInput in = read(drawing(
      hatch("A-WALL", {polyline_path({{0, 0}, {12, 0}, {12, 8}, {0, 8}}),
                       polyline_path({{0.5, 0.5}, {11.5, 0.5}, {11.5, 7.5}, {0.5, 7.5}}, 0)}) +
      hatch("A-WALL", {polyline_path({{6, 0.5}, {6.2, 0.5}, {6.2, 7.5}, {6, 7.5}})})));
  auto regions = vector_free_regions(in, {}, "t");
  ASSERT_EQ(regions.size(), 2u);
  EXPECT_NEAR(geometry::area(regions[0]), 5.5 * 7, 1e-9);
  EXPECT_NEAR(geometry::area(regions[1]), 5.3 * 7, 1e-9);
}

}  // namespace
}  // namespace fpx::floorplan
