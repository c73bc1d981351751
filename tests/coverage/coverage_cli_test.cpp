// fpx coverage end to end: report values against the hand-computed pillar
// shadow, the files it writes, and bad input (exit 2, nothing written).

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "fpx/floorplan/plan_json.hpp"

namespace fpx::coverage {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class CoverageCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(FPX_BINARY)) GTEST_SKIP() << "fpx binary not built: " << FPX_BINARY;
    dir_ = fs::temp_directory_path() / ("fpx_coverage_cli_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    floorplan::Plan plan;
    plan.free.outer = {{{0, 0}, {10, 0}, {10, 10}, {0, 10}}};
    plan.free.holes = {{{{4, 4}, {4, 6}, {6, 6}, {6, 4}}}};
    floorplan::write_plan_file(plan, (dir_ / "pillar.json").string());
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
  }
  int run(const std::string& args, std::string* err = nullptr) const {
    const std::string command =
        "cd '" + dir_.string() + "' && '" FPX_BINARY "' coverage " + args + " >out.txt 2>err.txt";
    const int raw = std::system(command.c_str());
    if (err) *err = read_text(dir_ / "err.txt");
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  }
  fs::path dir_;
};

TEST_F(CoverageCli, RouteWithOnePoseReportsThePillarShadow) {
  write("route.json", R"({"path": [[2, 5]]})");
  ASSERT_EQ(run("pillar.json --trajectory route.json --fov 360 --range 100 -o out"), 0);
  for (const char* f :
       {"report.json", "coverage.csv", "heatmap.csv", "coverage.svg", "report.html"})
    EXPECT_TRUE(fs::exists(dir_ / "out" / f)) << f;
  const auto report = nlohmann::json::parse(read_text(dir_ / "out" / "report.json"));
  EXPECT_NEAR(report["free_area_m2"].get<double>(), 96.0, 1e-9);
  EXPECT_NEAR(report["area_fraction"].get<double>(), 70.0 / 96.0, 1e-9);
  EXPECT_NEAR(report["wall_length_m"].get<double>(), 48.0, 1e-9);
  EXPECT_NEAR(report["wall_fraction"].get<double>(), 34.0 / 48.0, 1e-9);
  ASSERT_EQ(report["unseen_regions"].size(), 1u);
  EXPECT_NEAR(report["unseen_regions"][0]["area_m2"].get<double>(), 26.0, 1e-9);
  EXPECT_NEAR(report["unseen_regions"][0]["centroid"][0].get<double>(), 8.0, 1e-9);
  EXPECT_NEAR(report["sensor"]["fov_deg"].get<double>(), 360.0, 1e-9);
  const std::string html = read_text(dir_ / "out" / "report.html");
  EXPECT_NE(html.find("<svg"), std::string::npos);
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
}

TEST_F(CoverageCli, TumTrajectoryGivesAMonotonicCsv) {
  // Round the pillar, facing along the motion (yaw in the quaternion).
  std::string tum;
  const double pts[][3] = {{1, 1, 0}, {9, 1, 1.5708}, {9, 9, 3.1416}, {1, 9, -1.5708}, {1, 1.5, 0}};
  for (int i = 0; i < 5; ++i)
    tum += std::to_string(10.0 * i) + " " + std::to_string(pts[i][0]) + " " +
           std::to_string(pts[i][1]) + " 1 0 0 " + std::to_string(std::sin(pts[i][2] / 2)) + " " +
           std::to_string(std::cos(pts[i][2] / 2)) + "\n";
  write("loop.tum", tum);
  ASSERT_EQ(run("pillar.json --trajectory loop.tum -o out --heat-map"), 0);
  std::istringstream csv(read_text(dir_ / "out" / "coverage.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "t_s,distance_m,area_fraction,wall_fraction,inside");
  double last_t = -1, last_d = -1, last_a = -1, last_w = -1;
  int rows = 0;
  while (std::getline(csv, line)) {
    double t, d, a, w;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf", &t, &d, &a, &w), 4) << line;
    EXPECT_GE(t, last_t);
    EXPECT_GE(d, last_d);
    EXPECT_GE(a, last_a);
    EXPECT_GE(w, last_w);
    last_t = t, last_d = d, last_a = a, last_w = w;
    ++rows;
  }
  EXPECT_GT(rows, 100);
  EXPECT_NEAR(last_t, 40.0, 1e-9);
  EXPECT_GT(last_a, 0.9);
}

TEST_F(CoverageCli, BadTrajectoriesExitTwoAndWriteNothing) {
  write("bad.tum", "0 1 1 0 0 0 0 1\n1 2 oops 0 0 0 0 1\n");
  write("outside.json", R"({"path": [[-5, -5], [-6, -5]]})");
  write("empty.json", R"({"path": []})");
  std::string err;
  for (const char* t : {"missing.tum", "bad.tum", "outside.json", "empty.json"}) {
    EXPECT_EQ(run(std::string("pillar.json --trajectory ") + t + " -o out", &err), 2) << t;
    EXPECT_NE(err.find(t), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(dir_ / "out" / "report.json")) << t;
  }
  EXPECT_EQ(run("pillar.json --trajectory bad.tum"), 2);  // -o is required
}

TEST_F(CoverageCli, SomePosesOutsideAreAWarning) {
  write("partly.json", R"({"path": [[-1, 5], [2, 5]]})");
  std::string err;
  ASSERT_EQ(run("pillar.json --trajectory partly.json -o out", &err), 0);
  EXPECT_NE(err.find("warning"), std::string::npos) << err;
}

}  // namespace
}  // namespace fpx::coverage
