// fpx localize at the command line: a short dafp exploration, then its
// offline replay; the documented figures come out, the floor-plan estimate is
// better than the odometry, and bad run folders exit 2 with one line.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli/cli_runner.hpp"

namespace fpx::test {
namespace {

TEST(LocalizeCli, ReplaysARunAndBeatsTheOdometry) {
  TempDir dir("localize");
  ASSERT_EQ(run_fpx("explore --env maze --planner dafp --duration 60s -o run", dir.path()).status,
            0);
  const auto run = nlohmann::json::parse(read_text(dir.path() / "run" / "summary.json"));
  EXPECT_EQ(run["oracle"], false);
  ASSERT_TRUE(run.contains("localization"));
  EXPECT_GT(run["localization"]["updates"]["accepted"].get<int>(), 0);

  const CommandResult r = run_fpx("localize run --plan maze -o loc", dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(read_text(dir.path() / "loc" / "localization.json"));
  EXPECT_EQ(j["format"], "fpx-localization");
  const double fp = j["floorplan"]["translation"]["median_m"].get<double>();
  const double od = j["odometry"]["translation"]["median_m"].get<double>();
  EXPECT_LT(fp, od);
  EXPECT_LT(fp, 0.10);
  for (const char* f : {"floorplan.tum", "odometry.tum"})
    EXPECT_TRUE(std::filesystem::exists(dir.path() / "loc" / f)) << f;
}

TEST(LocalizeCli, BadRunFoldersExitTwo) {
  TempDir dir("localize_bad");
  std::filesystem::create_directories(dir.path() / "empty");
  std::filesystem::create_directories(dir.path() / "broken");
  dir.write("broken/summary.json", "{ not json");
  std::filesystem::create_directories(dir.path() / "partial");
  dir.write("partial/summary.json", "{\"environment\": \"maze\"}");
  dir.write("partial/gt.tum", "0 0 0 1 0 0 0 1\n0.1 0 0 1 0 0 0 1\n");
  dir.write("partial/est.tum", "0 0 0 1 0 0 0 1\n");
  dir.write("partial/odom.tum", "0 0 0 1 0 0 0 1\n0.1 0 0 1 0 0 0 1\n");
  for (const auto& [args, what] : std::vector<std::pair<std::string, std::string>>{
           {"nosuch", "not a run folder"},
           {"empty", "missing"},
           {"broken", "not valid JSON"},
           {"partial", "has 1 poses, gt.tum 2"},
       }) {
    const CommandResult r = run_fpx("localize " + args + " --plan maze -o loc", dir.path());
    expect_one_line_error(r, what, args);
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "loc")) << args;
  }
}

}  // namespace
}  // namespace fpx::test
