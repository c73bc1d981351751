// TSPLIB reader / tour I/O: hand-computed distances for each weight type,
// malformed files, and the shared TSPLIB instances against their optima.

#include "fpx/coverage/tsplib.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "fpx/coverage/tsp.hpp"
#include "fpx/geometry/input_error.hpp"
#include "test_data.hpp"

namespace {

namespace fs = std::filesystem;
using fpx::coverage::read_tsplib;
using fpx::coverage::TsplibWeightType;

class TsplibFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("fpx_tsplib_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) {
    const auto path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }

  /// Expects read_tsplib to throw InputError naming the file, with `fragment` in the message.
  void expect_error(const std::string& text, const std::string& fragment) {
    const auto path = write("bad.tsp", text);
    try {
      read_tsplib(path);
      ADD_FAILURE() << "no error for:\n" << text;
    } catch (const fpx::geometry::InputError& e) {
      EXPECT_EQ(e.file(), path);
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos)
          << "message '" << e.what() << "' lacks '" << fragment << "'";
    }
  }

  fs::path dir_;
};

std::string coord_file(const std::string& type, const std::string& coords, int n) {
  return "NAME : t\nTYPE : TSP\nDIMENSION : " + std::to_string(n) + "\nEDGE_WEIGHT_TYPE : " + type +
         "\nNODE_COORD_SECTION\n" + coords + "EOF\n";
}

TEST_F(TsplibFiles, Euc2dRoundsToNearest) {
  // (0,0)-(3,4) = 5; (0,0)-(1,1) = 1.414 -> 1; (3,4)-(1,1) = sqrt(13) = 3.606 -> 4;
  // (1,1)-(1,3.5) = 2.5 -> 3 (nint rounds halves up).
  const auto inst =
      read_tsplib(write("e.tsp", coord_file("EUC_2D", "1 0 0\n2 3 4\n3 1 1\n4 1 3.5\n", 4)));
  EXPECT_EQ(inst.dimension, 4u);
  EXPECT_EQ(inst.weight_type, TsplibWeightType::kEuc2d);
  EXPECT_EQ(inst.distance(0, 1), 5);
  EXPECT_EQ(inst.distance(0, 2), 1);
  EXPECT_EQ(inst.distance(1, 2), 4);
  EXPECT_EQ(inst.distance(2, 3), 3);
  EXPECT_EQ(inst.distance(2, 2), 0);
  EXPECT_DOUBLE_EQ(inst.distances()(1, 2), 4.0);
}

TEST_F(TsplibFiles, Ceil2dRoundsUp) {
  const auto inst = read_tsplib(write("c.tsp", coord_file("CEIL_2D", "1 0 0\n2 3 4\n3 1 1\n", 3)));
  EXPECT_EQ(inst.distance(0, 1), 5);
  EXPECT_EQ(inst.distance(0, 2), 2);
  EXPECT_EQ(inst.distance(1, 2), 4);
}

TEST_F(TsplibFiles, AttPseudoEuclidean) {
  // (0,0)-(30,10): r = sqrt(1000 / 10) = 10 exactly -> 10.
  // (0,0)-(20,0): r = sqrt(40) = 6.325, nint 6 < r -> 7.
  // (0,0)-(0,11): r = sqrt(12.1) = 3.479, nint 3 < r -> 4.
  const auto inst =
      read_tsplib(write("a.tsp", coord_file("ATT", "1 0 0\n2 30 10\n3 20 0\n4 0 11\n", 4)));
  EXPECT_EQ(inst.distance(0, 1), 10);
  EXPECT_EQ(inst.distance(0, 2), 7);
  EXPECT_EQ(inst.distance(0, 3), 4);
}

