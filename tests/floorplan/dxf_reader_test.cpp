// DXF reader: hand-written drawings checked against analytic geometry.

#include "fpx/floorplan/dxf_reader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <string>
#include <typeinfo>
#include <utility>
#include <vector>

#include "dxf_test_util.hpp"
#include "fpx/geometry/input_error.hpp"

namespace fpx::floorplan {
namespace {

using namespace dxf_test;

double ring_area(const Polyline& pl) { return geometry::signed_area(geometry::Ring{pl.points}); }

// Largest distance from the true circle (centre c, radius r) to any chord of
// the polyline: r minus the distance of the chord's midpoint from the centre.
double max_sagitta(const Polyline& pl, const Point2& c, double r) {
  double worst = 0.0;
  const std::size_t n = pl.points.size();
  const std::size_t edges = pl.closed ? n : n - 1;
  for (std::size_t i = 0; i < edges; ++i) {
    const Point2 mid = 0.5 * (pl.points[i] + pl.points[(i + 1) % n]);
    worst = std::max(worst, r - (mid - c).norm());
  }
  return worst;
}

TEST(DxfReader, LinesKeepEndpointsAndLayers) {
  const VectorInput in = read(drawing(line("WALLS", 0, 0, 4, 0) + line("Walls2", 4, 0, 4, 3)));
  ASSERT_EQ(in.walls.size(), 2u);
  EXPECT_FALSE(in.walls[0].closed);
  EXPECT_EQ(in.walls[0].layer, "WALLS");
  EXPECT_EQ(in.walls[1].layer, "Walls2");
  EXPECT_TRUE(in.walls[1].points[0].isApprox(Point2(4, 0)));
  EXPECT_TRUE(in.walls[1].points[1].isApprox(Point2(4, 3)));
}

TEST(DxfReader, ClosedLwpolylineRectangle) {
  const VectorInput in = read(drawing({{0, "LWPOLYLINE"},
                                       {8, "A"},
                                       {90, "4"},
                                       {70, "1"},
                                       {10, "0"},
                                       {20, "0"},
                                       {10, "4"},
                                       {20, "0"},
                                       {10, "4"},
                                       {20, "3"},
                                       {10, "0"},
                                       {20, "3"}}));
  ASSERT_EQ(in.walls.size(), 1u);
  EXPECT_TRUE(in.walls[0].closed);
  EXPECT_EQ(in.walls[0].points.size(), 4u);
  EXPECT_NEAR(ring_area(in.walls[0]), 12.0, 1e-12);
}

TEST(DxfReader, LwpolylineBulgeIsASemicircleWithinTolerance) {
  // Open: (0,0) -> (2,0) with bulge 1 = tan(pi/4): a counter-clockwise half
  // circle about (1,0), passing through (1,-1).
  const VectorInput in = read(drawing({{0, "LWPOLYLINE"},
                                       {8, "A"},
                                       {90, "2"},
                                       {70, "0"},
                                       {10, "0"},
                                       {20, "0"},
                                       {42, "1"},
                                       {10, "2"},
                                       {20, "0"}}));
  ASSERT_EQ(in.walls.size(), 1u);
  const Polyline& pl = in.walls[0];
  EXPECT_FALSE(pl.closed);
  EXPECT_TRUE(pl.points.front().isApprox(Point2(0, 0)));
  EXPECT_TRUE(pl.points.back().isApprox(Point2(2, 0)));
  double min_y = 0.0;
  for (const Point2& p : pl.points) {
    EXPECT_NEAR((p - Point2(1, 0)).norm(), 1.0, 1e-12);
    EXPECT_LE(p.y(), 1e-12);  // below the chord
    min_y = std::min(min_y, p.y());
  }
  EXPECT_NEAR(min_y, -1.0, 0.01);
  EXPECT_LE(max_sagitta(pl, {1, 0}, 1.0), 0.01 + 1e-12);
  EXPECT_GT(pl.points.size(), 3u);
}

TEST(DxfReader, BulgeCentreSideForMinorAndMajorArcs) {
  // (1,0) -> (0,1) about the origin: bulge tan(90deg / 4) is the counter-
  // clockwise quarter circle; bulge -tan(270deg / 4) the clockwise three-quarter
  // circle through (0,-1) and (-1,0). Both have their centre at the origin.
  for (const double bulge : {std::tan(kPi / 8), -std::tan(3 * kPi / 8)}) {
    char b[32];
    std::snprintf(b, sizeof b, "%.17g", bulge);
    const VectorInput in = read(drawing({{0, "LWPOLYLINE"},
                                         {8, "A"},
                                         {90, "2"},
                                         {70, "0"},
                                         {10, "1"},
                                         {20, "0"},
                                         {42, b},
                                         {10, "0"},
                                         {20, "1"}}));
    ASSERT_EQ(in.walls.size(), 1u);
    double min_x = 1.0, min_y = 1.0;
    for (const Point2& p : in.walls[0].points) {
      EXPECT_NEAR(p.norm(), 1.0, 1e-12) << "bulge " << bulge;
      min_x = std::min(min_x, p.x());
      min_y = std::min(min_y, p.y());
    }
    EXPECT_LE(max_sagitta(in.walls[0], {0, 0}, 1.0), 0.01);
    if (bulge > 0) {
      EXPECT_GE(min_x, -1e-12);  // stays in the first quadrant
      EXPECT_GE(min_y, -1e-12);
    } else {
      EXPECT_NEAR(min_x, -1.0, 0.01);
      EXPECT_NEAR(min_y, -1.0, 0.01);
    }
  }
}

TEST(DxfReader, ClosingSegmentBulgeMakesAHalfDisc) {
  // Closed (0,0) -> (2,0), the closing segment (2,0) -> (0,0) bulging by 1:
  // the half disc above the x axis, area pi/2. The inscribed polygon loses at
  // most tolerance x arc length.
  const VectorInput in = read(drawing({{0, "LWPOLYLINE"},
                                       {8, "A"},
                                       {90, "2"},
                                       {70, "1"},
                                       {10, "0"},
                                       {20, "0"},
                                       {10, "2"},
                                       {20, "0"},
                                       {42, "1"}}));
  ASSERT_EQ(in.walls.size(), 1u);
  EXPECT_TRUE(in.walls[0].closed);
  const double area = ring_area(in.walls[0]);
  EXPECT_LE(area, kPi / 2);
  EXPECT_GE(area, kPi / 2 - 0.01 * kPi);
}

TEST(DxfReader, PolylineVertexSeqendWithOutwardBulge) {
  // Counter-clockwise 2 x 2 square; bulge +1 on its bottom edge (0,0) -> (2,0)
  // is a counter-clockwise half circle below that chord, outside: 4 + pi/2.
  const Pairs v = {{0, "POLYLINE"}, {8, "A"},      {66, "1"},     {10, "0"}, {20, "0"},
                   {30, "0"},       {70, "1"},     {0, "VERTEX"}, {8, "A"},  {10, "0"},
                   {20, "0"},       {42, "1"},     {0, "VERTEX"}, {8, "A"},  {10, "2"},
                   {20, "0"},       {0, "VERTEX"}, {8, "A"},      {10, "2"}, {20, "2"},
                   {0, "VERTEX"},   {8, "A"},      {10, "0"},     {20, "2"}, {0, "SEQEND"},
                   {8, "A"}};
  const VectorInput in = read(drawing(v + line("A", 10, 10, 11, 10)));
  ASSERT_EQ(in.walls.size(), 2u);
  EXPECT_TRUE(in.walls[0].closed);
  const double area = ring_area(in.walls[0]);
  EXPECT_LE(area, 4 + kPi / 2);
  EXPECT_GE(area, 4 + kPi / 2 - 0.01 * kPi);
  EXPECT_FALSE(in.walls[1].closed);  // the entity after SEQEND is read normally
}

TEST(DxfReader, ArcCounterClockwiseAcrossZero) {
  // Centre (1,2), r = 3, from 270 deg through 0 to 90 deg: the right half.
  const VectorInput in = read(drawing(
      {{0, "ARC"}, {8, "A"}, {10, "1"}, {20, "2"}, {30, "0"}, {40, "3"}, {50, "270"}, {51, "90"}}));
  ASSERT_EQ(in.walls.size(), 1u);
  const Polyline& pl = in.walls[0];
  EXPECT_TRUE(pl.points.front().isApprox(Point2(1, -1), 1e-12));
  EXPECT_TRUE(pl.points.back().isApprox(Point2(1, 5), 1e-12));
  for (const Point2& p : pl.points) {
    EXPECT_NEAR((p - Point2(1, 2)).norm(), 3.0, 1e-12);
    EXPECT_GE(p.x(), 1.0 - 1e-12);
  }
  EXPECT_LE(max_sagitta(pl, {1, 2}, 3.0), 0.01);
}

TEST(DxfReader, CircleChordsAreWithinToleranceAndMinimal) {
  for (const double tol : {0.01, 0.001}) {
    DxfConfig config;
    config.chord_tolerance_m = tol;
    const VectorInput in =
        read(drawing({{0, "CIRCLE"}, {8, "C"}, {10, "5"}, {20, "5"}, {40, "2"}}), config);
    ASSERT_EQ(in.walls.size(), 1u);
    const Polyline& pl = in.walls[0];
    EXPECT_TRUE(pl.closed);
    const auto n = static_cast<double>(pl.points.size());
    EXPECT_LE(max_sagitta(pl, {5, 5}, 2.0), tol + 1e-12);
    // One chord fewer would break the tolerance: sagitta of a regular (n-1)-gon.
    EXPECT_GT(2.0 * (1.0 - std::cos(kPi / (n - 1))), tol);
    EXPECT_NEAR(ring_area(pl), n / 2 * 4.0 * std::sin(2 * kPi / n), 1e-9);  // regular n-gon
  }
}

TEST(DxfReader, EllipseFull) {
  // Centre (0,0), major axis (2,0), ratio 0.5: x^2/4 + y^2 = 1.
  const VectorInput in = read(drawing({{0, "ELLIPSE"},
                                       {8, "E"},
                                       {10, "0"},
                                       {20, "0"},
                                       {30, "0"},
                                       {11, "2"},
                                       {21, "0"},
                                       {31, "0"},
                                       {40, "0.5"},
                                       {41, "0"},
                                       {42, "6.283185307179586"}}));
  ASSERT_EQ(in.walls.size(), 1u);
  EXPECT_TRUE(in.walls[0].closed);
  for (const Point2& p : in.walls[0].points)
    EXPECT_NEAR(p.x() * p.x() / 4 + p.y() * p.y(), 1.0, 1e-12);
  EXPECT_NEAR(ring_area(in.walls[0]), kPi * 2 * 1, 2 * kPi * 2 * 0.01);
}

TEST(DxfReader, LayerFilterIsCaseInsensitive) {
  DxfConfig config;
  config.layers = {"walls"};
  const VectorInput in = read(drawing(line("WALLS", 0, 0, 1, 0) + line("FURNITURE", 0, 0, 0, 1) +
                                      line("Walls", 2, 2, 3, 3)),
                              config);
  ASSERT_EQ(in.walls.size(), 2u);
  for (const Polyline& pl : in.walls) EXPECT_NE(pl.layer, "FURNITURE");
}

TEST(DxfReader, InsunitsMillimetresScalesAndToleranceIsInMetres) {
  const VectorInput in = read(drawing(
      line("W", 0, 0, 5000, 0) + Pairs{{0, "CIRCLE"}, {8, "W"}, {10, "0"}, {20, "0"}, {40, "1000"}},
      4));
  ASSERT_EQ(in.walls.size(), 2u);
  EXPECT_TRUE(in.walls[0].points[1].isApprox(Point2(5, 0)));
  EXPECT_NE(in.units_note.find("$INSUNITS=4 (mm)"), std::string::npos) << in.units_note;
  const Polyline& circle = in.walls[1];
  for (const Point2& p : circle.points) EXPECT_NEAR(p.norm(), 1.0, 1e-12);
  const double sag = max_sagitta(circle, {0, 0}, 1.0);
  EXPECT_LE(sag, 0.01);
  EXPECT_GT(sag, 0.0025);  // not discretized to 0.01 mm
}

TEST(DxfReader, UnitOverridesBeatTheHeader) {
  const std::string text = drawing(line("W", 0, 0, 100, 0), 4);
  DxfConfig by_name;
  by_name.units = "cm";
  EXPECT_NEAR(read(text, by_name).walls[0].points[1].x(), 1.0, 1e-12);
  DxfConfig by_scale;
  by_scale.unit_scale = 0.3048;
  by_scale.units = "cm";  // unit_scale wins
  EXPECT_NEAR(read(text, by_scale).walls[0].points[1].x(), 30.48, 1e-9);
  DxfConfig inches;
  inches.units = "in";
  EXPECT_NEAR(read(text, inches).walls[0].points[1].x(), 2.54, 1e-12);
}

TEST(DxfReader, UnitlessDefaultsToMetresAndSaysSo) {
  const VectorInput none = read(drawing(line("W", 0, 0, 7, 0)));
  EXPECT_NEAR(none.walls[0].points[1].x(), 7.0, 1e-12);
  EXPECT_NE(none.units_note.find("unitless"), std::string::npos) << none.units_note;
  EXPECT_NE(none.units_note.find("assuming 1 m"), std::string::npos) << none.units_note;
  const VectorInput zero = read(drawing(line("W", 0, 0, 7, 0), 0));
  EXPECT_NE(zero.units_note.find("$INSUNITS=0"), std::string::npos) << zero.units_note;
  const VectorInput feet = read(drawing(line("W", 0, 0, 10, 0), 2));
  EXPECT_NEAR(feet.walls[0].points[1].x(), 3.048, 1e-12);
}

TEST(DxfReader, InsertExpandsBlockWithScaleRotationAndLayerInheritance) {
  const Pairs blocks =
      Pairs{{0, "BLOCK"}, {8, "0"}, {2, "Door"}, {70, "0"}, {10, "1"}, {20, "0"}, {30, "0"}} +
      line("0", 1, 0, 2, 0) + line("FIXED", 1, 0, 1, 1) + Pairs{{0, "ENDBLK"}, {8, "0"}};
  // Insert at (10,5), scale 2, rotated 90 deg: block point p -> (10,5) + R90 * 2 (p - (1,0)).
  const Pairs insert = {{0, "INSERT"}, {8, "DOORS"}, {2, "DOOR"}, {10, "10"}, {20, "5"},
                        {30, "0"},     {41, "2"},    {42, "2"},   {50, "90"}};
  const VectorInput in = read(drawing(insert, -1, blocks));
  ASSERT_EQ(in.walls.size(), 2u);
  EXPECT_EQ(in.walls[0].layer, "DOORS");  // layer 0 inside a block takes the INSERT's layer
  EXPECT_EQ(in.walls[1].layer, "FIXED");
  EXPECT_TRUE(in.walls[0].points[0].isApprox(Point2(10, 5), 1e-12));
  EXPECT_NEAR(in.walls[0].points[1].x(), 10.0, 1e-12);
  EXPECT_NEAR(in.walls[0].points[1].y(), 7.0, 1e-12);
  EXPECT_NEAR(in.walls[1].points[1].x(), 8.0, 1e-12);  // (1,1) -> (10,5) + R90 (0,2)
  EXPECT_NEAR(in.walls[1].points[1].y(), 5.0, 1e-12);
}

TEST(DxfReader, MirroredExtrusionFlipsObjectX) {
  // Extrusion (0,0,-1): the arbitrary-axis algorithm gives Ax = (-1,0,0), so an
  // OCS centre (1,0) is the world point (-1,0).
  const VectorInput in = read(drawing({{0, "CIRCLE"},
                                       {8, "A"},
                                       {10, "1"},
                                       {20, "0"},
                                       {40, "0.5"},
                                       {210, "0"},
                                       {220, "0"},
                                       {230, "-1"}}));
  ASSERT_EQ(in.walls.size(), 1u);
  Point2 mean = Point2::Zero();
  for (const Point2& p : in.walls[0].points) mean += p;
  mean /= static_cast<double>(in.walls[0].points.size());
  EXPECT_NEAR(mean.x(), -1.0, 1e-9);
  EXPECT_NEAR(mean.y(), 0.0, 1e-9);
}

TEST(DxfReader, StartPointAndPaperSpace) {
  const Pairs start = {{0, "POINT"}, {8, "FPX_START"}, {10, "1.5"}, {20, "2.5"}, {30, "0"}};
  const Pairs paper = {{0, "LINE"}, {67, "1"}, {8, "W"}, {10, "0"},
                       {20, "0"},   {11, "9"}, {21, "9"}};
  const VectorInput in = read(drawing(line("W", 0, 0, 1, 0) + start + paper));
  ASSERT_TRUE(in.start.has_value());
  EXPECT_TRUE(in.start->isApprox(Point2(1.5, 2.5)));
  EXPECT_EQ(in.walls.size(), 1u);  // the paper-space line is not part of the building
}

TEST(DxfReader, IgnoredEntitiesAreReported) {
  const Pairs text = {{0, "TEXT"}, {8, "W"}, {10, "0"}, {20, "0"}, {40, "1"}, {1, "Kitchen"}};
  const Pairs mtext = {{0, "MTEXT"}, {8, "W"}, {10, "0"}, {20, "0"}, {1, "Hall"}};
  const Pairs dimension = {{0, "DIMENSION"}, {8, "DIMS"}, {10, "0"}, {20, "0"}};
  const VectorInput in =
      read(drawing(line("W", 0, 0, 1, 0) + text + text + mtext + dimension + dimension + text));
  EXPECT_EQ(warning_with(in, "ignored: "), "ignored: 3 TEXT, 2 DIMENSION, 1 MTEXT");
}

TEST(DxfReader, CrLfLineEndingsAndComments) {
  std::string text = "999\nwritten by hand\n" + drawing(line("W", 0, 0, 3, 0));
  std::string crlf;
  for (char c : text) crlf += (c == '\n') ? std::string("\r\n") : std::string(1, c);
  const VectorInput in = read(crlf);
  ASSERT_EQ(in.walls.size(), 1u);
  EXPECT_NEAR(in.walls[0].points[1].x(), 3.0, 1e-12);
}

TEST(DxfReader, Release2013StyleFileWithPaddedCodesAndTables) {
  // Shaped like AutoCAD/ezdxf output: right-aligned group codes, handles (5),
  // owners (330), subclass markers (100), empty values, TABLES and
  // *Model_Space blocks that must not be drawn by themselves.
  const std::string text =
      "  0\nSECTION\n  2\nHEADER\n  9\n$ACADVER\n  1\nAC1027\n  9\n$DIMBLK\n  1\n\n"
      "  9\n$EXTMIN\n 10\n0.0\n 20\n0.0\n 30\n0.0\n  9\n$INSUNITS\n 70\n     5\n  0\nENDSEC\n"
      "  0\nSECTION\n  2\nTABLES\n  0\nTABLE\n  2\nLAYER\n  5\n1\n 70\n     1\n  0\nLAYER\n"
      "  2\nWALLS\n 70\n     0\n 62\n     7\n  0\nENDTAB\n  0\nENDSEC\n"
      "  0\nSECTION\n  2\nBLOCKS\n  0\nBLOCK\n  5\n18\n330\n17\n100\nAcDbEntity\n  8\n0\n"
      "100\nAcDbBlockBegin\n  2\n*Model_Space\n 70\n     0\n 10\n0.0\n 20\n0.0\n 30\n0.0\n"
      "  3\n*Model_Space\n  1\n\n  0\nENDBLK\n  5\n19\n330\n17\n100\nAcDbEntity\n  8\n0\n"
      "100\nAcDbBlockEnd\n  0\nENDSEC\n"
      "  0\nSECTION\n  2\nENTITIES\n  0\nLINE\n  5\n61\n330\n17\n100\nAcDbEntity\n  8\nWALLS\n"
      "100\nAcDbLine\n 10\n100.0\n 20\n0.0\n 30\n0.0\n 11\n500.0\n 21\n0.0\n 31\n0.0\n"
      "  0\nARC\n  5\n64\n330\n17\n100\nAcDbEntity\n  8\nWALLS\n100\nAcDbCircle\n 10\n0.0\n"
      " 20\n0.0\n 30\n0.0\n 40\n100.0\n100\nAcDbArc\n 50\n0.0\n 51\n90.0\n"
      "  0\nLWPOLYLINE\n  5\n65\n100\nAcDbEntity\n  8\nWALLS\n100\nAcDbPolyline\n 90\n        2\n"
      " 70\n     0\n 43\n0.0\n 10\n0.0\n 20\n100.0\n 10\n+1.5E+02\n 20\n100.0\n"
      "  0\nENDSEC\n  0\nSECTION\n  2\nOBJECTS\n  0\nDICTIONARY\n  5\nA\n  0\nENDSEC\n  0\nEOF\n";
  const VectorInput in = read(text);
  ASSERT_EQ(in.walls.size(), 3u);
  EXPECT_TRUE(in.walls[0].points[1].isApprox(Point2(5.0, 0.0)));  // cm
  EXPECT_TRUE(in.walls[1].points.front().isApprox(Point2(1.0, 0.0), 1e-12));
  EXPECT_TRUE(in.walls[1].points.back().isApprox(Point2(0.0, 1.0), 1e-12));
  EXPECT_NEAR(in.walls[2].points[1].x(), 1.5, 1e-12);
  ASSERT_EQ(in.warnings.size(), 1u);  // only which layers hold the walls
  EXPECT_EQ(in.warnings[0], "wall layers by name: WALLS");
}

TEST(DxfReader, RandomCorruptionOnlyEverThrowsInputError) {
  // Seeded mutations of a valid drawing (changed, dropped, duplicated lines):
  // the reader either succeeds or reports an InputError, never anything else.
  const std::string base = drawing(
      line("W", 0, 0, 4, 0) +
          Pairs{{0, "LWPOLYLINE"},
                {8, "W"},
                {90, "3"},
                {70, "1"},
                {10, "0"},
                {20, "0"},
                {42, "0.5"},
                {10, "4"},
                {20, "0"},
                {10, "4"},
                {20, "3"},
                {42, "-2"}} +
          Pairs{{0, "INSERT"},
                {8, "W"},
                {2, "B"},
                {10, "1"},
                {20, "1"},
                {70, "2"},
                {71, "2"},
                {44, "5"},
                {45, "5"}},
      4,
      Pairs{{0, "BLOCK"}, {2, "B"}, {10, "0"}, {20, "0"}} + line("0", 0, 0, 1, 1) +
          Pairs{{0, "ARC"}, {8, "0"}, {10, "0"}, {20, "0"}, {40, "1"}, {50, "10"}, {51, "5"}} +
          Pairs{{0, "ENDBLK"}});
  std::vector<std::string> lines;
  for (std::size_t pos = 0; pos < base.size();) {
    const std::size_t end = base.find('\n', pos);
    lines.push_back(base.substr(pos, end - pos));
    pos = end + 1;
  }
  const std::vector<std::string> junk = {"0", "SEQEND", "VERTEX", "10", "-1e308", "abc",
                                         "",  "ENDSEC", "1e-300", "42", "999999", "POLYLINE"};
  std::mt19937_64 rng(12345);
  int accepted = 0;
  for (int trial = 0; trial < 400; ++trial) {
    std::vector<std::string> mutated = lines;
    for (int k = 0; k < 3; ++k) {
      const std::size_t i = rng() % mutated.size();
      switch (rng() % 3) {
        case 0:
          mutated[i] = junk[rng() % junk.size()];
          break;
        case 1:
          mutated.erase(mutated.begin() + static_cast<long>(i));
          break;
        default:
          mutated.insert(mutated.begin() + static_cast<long>(i), mutated[i]);
          break;
      }
    }
    std::string text;
    for (const std::string& l : mutated) text += l + "\n";
    try {
      parse_dxf(text, "fuzz.dxf");
      ++accepted;
    } catch (const geometry::InputError&) {
    } catch (const std::exception& e) {
      ADD_FAILURE() << "trial " << trial << ": " << typeid(e).name() << ": " << e.what();
    }
  }
  EXPECT_GT(accepted, 0);
}

TEST(DxfReader, ApartmentAsset) {
  const fs::path path = fs::path(FPX_SOURCE_DIR) / "assets/plans/apartment.dxf";
  DxfConfig every_layer;
  every_layer.layer_policy = DxfLayerPolicy::kAll;
  const VectorInput all = read_dxf(path.string(), every_layer);
  EXPECT_NE(all.units_note.find("mm"), std::string::npos);
  ASSERT_TRUE(all.start.has_value());
  EXPECT_TRUE(all.start->isApprox(Point2(2.0, 2.5)));
  EXPECT_EQ(all.walls.size(), 5u);                 // + the table on A-FURN
  const VectorInput in = read_dxf(path.string());  // A-WALL by the layer standard
  ASSERT_EQ(in.walls.size(), 4u);
  EXPECT_EQ(in.warnings.at(0), "wall layers by AIA/NCS: A-WALL (ignored: A-FURN (1))");
  // Shell: 9 m x 5 m plus the circular segment of the bowed east wall (chord
  // c = 5 m, bulge b = 0.2: theta = 4 atan b, R = c (1 + b^2) / (4 b), segment
  // area R^2 (theta - sin theta) / 2), less at most tolerance x arc length.
  const double b = 0.2, c = 5.0, theta = 4 * std::atan(b), R = c * (1 + b * b) / (4 * b);
  const double exact = 45.0 + R * R * (theta - std::sin(theta)) / 2;
  EXPECT_TRUE(in.walls[0].closed);
  const double area = ring_area(in.walls[0]);
  EXPECT_LE(area, exact + 1e-9);
  EXPECT_GE(area, exact - 0.01 * R * theta);
  EXPECT_GT(area, 46.5);
  // Partition x = 4.5 m with a 0.9 m door gap between the two LINEs.
  const double gap = (in.walls[2].points[0] - in.walls[1].points[1]).norm();
  EXPECT_NEAR(gap, 0.9, 1e-9);
  EXPECT_TRUE(in.walls[3].closed);  // the column
}

// ---- errors ----

TEST(DxfReaderErrors, UnreadableFile) {
  EXPECT_THROW(read_dxf("/nonexistent/dir/plan.dxf"), geometry::InputError);
}

TEST(DxfReaderErrors, NotADxf) {
  EXPECT_NE(read_error("hello world\nthis is text\n").find("not a DXF"), std::string::npos);
  EXPECT_NE(read_error("AutoCAD Binary DXF\r\n\x1a").find("binary DXF"), std::string::npos);
}

TEST(DxfReaderErrors, NoEntitiesSection) {
  const std::string header = dxf_text(
      {{0, "SECTION"}, {2, "HEADER"}, {9, "$INSUNITS"}, {70, "4"}, {0, "ENDSEC"}, {0, "EOF"}});
  EXPECT_NE(read_error(header).find("no ENTITIES section"), std::string::npos);
}

TEST(DxfReaderErrors, MalformedGroupCode) {
  std::string text = drawing(line("W", 0, 0, 1, 0));
  text.replace(text.find("\n10\n"), 4, "\nx10\n");
  const std::string what = read_error(text);
  EXPECT_NE(what.find("group code expected"), std::string::npos) << what;
  EXPECT_NE(what.find("line "), std::string::npos) << what;
}

TEST(DxfReaderErrors, TruncatedPair) {
  std::string text = drawing(line("W", 0, 0, 1, 0));
  text = text.substr(0, text.find("\n11\n") + 4);  // code 11 without its value
  EXPECT_NE(read_error(text).find("no value line"), std::string::npos);
}

TEST(DxfReaderErrors, NonNumericValue) {
  const std::string what =
      read_error(drawing({{0, "LINE"}, {8, "W"}, {10, "1.5m"}, {20, "0"}, {11, "1"}, {21, "1"}}));
  EXPECT_NE(what.find("number expected"), std::string::npos) << what;
}

TEST(DxfReaderErrors, NanAndInfCoordinates) {
  for (const char* bad : {"nan", "inf", "-Infinity"}) {
    const std::string what =
        read_error(drawing({{0, "LINE"}, {8, "W"}, {10, "0"}, {20, bad}, {11, "1"}, {21, "1"}}));
    EXPECT_NE(what.find("non-finite"), std::string::npos) << bad << ": " << what;
  }
}

TEST(DxfReaderErrors, NoWallsAfterLayerFilterNamesTheLayers) {
  DxfConfig config;
  config.layers = {"A-WALL"};
  const std::string what =
      read_error(drawing(line("WALLS", 0, 0, 1, 0) + line("DOORS", 0, 0, 0, 1)), config);
  EXPECT_NE(what.find("no walls"), std::string::npos) << what;
  EXPECT_NE(what.find("A-WALL"), std::string::npos) << what;
  EXPECT_NE(what.find("WALLS (1)"), std::string::npos) << what;
  EXPECT_NE(what.find("DOORS (1)"), std::string::npos) << what;
}

TEST(DxfReaderErrors, EmptyEntities) {
  EXPECT_NE(read_error(drawing({})).find("no walls"), std::string::npos);
}

TEST(DxfReaderErrors, UndefinedInsunitsCode) {
  EXPECT_NE(read_error(drawing(line("W", 0, 0, 1, 0), 99)).find("$INSUNITS=99"), std::string::npos);
}

TEST(DxfReaderErrors, UnknownUnitsName) {
  DxfConfig config;
  config.units = "furlong";
  EXPECT_NE(read_error(drawing(line("W", 0, 0, 1, 0)), config).find("unknown units"),
            std::string::npos);
}

TEST(DxfReaderErrors, SelfInsertingBlock) {
  const Pairs blocks = {{0, "BLOCK"}, {2, "LOOP"}, {10, "0"}, {20, "0"},    {0, "LINE"},   {8, "0"},
                        {10, "0"},    {20, "0"},   {11, "1"}, {21, "0"},    {0, "INSERT"}, {8, "0"},
                        {2, "LOOP"},  {10, "1"},   {20, "0"}, {0, "ENDBLK"}};
  const std::string what =
      read_error(drawing({{0, "INSERT"}, {8, "W"}, {2, "LOOP"}, {10, "0"}, {20, "0"}}, -1, blocks));
  EXPECT_NE(what.find("nesting deeper"), std::string::npos) << what;
}

TEST(DxfReaderErrors, UnclosedSection) {
  const std::string text = dxf_text({{0, "SECTION"},
                                     {2, "HEADER"},
                                     {9, "$INSUNITS"},
                                     {70, "4"},
                                     {0, "SECTION"},
                                     {2, "ENTITIES"},
                                     {0, "ENDSEC"},
                                     {0, "EOF"}});
  EXPECT_NE(read_error(text).find("not closed"), std::string::npos);
}

}  // namespace
}  // namespace fpx::floorplan
