// fpx simulate at the command line: the run directory, its determinism, and
// bad input (one line, exit 2, nothing written).

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>

#include "cli/cli_runner.hpp"

namespace fpx::test {
namespace {

// Up the maze's first corridor from its start and back.
const char* kRoute = R"({"path": [[1.25, 1.25], [2.0, 11.0], [1.25, 1.25]]})";

TEST(SimulateCli, WritesTheRunDirectoryDeterministically) {
  TempDir dir("simulate");
  dir.write("route.json", kRoute);
  const CommandResult a =
      run_fpx("simulate --env maze --trajectory route.json -o a --seed 3", dir.path());
  ASSERT_EQ(a.status, 0) << a.err;
  const CommandResult b =
      run_fpx("simulate --env maze --trajectory route.json -o b --seed 3", dir.path());
  ASSERT_EQ(b.status, 0) << b.err;
  for (const char* f :
       {"gt.tum", "est.tum", "keyframes.json", "events.jsonl", "tracking.csv", "map.bt"}) {
    const std::string bytes = read_text(dir.path() / "a" / f);
    if (std::string(f) != "events.jsonl") {  // a short flight may have no event
      EXPECT_FALSE(bytes.empty()) << f;
    }
    EXPECT_EQ(bytes, read_text(dir.path() / "b" / f)) << f;
  }
  const auto summary = nlohmann::json::parse(read_text(dir.path() / "a" / "summary.json"));
  EXPECT_EQ(summary["environment"], "maze");
  EXPECT_EQ(summary["waypoints_flown"], summary["waypoints"]);
  EXPECT_EQ(summary["collisions"], 0);
  // Two legs of |(0.75, 9.75)| = 9.779 m each.
  EXPECT_NEAR(summary["distance_m"].get<double>(), 2 * 9.7788, 1e-3);
  EXPECT_GT(summary["real_time_factor"].get<double>(), 1.0);
  EXPECT_GT(summary["map"]["occupied_voxels"].get<int>(), 1000);
  EXPECT_LT(summary["ate_online"]["rmse_m"].get<double>(), 1.0);
  EXPECT_NE(a.out.find("real time"), std::string::npos);
}

TEST(SimulateCli, BadInputExitsTwoAndWritesNothing) {
  TempDir dir("simulate_bad");
  dir.write("route.json", kRoute);
  dir.write("nopath.json", R"({"format": "fpx-route"})");
  dir.write("broken.json", R"({"path": [[1, 2], [3]]})");
  dir.write("bad.tum", "0 1 2\n");
  for (const auto& [args, what] : std::vector<std::pair<std::string, std::string>>{
           {"--env maze --trajectory nopath.json", "no \"path\""},
           {"--env maze --trajectory broken.json", "[x, y]"},
           {"--env maze --trajectory bad.tum", "bad.tum"},
           {"--env nowhere --trajectory route.json", "nowhere"},
           {"--env maze --trajectory route.json --follow sideways", "--follow"},
       }) {
    const CommandResult r = run_fpx("simulate " + args + " -o out", dir.path());
    expect_one_line_error(r, what, args);
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "out")) << args;
  }
}

}  // namespace
}  // namespace fpx::test
