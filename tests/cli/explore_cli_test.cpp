// fpx explore at the command line: a short run writes the documented files;
// bad presets and durations exit 2 with one line and write nothing.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "cli/cli_runner.hpp"

namespace fpx::test {
namespace {

TEST(ExploreCli, ShortRunWritesCoverageCurveAndSummary) {
  TempDir dir("explore");
  const CommandResult r =
      run_fpx("explore --env maze --planner rcp --duration 20s -o out", dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  // Nothing of a third-party library reaches stderr (OctoMap reports " done." when
  // it writes map.bt; no progress bar: stderr is not a terminal).
  EXPECT_EQ(r.err, "");
  std::istringstream csv(read_text(dir.path() / "out" / "coverage.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "t_s,free_area_fraction,wall_length_fraction");
  int rows = 0;
  double last = -1.0;
  while (std::getline(csv, line)) {
    const double f = std::stod(line.substr(line.find(',') + 1));
    EXPECT_GE(f, last);  // observed area only grows
    EXPECT_LE(f, 1.0);
    last = f;
    ++rows;
  }
  EXPECT_EQ(rows, 21);  // t = 0..20 s
  const auto summary = nlohmann::json::parse(read_text(dir.path() / "out" / "summary.json"));
  EXPECT_EQ(summary["planner"], "rcp");
  EXPECT_EQ(summary["oracle"], false);
  EXPECT_NEAR(summary["simulated_s"].get<double>(), 20.0, 1e-9);
  // The default fidelity, with every parameter, and the loop-closure counts.
  EXPECT_EQ(summary["fidelity"]["profile"], "realistic");
  EXPECT_EQ(summary["fidelity"]["matching"]["match"], "words");
  for (const char* k :
       {"loop_closure_candidates", "loop_closures_accepted", "loop_closures_rejected",
        "false_loop_closures_accepted", "divergence_detected"})
    EXPECT_TRUE(summary.contains(k)) << k;
  for (const char* f : {"gt.tum", "est.tum", "map.bt", "planner.json", "keyframes.json"})
    EXPECT_TRUE(std::filesystem::exists(dir.path() / "out" / f)) << f;
}

TEST(ExploreCli, BadPresetsAndDurationsExitTwo) {
  TempDir dir("explore_bad");
  dir.write("typo.yaml",
            "name: typo\ntree: rrt_star\nvalue: linear\ncost: time\ngain: naive\n"
            "extension_rang_m: 1.5\n");
  dir.write("partial.yaml", "name: partial\ntree: rrt_star\nvalue: linear\ncost: time\n");
  dir.write("fid.yaml", "profile: realistic\ndrift: {bias: 1}\n");
  const std::string uap =
      "name: u\ntree: rrt_star\nvalue: uncertainty_normalized\ncost: uncertainty\ngain: frontier\n";
  dir.write("uap_typo.yaml", uap + "uncertainty_lever_m: 3\n");
  dir.write("uap_bad.yaml", uap + "uncertainty_active_exploration_share: 2\n");
  dir.write("uap_reference.yaml", uap + "reference: true_pose\n");
  for (const auto& [args, what] : std::vector<std::pair<std::string, std::string>>{
           {"--planner nosuch", "no such preset"},
           {"--planner typo.yaml", "unknown key 'extension_rang_m'"},
           {"--planner partial.yaml", "missing key 'gain'"},
           {"--planner rcp --duration 30x", "--duration"},
           {"--planner rcp --duration -5", "--duration"},
           {"--planner rcp --fidelity kind", "kind: not a fidelity profile"},
           {"--planner rcp --fidelity fid.yaml", "drift: unknown key 'bias' (valid: "},
           {"--planner uap_typo.yaml", "unknown key 'uncertainty_lever_m'"},
           {"--planner uap_bad.yaml", "uncertainty_active_exploration_share must lie in [0, 1]"},
           {"--planner uap_reference.yaml", "'reference' applies to a drift or tour_distance"},
       }) {
    const CommandResult r = run_fpx("explore --env maze " + args + " -o out", dir.path());
    expect_one_line_error(r, what, args);
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "out")) << args;
  }
}

TEST(ExploreCli, FuelRunsAndItsBadPresetsExitTwo) {
  TempDir dir("explore_fuel");
  const CommandResult run =
      run_fpx("explore --env maze --planner fuel --duration 20s -o out", dir.path());
  ASSERT_EQ(run.status, 0) << run.err;
  const auto summary = nlohmann::json::parse(read_text(dir.path() / "out" / "summary.json"));
  EXPECT_EQ(summary["planner"], "fuel");
  EXPECT_EQ(summary["oracle"], false);
  const auto stats = nlohmann::json::parse(read_text(dir.path() / "out" / "planner.json"));
  EXPECT_EQ(stats["planner"], "fuel");
  EXPECT_GT(stats["executor"]["rest_to_rest_moves"].get<int>() +
                stats["executor"]["paths_ended"].get<int>(),
            0);  // 20 s of flight
  dir.write("fuel_typo.yaml", "name: f\nplanner: fuel\nmax_leg: 3\n");
  dir.write("fuel_tree.yaml", "name: f\nplanner: fuel\ntree: rrt_star\n");
  dir.write("fuel_bad.yaml", "name: f\nplanner: fuel\nmin_cluster_cells: 0\n");
  dir.write("fuel_nan.yaml", "name: f\nplanner: fuel\nmax_leg_m: fast\n");
  for (const auto& [args, what] : std::vector<std::pair<std::string, std::string>>{
           {"--planner fuel_typo.yaml", "fuel_typo.yaml: unknown key 'max_leg' (valid: "},
           {"--planner fuel_tree.yaml", "fuel_tree.yaml: 'tree' is a tree-planner key"},
           {"--planner fuel_bad.yaml", "fuel_bad.yaml: min_cluster_cells must be >= 1"},
           {"--planner fuel_nan.yaml", "fuel_nan.yaml: 'max_leg_m' is not a number"},
       }) {
    const CommandResult r = run_fpx("explore --env maze " + args + " -o bad", dir.path());
    expect_one_line_error(r, what, args);
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "bad")) << args;
  }
}

}  // namespace
}  // namespace fpx::test
