// fpx tsp and fpx route at the command line: tours are permutations whose
// reported length is the TSPLIB length, and the bad inputs of the coverage
// issue (a tour that is not a permutation, a start inside a wall, a plan with
// no free space) exit 2 with one line and write nothing.

#include <gtest/gtest.h>

#include <regex>
#include <set>
#include <sstream>

#include "cli/cli_runner.hpp"

namespace fpx::test {
namespace {

// Eight points on the boundary of a 30 x 40 rectangle (corners and edge
// midpoints): the optimal tour runs around it, length 2 * (30 + 40) = 140.
const char* kRectangle =
    "NAME : rect8\nTYPE : TSP\nDIMENSION : 8\nEDGE_WEIGHT_TYPE : EUC_2D\nNODE_COORD_SECTION\n"
    "1 0 0\n2 30 40\n3 15 0\n4 0 40\n5 30 0\n6 15 40\n7 0 20\n8 30 20\nEOF\n";

std::string tour(const std::string& ids, int dimension = 8) {
  return "NAME : t\nTYPE : TOUR\nDIMENSION : " + std::to_string(dimension) + "\nTOUR_SECTION\n" +
         ids + "\n-1\nEOF\n";
}

TEST(TspCli, SolvesToTheOptimumAndWritesAPermutation) {
  TempDir dir("tsp_solve");
  dir.write("rect.tsp", kRectangle);
  const CommandResult r = run_fpx("tsp rect.tsp --seed 3 -o rect.tour", dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("length 140\n"), std::string::npos) << r.out;
  // The TOUR_SECTION holds each of 1..8 once.
  std::istringstream in(read_text(dir.path() / "rect.tour"));
  std::string line;
  while (std::getline(in, line) && line != "TOUR_SECTION") {
  }
  std::multiset<int> ids;
  for (int id; in >> id && id != -1;) ids.insert(id);
  EXPECT_EQ(ids, (std::multiset<int>{1, 2, 3, 4, 5, 6, 7, 8}));
  // Evaluating the written tour gives the printed length.
  const CommandResult check = run_fpx("tsp rect.tsp --tour rect.tour", dir.path());
  ASSERT_EQ(check.status, 0) << check.err;
  EXPECT_EQ(check.out, "length 140\n");
}

TEST(TspCli, EvaluatesAGivenTourWithTsplibRounding) {
  TempDir dir("tsp_eval");
  dir.write("rect.tsp", kRectangle);
  // 1 -> 2 -> 3 -> 4 -> ... criss-crosses: hand sum of nint(EUC_2D) lengths
  // 1-2 50, 2-3 nint(42.72)=43, 3-4 nint(42.72)=43, 4-5 50, 5-6 43, 6-7 nint(25)=25,
  // 7-8 30, 8-1 nint(36.06)=36: 320.
  dir.write("zigzag.tour", tour("1\n2\n3\n4\n5\n6\n7\n8"));
  const CommandResult r = run_fpx("tsp rect.tsp --tour zigzag.tour", dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "length 320\n");
}

TEST(TspCli, ToursThatAreNotPermutationsExitTwo) {
  TempDir dir("tsp_bad");
  dir.write("rect.tsp", kRectangle);
  dir.write("repeat.tour", tour("1\n2\n3\n4\n5\n6\n7\n7"));
  dir.write("zero.tour", tour("0\n2\n3\n4\n5\n6\n7\n8"));
  dir.write("short.tour", tour("1\n2\n3\n4\n5\n6\n7", 7));
  dir.write("words.tour", tour("1\n2\nthree\n4\n5\n6\n7\n8"));
  expect_one_line_error(run_fpx("tsp rect.tsp --tour repeat.tour", dir.path()),
                        "not a permutation");
  expect_one_line_error(run_fpx("tsp rect.tsp --tour zero.tour", dir.path()), "zero.tour");
  expect_one_line_error(run_fpx("tsp rect.tsp --tour short.tour", dir.path()),
                        "tour has 7 nodes, the instance 8");
  expect_one_line_error(run_fpx("tsp rect.tsp --tour words.tour", dir.path()), "words.tour");
}

// A 4 m x 3 m room as a bare PGM at 0.1 m: one-cell wall, free inside.
std::string room_pgm(unsigned char fill) {
  const int w = 40, h = 30;
  std::string s = "P5\n40 30\n255\n";
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) s += char(x == 0 || y == 0 || x == w - 1 || y == h - 1 ? 0 : fill);
  return s;
}

TEST(RouteCli, StartInsideAWallOrNoFreeSpaceExitTwoAndWriteNothing) {
  TempDir dir("route_bad");
  dir.write("room.pgm", room_pgm(254));
  dir.write("solid.pgm", room_pgm(0));
  for (const char* method : {"seed", "visibility"}) {
    const std::string m = std::string(" --method ") + method;
    // (0.05, 1.5) is in the one-cell wall.
    expect_one_line_error(
        run_fpx("route room.pgm --resolution 0.1 --start 0.05,1.5 -o r.json" + m, dir.path()),
        "room.pgm");
    expect_one_line_error(run_fpx("route solid.pgm --resolution 0.1 -o r.json" + m, dir.path()),
                          "no free cell");
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "r.json"));
  }
  // The same room with a free start routes.
  const CommandResult ok =
      run_fpx("route room.pgm --resolution 0.1 --start 2,1.5 -o r.json", dir.path());
  EXPECT_EQ(ok.status, 0) << ok.err;
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "r.json"));
}

}  // namespace
}  // namespace fpx::test