TEST_F(TsplibFiles, GeoReadsDegreesAndMinutes) {
  // 10.30 is 10 deg 30 min = 10.5 deg; along a meridian (or the equator) the
  // distance is RRR * 10.5 * PI / 180 = 6378.388 * 0.1832595 = 1168.90 -> (int)(x + 1) = 1169.
  // Read as 10.3 decimal degrees it would be 1147.
  const auto inst = read_tsplib(
      write("g.tsp", coord_file("GEO",
                                "1 0.00 0.00\n2 10.30 0.00\n3 0.00 10.30\n4 52.31 13.24\n"
                                "5 48.52 2.20\n",
                                5)));
  EXPECT_EQ(inst.distance(0, 1), 1169);
  EXPECT_EQ(inst.distance(0, 2), 1169);
  // Berlin (52 31'N 13 24'E) - Paris (48 52'N 2 20'E): haversine on the same sphere.
  const double pi = 3.141592, r = 6378.388;
  auto rad = [&](double deg, double min) { return pi * (deg + min / 60.0) / 180.0; };
  const double la1 = rad(52, 31), lo1 = rad(13, 24), la2 = rad(48, 52), lo2 = rad(2, 20);
  const double h = std::pow(std::sin((la2 - la1) / 2), 2) +
                   std::cos(la1) * std::cos(la2) * std::pow(std::sin((lo2 - lo1) / 2), 2);
  const double km = 2 * r * std::asin(std::sqrt(h));
  EXPECT_EQ(inst.distance(3, 4), static_cast<std::int64_t>(km + 1.0));
  EXPECT_EQ(inst.distance(3, 4), 879);
}

TEST_F(TsplibFiles, ExplicitFormatsAgree) {
  // Symmetric 4x4 matrix with distinct entries.
  const std::int64_t m[4][4] = {{0, 3, 5, 9}, {3, 0, 4, 7}, {5, 4, 0, 2}, {9, 7, 2, 0}};
  const std::map<std::string, std::string> sections{
      {"FULL_MATRIX", "0 3 5 9\n3 0 4 7\n5 4 0 2\n9 7 2 0\n"},
      {"UPPER_ROW", "3 5 9\n4 7\n2\n"},
      {"LOWER_ROW", "3\n5 4\n9 7 2\n"},
      {"UPPER_DIAG_ROW", "0 3 5 9\n0 4 7\n0 2\n0\n"},
      {"LOWER_DIAG_ROW", "0\n3 0\n5 4 0\n9 7 2 0\n"},
  };
  for (const auto& [format, body] : sections) {
    const auto inst = read_tsplib(write(format + ".tsp",
                                        "NAME: x\nTYPE: TSP\nDIMENSION: 4\n"
                                        "EDGE_WEIGHT_TYPE: EXPLICIT\n"
                                        "EDGE_WEIGHT_FORMAT: " +
                                            format + "\nEDGE_WEIGHT_SECTION\n" + body + "EOF\n"));
    for (std::size_t i = 0; i < 4; ++i)
      for (std::size_t j = 0; j < 4; ++j)
        EXPECT_EQ(inst.distance(i, j), m[i][j]) << format << " " << i << "," << j;
    // Optimal tour: 0-1-3-2 = 3 + 7 + 2 + 5 = 17 (0-1-2-3: 3+4+2+9 = 18, 0-2-1-3: 5+4+7+9 = 25).
    EXPECT_DOUBLE_EQ(fpx::coverage::solve_tsp_tour(inst.distances()).length, 17.0) << format;
  }
  // Numbers may wrap across lines freely.
  const auto wrapped = read_tsplib(write("w.tsp",
                                         "DIMENSION: 4\nEDGE_WEIGHT_TYPE: EXPLICIT\n"
                                         "EDGE_WEIGHT_FORMAT: UPPER_ROW\nEDGE_WEIGHT_SECTION\n"
                                         "3 5\n9 4 7 2\nEOF\n"));
  EXPECT_EQ(wrapped.distance(3, 2), 2);
}

