// `fpx eval` end to end: JSON output against the published freiburg1_xyz ATE
// values, and bad input reported as "fpx: error: <file>: ..." with exit code 2.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "temp_path.hpp"
#include "test_data.hpp"

namespace {

struct CommandResult {
  int status = -1;
  std::string output;  // stdout, or stdout + stderr when merged
};

CommandResult run_fpx(const std::string& args, bool merge_stderr) {
  const std::string cmd = std::string(FPX_BINARY) + " " + args + (merge_stderr ? " 2>&1" : "");
  CommandResult r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) r.output.append(buf.data(), n);
  const int status = pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string trajectories() { return (fpx::test::data_dir() / "trajectories").string(); }

TEST(EvalCli, AteJsonMatchesPublishedSim3Values) {
  FPX_REQUIRE_DATA("trajectories");
  const CommandResult r =
      run_fpx("eval ate --gt " + trajectories() + "/freiburg1_xyz-groundtruth.txt --est " +
                  trajectories() + "/freiburg1_xyz-rgbdslam.txt --align sim3 --json",
              false);
  ASSERT_EQ(r.status, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j.size(), 4u);
  EXPECT_EQ(j.at("pairs").get<int>(), 786);
  EXPECT_NEAR(j.at("scale").get<double>(), 1.007924, 1e-6);
  const auto& t = j.at("translation");
  EXPECT_EQ(t.size(), 7u);
  EXPECT_NEAR(t.at("rmse").get<double>(), 0.013394, 1e-6);
  EXPECT_NEAR(t.at("mean").get<double>(), 0.011993, 1e-6);
  EXPECT_NEAR(t.at("median").get<double>(), 0.011125, 1e-6);
  EXPECT_NEAR(t.at("std").get<double>(), 0.005964, 1e-6);
  EXPECT_NEAR(t.at("min").get<double>(), 0.000721, 1e-6);
  EXPECT_NEAR(t.at("max").get<double>(), 0.034810, 1e-6);
  EXPECT_NEAR(t.at("sse").get<double>(), 786 * 0.013394055 * 0.013394055, 1e-6);
  EXPECT_EQ(j.at("rotation_deg").size(), 7u);
}

TEST(EvalCli, RpeJsonHasTheSameShape) {
  FPX_REQUIRE_DATA("trajectories");
  const CommandResult r =
      run_fpx("eval rpe --gt " + trajectories() + "/freiburg1_xyz-groundtruth.txt --est " +
                  trajectories() + "/freiburg1_xyz-rgbdslam.txt --delta 10 --json",
              false);
  ASSERT_EQ(r.status, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j.at("pairs").get<int>(), 78);  // ids 0, 10, ..., 780 of 786 associated poses
  EXPECT_EQ(j.at("scale").get<double>(), 1.0);
  EXPECT_GT(j.at("translation").at("rmse").get<double>(), 0.0);
}

TEST(EvalCli, BadInputExitsWithTwoAndNamesTheFile) {
  const auto dir = fpx::test::temp_path("eval_cli_test");
  std::filesystem::create_directories(dir);
  const std::string gt = (dir / "gt.txt").string(), bad = (dir / "bad.txt").string(),
                    far = (dir / "far.txt").string(), two = (dir / "two.txt").string();
  std::ofstream(gt) << "0 0 0 0 0 0 0 1\n1 1 0 0 0 0 0 1\n2 1 1 0 0 0 0 1\n3 0 1 1 0 0 0 1\n";
  std::ofstream(bad) << "# header\n0 0 0 0 0 0 0 1\n1 0 0 zero 0 0 0 1\n";
  std::ofstream(far) << "50 0 0 0 0 0 0 1\n";
  std::ofstream(two) << "0 0 0 0 0 0 0 1\n1 1 0 0 0 0 0 1\n";

  CommandResult r = run_fpx("eval ate --gt " + gt + " --est " + bad, true);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("fpx: error: " + bad + ": line 3: 'zero' is not a number"),
            std::string::npos)
      << r.output;
  r = run_fpx("eval ate --gt " + gt + " --est " + (dir / "missing.txt").string(), true);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("missing.txt: cannot open"), std::string::npos) << r.output;
  r = run_fpx("eval ate --gt " + gt + " --est " + far, true);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find(far + ": no pose is within 0.02 s"), std::string::npos) << r.output;
  r = run_fpx("eval ate --align sim3 --gt " + gt + " --est " + two, true);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("cannot align (sim3) with 2 associated poses"), std::string::npos)
      << r.output;
  // The same two poses are fine without alignment: both coincide with ground truth.
  r = run_fpx("eval ate --align none --json --gt " + gt + " --est " + two, false);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(nlohmann::json::parse(r.output).at("translation").at("max").get<double>(), 0.0);
  r = run_fpx("eval rpe --gt " + gt + " --est " + gt + " --delta 9", true);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("RPE delta 9 frames gives no pose pair"), std::string::npos) << r.output;
  std::filesystem::remove_all(dir);
}

TEST(EvalCli, HelpListsTheOptions) {
  const CommandResult r = run_fpx("eval ate --help", false);
  EXPECT_EQ(r.status, 0);
  for (const char* option : {"--gt", "--est", "--format", "--align", "--max-dt", "--json"})
    EXPECT_NE(r.output.find(option), std::string::npos) << option;
  EXPECT_NE(run_fpx("eval rpe --help", false).output.find("--delta-unit"), std::string::npos);
}

}  // namespace
