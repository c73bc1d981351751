// INSERT and MINSERT placement checked against the DXF definition, computed
// here with explicit sines and cosines: a block point p lands at
//   insertion + R(rotation) (S (p - base) + (column * column_spacing, row * row_spacing))
// in the INSERT's object coordinate system, nested blocks from the inside out.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "dxf_test_util.hpp"
#include "fpx/floorplan/dxf_reader.hpp"

namespace fpx::floorplan {
namespace {

using namespace dxf_test;

struct Placement {
  Point2 insertion{0, 0};
  double degrees = 0.0;
  double sx = 1.0, sy = 1.0;
  Point2 base{0, 0};
};

Point2 place(const Point2& p, const Placement& t, const Point2& array = {0, 0}) {
  const double a = t.degrees * kPi / 180.0, c = std::cos(a), s = std::sin(a);
  const double x = t.sx * (p.x() - t.base.x()) + array.x();
  const double y = t.sy * (p.y() - t.base.y()) + array.y();
  return {t.insertion.x() + c * x - s * y, t.insertion.y() + s * x + c * y};
}

// The arbitrary-axis algorithm for N = (0, 0, -1): Ax = (-1, 0, 0), Ay = (0, 1, 0).
Point2 mirror_x(const Point2& p) { return {-p.x(), p.y()}; }

Pairs block(const std::string& name, const Point2& base, const Pairs& entities) {
  return Pairs{{0, "BLOCK"},        {8, "0"}, {2, name}, {70, "0"}, {10, num(base.x())},
               {20, num(base.y())}, {30, "0"}} +
         entities + Pairs{{0, "ENDBLK"}, {8, "0"}};
}

Pairs insert(const std::string& layer, const std::string& name, const Placement& t,
             const Pairs& extra = {}) {
  return Pairs{{0, "INSERT"},
               {8, layer},
               {2, name},
               {10, num(t.insertion.x())},
               {20, num(t.insertion.y())},
               {30, "0"},
               {41, num(t.sx)},
               {42, num(t.sy)},
               {50, num(t.degrees)}} +
         extra;
}

const Pairs kMinusZ = {{210, "0"}, {220, "0"}, {230, "-1"}};

void expect_segment(const Polyline& pl, const Point2& a, const Point2& b) {
  ASSERT_EQ(pl.points.size(), 2u);
  EXPECT_NEAR((pl.points[0] - a).norm(), 0.0, 1e-12) << pl.points[0].transpose();
  EXPECT_NEAR((pl.points[1] - b).norm(), 0.0, 1e-12) << pl.points[1].transpose();
}

TEST(DxfBlocks, NestedRotationNonUniformScaleAndBasePoints) {
  // INNER (base (1, 2)) holds an L; OUTER (base (-1, 0.5)) inserts INNER rotated by
  // 30 deg and scaled (2, 0.5); the drawing inserts OUTER mirrored and stretched.
  const Placement inner{{2, 1}, 30.0, 2.0, 0.5, {1, 2}};
  const Placement outer{{10, 20}, -45.0, -1.0, 3.0, {-1, 0.5}};
  const Pairs blocks = block("INNER", {1, 2}, line("0", 1, 2, 3, 2) + line("0", 1, 2, 1, 5)) +
                       block("OUTER", {-1, 0.5}, insert("0", "INNER", inner));
  const VectorInput in = read(drawing(insert("A-WALL", "OUTER", outer), 6, blocks));
  ASSERT_EQ(in.walls.size(), 2u);
  const auto world = [&](double x, double y) { return place(place({x, y}, inner), outer); };
  expect_segment(in.walls[0], world(1, 2), world(3, 2));
  expect_segment(in.walls[1], world(1, 2), world(1, 5));
  EXPECT_EQ(in.walls[0].layer, "A-WALL");  // layer 0 takes the outermost INSERT's layer
}

TEST(DxfBlocks, ExtrusionMinusZMirrorsTheBlock) {
  const Placement t{{3, 4}, 90.0, 1.0, 1.0, {0.5, 0}};
  const Pairs blocks = block("B", {0.5, 0}, line("0", 0.5, 0, 2.5, 0) + line("0", 0.5, 0, 0.5, 1));
  const VectorInput in = read(drawing(insert("A-WALL", "B", t, kMinusZ), 6, blocks));
  ASSERT_EQ(in.walls.size(), 2u);
  expect_segment(in.walls[0], mirror_x(place({0.5, 0}, t)), mirror_x(place({2.5, 0}, t)));
  expect_segment(in.walls[1], mirror_x(place({0.5, 0}, t)), mirror_x(place({0.5, 1}, t)));
}

TEST(DxfBlocks, NestedExtrusionsCompose) {
  // Both INSERTs mirrored by their extrusion: the world sees mirror(outer(mirror(inner(p)))).
  const Placement inner{{1, 1}, 20.0, 1.0, 2.0, {0, 0}};
  const Placement outer{{-5, 2}, 70.0, 1.5, 1.5, {0, 0}};
  const Pairs blocks = block("IN", {0, 0}, line("0", 0, 0, 1, 0)) +
                       block("OUT", {0, 0}, insert("0", "IN", inner, kMinusZ));
  const VectorInput in = read(drawing(insert("A-WALL", "OUT", outer, kMinusZ), 6, blocks));
  ASSERT_EQ(in.walls.size(), 1u);
  const auto world = [&](double x, double y) {
    return mirror_x(place(mirror_x(place({x, y}, inner)), outer));
  };
  expect_segment(in.walls[0], world(0, 0), world(1, 0));
}

TEST(DxfBlocks, MinsertRowsAndColumnsAreRotatedButNotScaled) {
  const Placement t{{10, 0}, 90.0, 2.0, 2.0, {1, 1}};
  const Pairs array = {{70, "3"}, {71, "2"}, {44, "5"}, {45, "7"}};
  const VectorInput in =
      read(drawing(insert("A-WALL", "B", t, array), 6, block("B", {1, 1}, line("0", 1, 1, 2, 1))));
  ASSERT_EQ(in.walls.size(), 6u);
  std::size_t i = 0;
  for (int row = 0; row < 2; ++row) {
    for (int column = 0; column < 3; ++column, ++i) {
      const Point2 offset(5.0 * column, 7.0 * row);
      SCOPED_TRACE("row " + std::to_string(row) + " column " + std::to_string(column));
      expect_segment(in.walls[i], place({1, 1}, t, offset), place({2, 1}, t, offset));
    }
  }
}

TEST(DxfBlocks, CircleInAStretchedBlockIsAnEllipseWithinTolerance) {
  // A unit circle stretched 3 x 1: x^2 / 9 + y^2 = 1, area 3 pi; the inscribed
  // polygon loses at most the tolerance times the perimeter (< 13.4 m).
  const Placement t{{0, 0}, 0.0, 3.0, 1.0, {0, 0}};
  const Pairs circle = {{0, "CIRCLE"}, {8, "0"}, {10, "0"}, {20, "0"}, {40, "1"}};
  const VectorInput in = read(drawing(insert("A-WALL", "C", t), 6, block("C", {0, 0}, circle)));
  ASSERT_EQ(in.walls.size(), 1u);
  for (const Point2& p : in.walls[0].points)
    EXPECT_NEAR(p.x() * p.x() / 9.0 + p.y() * p.y(), 1.0, 1e-12);
  const double area = geometry::signed_area(geometry::Ring{in.walls[0].points});
  EXPECT_LE(area, 3.0 * kPi);
  EXPECT_GE(area, 3.0 * kPi - 0.01 * 13.4);
}

TEST(DxfBlocks, ArcInAMirroredBlockKeepsItsEnds) {
  // ARC about (1, 0), radius 1, from 0 to 90 deg: (2, 0) to (1, 1); mirrored by x scale -1.
  const Placement t{{5, 5}, 0.0, -1.0, 1.0, {0, 0}};
  const Pairs arc = {{0, "ARC"}, {8, "0"}, {10, "1"}, {20, "0"}, {40, "1"}, {50, "0"}, {51, "90"}};
  const VectorInput in = read(drawing(insert("A-WALL", "A", t), 6, block("A", {0, 0}, arc)));
  ASSERT_EQ(in.walls.size(), 1u);
  const Polyline& pl = in.walls[0];
  EXPECT_NEAR((pl.points.front() - place({2, 0}, t)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((pl.points.back() - place({1, 1}, t)).norm(), 0.0, 1e-12);
  for (const Point2& p : pl.points) EXPECT_NEAR((p - place({1, 0}, t)).norm(), 1.0, 1e-12);
}

TEST(DxfBlocks, EntitiesKeepTheirOwnLayersInsideBlocks) {
  // A door block inserted on A-WALL: its leaf on A-DOOR stays a door (not a wall).
  const Pairs blocks = block("INNER", {0, 0}, line("0", 0, 0, 4, 0) + line("A-DOOR", 0, 0, 0, 1)) +
                       block("OUTER", {0, 0}, insert("0", "INNER", {}));
  const VectorInput in = read(drawing(insert("A-WALL", "OUTER", {}), 6, blocks));
  ASSERT_EQ(in.walls.size(), 1u);
  EXPECT_EQ(in.walls[0].layer, "A-WALL");
  EXPECT_NE(in.warnings.at(0).find("A-DOOR (1)"), std::string::npos) << in.warnings.at(0);
}

TEST(DxfBlocks, UndefinedAndExternalBlocksAreCountedNotFatal) {
  const Pairs blocks = {{0, "BLOCK"}, {2, "SITE"}, {70, "4"}, {10, "0"}, {20, "0"}, {0, "ENDBLK"}};
  const VectorInput in =
      read(drawing(line("A-WALL", 0, 0, 1, 0) + insert("A-WALL", "XREF1", {}) +
                       insert("A-WALL", "XREF1", {}) + insert("A-WALL", "SITE", {}),
                   6, blocks));
  EXPECT_EQ(warning_with(in, "undefined"), "ignored: 2 INSERT of undefined blocks: XREF1 (2)");
  EXPECT_NE(warning_with(in, "external reference block 'SITE'"), "");
}

}  // namespace
}  // namespace fpx::floorplan