TEST_F(TsplibFiles, MalformedFilesAreInputErrors) {
  expect_error("TYPE: TSP\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n1 0 0\nEOF\n",
               "before DIMENSION");
  expect_error("DIMENSION: 2\nEDGE_WEIGHT_TYPE: EUC_2D\nEOF\n", "missing NODE_COORD_SECTION");
  expect_error("DIMENSION: 0\nEDGE_WEIGHT_TYPE: EUC_2D\n", "bad DIMENSION");
  expect_error("DIMENSION: -3\nEDGE_WEIGHT_TYPE: EUC_2D\n", "bad DIMENSION");
  expect_error("DIMENSION: abc\nEDGE_WEIGHT_TYPE: EUC_2D\n", "non-numeric DIMENSION");
  expect_error("DIMENSION: 2.5\nEDGE_WEIGHT_TYPE: EUC_2D\n", "non-integer DIMENSION");
  expect_error(coord_file("EUC_2D", "1 0 0\n2 abc 1\n", 2), "non-numeric coordinate");
  expect_error(coord_file("EUC_2D", "1 0 0\n2 nan 1\n", 2), "non-finite coordinate");
  expect_error(coord_file("EUC_2D", "1 0 0\n2 inf 1\n", 2), "non-finite coordinate");
  expect_error(coord_file("EUC_2D", "1 0 0\n", 2), "NODE_COORD_SECTION");
  expect_error(coord_file("EUC_2D", "1 0 0\n1 2 2\n", 2), "repeated");
  expect_error(coord_file("EUC_2D", "1 0 0\n3 2 2\n", 2), "outside");
  expect_error(coord_file("EUC_2D", "1 0 0\n2 2\n", 2), "expects 'id x y'");
  expect_error(coord_file("MAN_3D", "1 0 0\n2 2 2\n", 2), "unsupported EDGE_WEIGHT_TYPE");
  expect_error("TYPE: ATSP\nDIMENSION: 2\n", "not a symmetric TSP");
  expect_error("DIMENSION: 2\nNODE_COORD_SECTION\n1 0 0\n2 1 1\nEOF\n", "missing EDGE_WEIGHT_TYPE");
  expect_error("DIMENSION: 3\nEDGE_WEIGHT_TYPE: EXPLICIT\nEDGE_WEIGHT_SECTION\n1 2 3\nEOF\n",
               "without EDGE_WEIGHT_FORMAT");
  expect_error("DIMENSION: 3\nEDGE_WEIGHT_TYPE: EXPLICIT\nEDGE_WEIGHT_FORMAT: UPPER_ROW\nEOF\n",
               "missing EDGE_WEIGHT_SECTION");
  expect_error(
      "DIMENSION: 3\nEDGE_WEIGHT_TYPE: EXPLICIT\nEDGE_WEIGHT_FORMAT: UPPER_ROW\n"
      "EDGE_WEIGHT_SECTION\n1 2\nEOF\n",
      "ends early");
  expect_error(
      "DIMENSION: 3\nEDGE_WEIGHT_TYPE: EXPLICIT\nEDGE_WEIGHT_FORMAT: UPPER_ROW\n"
      "EDGE_WEIGHT_SECTION\n1 2 x\nEOF\n",
      "non-numeric edge weight");
  expect_error(
      "DIMENSION: 2\nEDGE_WEIGHT_TYPE: EXPLICIT\nEDGE_WEIGHT_FORMAT: FULL_MATRIX\n"
      "EDGE_WEIGHT_SECTION\n0 1\n2 0\nEOF\n",
      "not symmetric");
  expect_error(
      "DIMENSION: 2\nEDGE_WEIGHT_TYPE: EXPLICIT\nEDGE_WEIGHT_FORMAT: FUNKY\n"
      "EDGE_WEIGHT_SECTION\n1\nEOF\n",
      "unsupported EDGE_WEIGHT_FORMAT");
  EXPECT_THROW(read_tsplib((dir_ / "absent.tsp").string()), fpx::geometry::InputError);
}

TEST_F(TsplibFiles, TourRoundTrip) {
  const std::vector<std::size_t> order{2, 0, 3, 1, 4};
  const auto path = (dir_ / "t.tour").string();
  fpx::coverage::write_tsplib_tour(path, "t", order, "length 12");
  const auto tour = fpx::coverage::read_tsplib_tour(path);
  EXPECT_EQ(tour.name, "t");
  EXPECT_EQ(tour.order, order);
  const std::string text = fpx::coverage::format_tsplib_tour("t", order);
  EXPECT_NE(text.find("TOUR_SECTION\n3\n1\n4\n2\n5\n-1\nEOF\n"), std::string::npos);
  EXPECT_NE(text.find("DIMENSION : 5"), std::string::npos);
}

TEST_F(TsplibFiles, BadToursAreInputErrors) {
  for (const std::string text :
       {"TYPE: TOUR\nDIMENSION: 3\nTOUR_SECTION\n1\n2\n2\n-1\nEOF\n",
        "TYPE: TOUR\nDIMENSION: 3\nTOUR_SECTION\n1\n2\n-1\nEOF\n",
        "TYPE: TOUR\nDIMENSION: 3\nTOUR_SECTION\n1\n2\n3\n", "TYPE: TOUR\nDIMENSION: 3\nEOF\n",
        "TYPE: TOUR\nTOUR_SECTION\n1 x 2\n-1\n", "TYPE: TSP\nTOUR_SECTION\n1\n-1\n"}) {
    const auto path = write("bad.tour", text);
    EXPECT_THROW(fpx::coverage::read_tsplib_tour(path), fpx::geometry::InputError) << text;
  }
}

struct Known {
  const char* name;
  std::size_t n;
  double max_gap;  // allowed relative gap to the optimum [-]
};

TEST(TsplibShared, SmallInstancesNearOptimal) {
  FPX_REQUIRE_DATA("tsplib");
  const fs::path dir = fpx::test::data_dir() / "tsplib";
  // Optima from the shared optimal_values.csv (published TSPLIB values).
  std::map<std::string, long long> optimum;
  std::ifstream csv(dir / "optimal_values.csv");
  std::string line;
  std::getline(csv, line);
  while (std::getline(csv, line)) {
    std::stringstream fields(line);
    std::string name, dim, type, opt;
    std::getline(fields, name, ',');
    std::getline(fields, dim, ',');
    std::getline(fields, type, ',');
    std::getline(fields, opt, ',');
    optimum[name] = std::stoll(opt);
  }
  for (const Known& k : {Known{"eil51", 51, 0.02}, Known{"berlin52", 52, 0.02},
                         Known{"kroA100", 100, 0.02}, Known{"a280", 280, 0.02}}) {
    ASSERT_TRUE(optimum.count(k.name)) << k.name;
    const auto inst = read_tsplib((dir / (std::string(k.name) + ".tsp")).string());
    EXPECT_EQ(inst.dimension, k.n);
    fpx::coverage::TspConfig config;
    config.max_iterations = 5000;
    const auto r = fpx::coverage::solve_tsp_tour(inst.distances(), config);
    ASSERT_TRUE(fpx::coverage::is_permutation_of_nodes(r.order, k.n));
    const double opt = static_cast<double>(optimum[k.name]);
    EXPECT_GE(r.length, opt) << k.name << ": shorter than the proven optimum";
    EXPECT_LE(r.length, opt * (1.0 + k.max_gap)) << k.name;
  }
}

TEST(TsplibShared, IterationBoundedRunReachesPublishedOptima) {
  // The deterministic mode (no time limit) reaches TSPLIB's published optima
  // (the shared optimal_values.csv) on these instances on every machine.
  FPX_REQUIRE_DATA("tsplib");
  const fs::path dir = fpx::test::data_dir() / "tsplib";
  for (const auto& [name, optimum] :
       {std::pair<const char*, double>{"kroA100", 21282}, {"ch150", 6528}, {"a280", 2579}}) {
    const auto inst = read_tsplib((dir / (std::string(name) + ".tsp")).string());
    fpx::coverage::TspConfig config;
    config.max_iterations = 3000;
    const auto r = fpx::coverage::solve_tsp_tour(inst.distances(), config);
    ASSERT_TRUE(fpx::coverage::is_permutation_of_nodes(r.order, inst.dimension)) << name;
    EXPECT_EQ(r.length, optimum) << name;
  }
}

TEST(TsplibShared, OpenPathOnRealInstance) {
  FPX_REQUIRE_DATA("tsplib");
  const auto inst = read_tsplib((fpx::test::data_dir() / "tsplib" / "eil76.tsp").string());
  fpx::coverage::TspConfig config;
  config.max_iterations = 3000;
  const auto d = inst.distances();
  const auto tour = fpx::coverage::solve_tsp_tour(d, config);
  const auto path = fpx::coverage::solve_tsp_path(d, 10, 40u, config);
  ASSERT_TRUE(fpx::coverage::is_permutation_of_nodes(path.order, 76));
  EXPECT_EQ(path.order.front(), 10u);
  EXPECT_EQ(path.order.back(), 40u);
  // A path from 10 to 40 plus the edge 40-10 is a tour, so it is at least the optimum 538.
  EXPECT_GE(path.length + d(40, 10), 538.0);
  EXPECT_LT(path.length, tour.length);
}

}  // namespace
