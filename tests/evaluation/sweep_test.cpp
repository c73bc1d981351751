// The sweep's library part: seed lists, name lists, durations, grid expansion,
// the manifest (round trip, mismatch), run states on disk, stale-partial
// cleanup, the run protocol and the Slurm array script.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "fpx/evaluation/experiments/sweep_grid.hpp"
#include "fpx/evaluation/experiments/sweep_manifest.hpp"
#include "fpx/evaluation/experiments/sweep_runs.hpp"
#include "fpx/evaluation/experiments/sweep_slurm.hpp"
#include "fpx/geometry/input_error.hpp"

namespace fpx::evaluation {
namespace {

namespace fs = std::filesystem;
using geometry::InputError;

class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name)
      : path_(fs::temp_directory_path() /
              ("fpx_sweep_" + name + "_" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~ScratchDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

void touch(const fs::path& path, const std::string& content = "x") {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << content;
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The error's "file" and that its message contains `what`.
template <typename F>
void expect_input_error(F&& f, const std::string& file, const std::string& what) {
  try {
    f();
    ADD_FAILURE() << "no InputError, wanted: " << what;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file);
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

SweepGrid small_grid() {
  SweepGrid g;
  g.envs = {"maze", "warehouse"};
  g.planners = {"rcp", "aep"};
  g.seeds = {1, 2};
  g.durations_s = {{"maze", 20.0}, {"warehouse", 30.0}};
  return g;
}

TEST(SweepSeeds, RangesListsAndBoth) {
  EXPECT_EQ(parse_seed_list("1-5"), (std::vector<std::uint64_t>{1, 2, 3, 4, 5}));
  EXPECT_EQ(parse_seed_list("3"), (std::vector<std::uint64_t>{3}));
  EXPECT_EQ(parse_seed_list("1,3,5"), (std::vector<std::uint64_t>{1, 3, 5}));
  EXPECT_EQ(parse_seed_list("1-3,7"), (std::vector<std::uint64_t>{1, 2, 3, 7}));
  EXPECT_EQ(parse_seed_list("4-4"), (std::vector<std::uint64_t>{4}));
}

TEST(SweepSeeds, BadListsNameTheOption) {
  expect_input_error([] { parse_seed_list("5-1"); }, "--seeds", "reversed range");
  expect_input_error([] { parse_seed_list("1,2-3,3"); }, "--seeds", "seed 3 twice");
  for (const char* bad : {"", "1-", "-3", "a", "1,,2", "1-2-3", "2x", " 1"})
    expect_input_error([&] { parse_seed_list(bad); }, "--seeds", "is not a seed list");
}

TEST(SweepNames, AllListsAndUnknownNames) {
  const std::vector<std::string> known = {"aep", "dafp", "rcp"};
  EXPECT_EQ(parse_name_list("all", known, "planner", "--planners"), known);
  EXPECT_EQ(parse_name_list("rcp,aep", known, "planner", "--planners"),
            (std::vector<std::string>{"rcp", "aep"}));
  expect_input_error([&] { parse_name_list("rcp,nosuch", known, "planner", "--planners"); },
                     "--planners", "unknown planner 'nosuch' (known: aep dafp rcp)");
  expect_input_error([&] { parse_name_list("rcp,rcp", known, "planner", "--planners"); },
                     "--planners", "twice");
  expect_input_error([&] { parse_name_list("rcp,", known, "planner", "--planners"); }, "--planners",
                     "empty planner name");
}

TEST(SweepNames, YamlStemsOfADirectorySorted) {
  ScratchDir dir("stems");
  for (const char* f : {"rcp.yaml", "aep.yaml", "notes.txt", "dap-tsp.yaml"}) touch(dir.path() / f);
  fs::create_directories(dir.path() / "sub.yaml");  // a directory, not a preset
  EXPECT_EQ(list_yaml_stems(dir.path()), (std::vector<std::string>{"aep", "dap-tsp", "rcp"}));
  EXPECT_TRUE(list_yaml_stems(dir.path() / "absent").empty());
}

TEST(SweepDurations, UnitsAndDefaults) {
  EXPECT_DOUBLE_EQ(parse_duration_s("30m", "--duration"), 1800.0);
  EXPECT_DOUBLE_EQ(parse_duration_s("90s", "--duration"), 90.0);
  EXPECT_DOUBLE_EQ(parse_duration_s("1h", "--duration"), 3600.0);
  EXPECT_DOUBLE_EQ(parse_duration_s("1800", "--duration"), 1800.0);
  EXPECT_DOUBLE_EQ(parse_duration_s("1.5m", "--duration"), 90.0);
  for (const char* bad : {"", "30x", "-5", "0", "m", "nan"})
    expect_input_error([&] { parse_duration_s(bad, "--duration"); }, "--duration",
                       "must look like");
  EXPECT_EQ(default_duration_s("maze"), 1800.0);
  EXPECT_EQ(default_duration_s("warehouse"), 1200.0);
  EXPECT_FALSE(default_duration_s("office").has_value());
}

TEST(SweepGridExpansion, EnvironmentMajorThenPlannerThenSeed) {
  const auto runs = expand_grid(small_grid());
  ASSERT_EQ(runs.size(), 8u);  // 2 x 2 x 2
  EXPECT_EQ(runs[0].env, "maze");
  EXPECT_EQ(runs[0].planner, "rcp");
  EXPECT_EQ(runs[0].seed, 1u);
  EXPECT_EQ(runs[0].dir, "runs/maze/rcp/seed-1");
  EXPECT_EQ(runs[1].dir, "runs/maze/rcp/seed-2");
  EXPECT_EQ(runs[2].dir, "runs/maze/aep/seed-1");
  EXPECT_EQ(runs[7].dir, "runs/warehouse/aep/seed-2");
  SweepGrid empty = small_grid();
  empty.seeds.clear();
  EXPECT_TRUE(expand_grid(empty).empty());
}

TEST(SweepManifestJson, RoundTripAndTheSpecsKeys) {
  SweepGrid g = small_grid();
  g.queries_n = 12;
  g.queries_seed = 7;
  g.d_thresh_m = 2.5;
  g.reloc = false;
  const SweepManifest m = make_manifest(g);
  const std::string text = manifest_json(m);
  const auto j = nlohmann::json::parse(text);
  EXPECT_EQ(j["format"], "fpx-sweep");
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["envs"], nlohmann::json({"maze", "warehouse"}));
  EXPECT_EQ(j["planners"], nlohmann::json({"rcp", "aep"}));
  EXPECT_EQ(j["seeds"], nlohmann::json({1, 2}));
  EXPECT_EQ(j["durations_s"]["warehouse"], 30.0);
  EXPECT_EQ(j["queries"]["n"], 12);
  EXPECT_EQ(j["queries"]["seed"], 7);
  ASSERT_EQ(j["runs"].size(), 8u);
  EXPECT_EQ(
      j["runs"][2],
      nlohmann::json(
          {{"env", "maze"}, {"planner", "aep"}, {"seed", 1}, {"dir", "runs/maze/aep/seed-1"}}));
  const SweepManifest back = parse_manifest(text, "m.json");
  EXPECT_EQ(manifest_difference(m, back), "");
  EXPECT_EQ(back.grid.queries_n, 12u);
  EXPECT_EQ(back.grid.queries_seed, 7u);
  EXPECT_EQ(back.grid.d_thresh_m, 2.5);
  EXPECT_FALSE(back.grid.reloc);
  ASSERT_EQ(back.runs.size(), 8u);
  EXPECT_EQ(back.runs[7].dir, "runs/warehouse/aep/seed-2");
  EXPECT_EQ(manifest_json(back), text);
}

TEST(SweepManifestJson, RejectsOtherFilesAndRunsThatAreNotTheGrid) {
  expect_input_error([] { parse_manifest("{", "m.json"); }, "m.json", "not a valid sweep manifest");
  auto j = nlohmann::json::parse(manifest_json(make_manifest(small_grid())));
  j["format"] = "fpx-plan";
  expect_input_error([&] { parse_manifest(j.dump(), "m.json"); }, "m.json", "not an fpx-sweep");
  j["format"] = "fpx-sweep";
  j["version"] = 2;
  expect_input_error([&] { parse_manifest(j.dump(), "m.json"); }, "m.json", "version 2");
  j["version"] = 1;
  j["runs"].erase(3);
  expect_input_error([&] { parse_manifest(j.dump(), "m.json"); }, "m.json", "is not the grid");
}

TEST(SweepManifestJson, DifferencesNameWhatDiffers) {
  const SweepManifest m = make_manifest(small_grid());
  SweepGrid g = small_grid();
  g.planners = {"rcp"};
  EXPECT_EQ(manifest_difference(make_manifest(g), m),
            "planners are [rcp] here but [rcp aep] in the manifest");
  g = small_grid();
  g.seeds = {1, 2, 3};
  EXPECT_NE(manifest_difference(make_manifest(g), m).find("seeds are [1 2 3]"), std::string::npos);
  g = small_grid();
  g.durations_s["maze"] = 1800.0;
  EXPECT_NE(manifest_difference(make_manifest(g), m).find("durations"), std::string::npos);
  g = small_grid();
  g.reloc = false;
  EXPECT_NE(manifest_difference(make_manifest(g), m).find("reloc"), std::string::npos);
  g = small_grid();
  g.queries_n = 100;
  EXPECT_NE(manifest_difference(make_manifest(g), m).find("--queries-n"), std::string::npos);
}

TEST(SweepManifestFile, WrittenOnceThenCheckedAgainstTheGrid) {
  ScratchDir dir("manifest");
  const fs::path sweep = dir.path() / "sweep";
  fs::create_directories(sweep);
  touch(sweep / ".lock", "");
  const SweepManifest m = make_manifest(small_grid());
  establish_manifest(sweep, m);
  EXPECT_EQ(slurp(sweep / "manifest.json"), manifest_json(m));
  establish_manifest(sweep, m);  // the same grid: fine
  SweepGrid other = small_grid();
  other.seeds = {1};
  expect_input_error([&] { establish_manifest(sweep, make_manifest(other)); },
                     (sweep / "manifest.json").string(), "belongs to another sweep: seeds are [1]");
  EXPECT_EQ(slurp(sweep / "manifest.json"), manifest_json(m));  // untouched

  const fs::path foreign = dir.path() / "foreign";
  touch(foreign / "plan.json");
  expect_input_error([&] { establish_manifest(foreign, m); }, foreign.string(), "is not empty");
  EXPECT_FALSE(fs::exists(foreign / "manifest.json"));
}

// The grid of small_grid() on disk: maze/rcp/seed-1 complete, maze/rcp/seed-2
// partial, maze/aep/seed-1 a run directory without DONE, maze/aep/seed-2
// failed, the warehouse runs missing.
fs::path lay_out_runs(const fs::path& sweep, const SweepManifest& m) {
  touch(sweep / m.runs[0].dir / "DONE", "{}");
  touch(sweep / m.runs[0].dir / "summary.json", "{}");
  touch(sweep / (m.runs[1].dir + ".partial") / "gt.tum");
  touch(sweep / m.runs[2].dir / "summary.json");
  touch(sweep / (m.runs[3].dir + ".failed") / "run.log", "explore failed\n");
  touch(sweep / "queries" / "maze.partial" / "queries.json");
  touch(sweep / "manifest.json.tmp.12345");
  return sweep;
}

TEST(SweepStatusScan, CompletePartialFailedMissing) {
  ScratchDir dir("status");
  const SweepManifest m = make_manifest(small_grid());
  const fs::path sweep = lay_out_runs(dir.path(), m);
  const SweepStatus s = scan_sweep(sweep, m);
  ASSERT_EQ(s.states.size(), 8u);
  EXPECT_EQ(s.states[0], RunState::kComplete);
  EXPECT_EQ(s.states[1], RunState::kPartial);
  EXPECT_EQ(s.states[2], RunState::kPartial);  // no DONE: not trusted
  EXPECT_EQ(s.states[3], RunState::kFailed);
  for (std::size_t i = 4; i < 8; ++i) EXPECT_EQ(s.states[i], RunState::kMissing) << i;
  EXPECT_EQ(s.complete, 1u);
  EXPECT_EQ(s.partial, 2u);
  EXPECT_EQ(s.failed, 1u);
  EXPECT_EQ(s.missing, 4u);
}

TEST(SweepStatusScan, StaleCleanupKeepsCompleteRunsAndFailedLogs) {
  ScratchDir dir("stale");
  const SweepManifest m = make_manifest(small_grid());
  const fs::path sweep = lay_out_runs(dir.path(), m);
  EXPECT_EQ(remove_stale(sweep, m), 4u);  // seed-2.partial, aep/seed-1, maze.partial, tmp
  EXPECT_FALSE(fs::exists(sweep / (m.runs[1].dir + ".partial")));
  EXPECT_FALSE(fs::exists(sweep / m.runs[2].dir));
  EXPECT_FALSE(fs::exists(sweep / "queries" / "maze.partial"));
  EXPECT_FALSE(fs::exists(sweep / "manifest.json.tmp.12345"));
  EXPECT_TRUE(fs::exists(sweep / m.runs[0].dir / "summary.json"));
  EXPECT_TRUE(fs::exists(sweep / (m.runs[3].dir + ".failed") / "run.log"));
  const SweepStatus s = scan_sweep(sweep, m);
  EXPECT_EQ(s.complete, 1u);
  EXPECT_EQ(s.partial, 0u);
  EXPECT_EQ(s.failed, 1u);
  EXPECT_EQ(s.missing, 6u);
  EXPECT_EQ(remove_stale(sweep, m), 0u);
}

TEST(SweepRunProtocol, PartialThenDoneAndRename) {
  ScratchDir dir("protocol");
  SweepGrid g = small_grid();
  g.reloc = false;
  const SweepManifest m = make_manifest(g);
  const SweepRun& run = m.runs[0];
  const RunPaths p = run_paths(dir.path(), run);
  EXPECT_EQ(p.partial_dir, dir.path() / "runs/maze/rcp/seed-1.partial");

  touch(p.failed_dir / "run.log");  // an earlier failed attempt
  begin_run(dir.path(), run);
  EXPECT_TRUE(fs::is_directory(p.partial_dir));
  EXPECT_FALSE(fs::exists(p.failed_dir));
  EXPECT_EQ(run_state(dir.path(), run), RunState::kPartial);

  // Outputs missing or malformed: the run is not finished.
  expect_input_error([&] { finish_run(dir.path(), m, run); },
                     (p.partial_dir / "summary.json").string(), "is missing");
  touch(p.partial_dir / "summary.json", R"({"free_area_fraction": 0.5})");
  touch(p.partial_dir / "ate.json", "{\"pairs\": 3");
  expect_input_error([&] { finish_run(dir.path(), m, run); }, (p.partial_dir / "ate.json").string(),
                     "not valid JSON");
  EXPECT_EQ(run_state(dir.path(), run), RunState::kPartial);

  touch(p.partial_dir / "ate.json", R"({"pairs": 3, "translation": {"rmse": 0.1}})");
  finish_run(dir.path(), m, run);
  EXPECT_FALSE(fs::exists(p.partial_dir));
  EXPECT_EQ(run_state(dir.path(), run), RunState::kComplete);
  const auto done = nlohmann::json::parse(slurp(p.final_dir / "DONE"));
  EXPECT_EQ(done["planner"], "rcp");
  EXPECT_EQ(done["steps"].size(), 2u);  // explore, ate (no reloc)

  // A failing attempt keeps its log in .failed.
  const SweepRun& other = m.runs[1];
  begin_run(dir.path(), other);
  touch(run_paths(dir.path(), other).log, "boom\n");
  const fs::path log = fail_run(dir.path(), other);
  EXPECT_EQ(log, run_paths(dir.path(), other).failed_dir / "run.log");
  EXPECT_EQ(slurp(log), "boom\n");
  EXPECT_EQ(run_state(dir.path(), other), RunState::kFailed);
}

TEST(SweepRunProtocol, StepsPerTheSpec) {
  const fs::path sweep = "/s";
  SweepGrid g = small_grid();
  g.d_thresh_m = 5.0;
  const SweepManifest m = make_manifest(g);
  const auto steps = run_steps(sweep, m, m.runs[4]);  // warehouse/rcp/seed-1
  ASSERT_EQ(steps.size(), 3u);
  const std::string partial = "/s/runs/warehouse/rcp/seed-1.partial";
  EXPECT_EQ(steps[0].args, (std::vector<std::string>{"explore", "--env", "warehouse", "--planner",
                                                     "rcp", "--seed", "1", "--duration", "30",
                                                     "--fidelity", "realistic", "-o", partial}));
  EXPECT_EQ(steps[1].args,
            (std::vector<std::string>{"eval", "reloc", partial, "--queries", "/s/queries/warehouse",
                                      "--d-thresh", "5", "-o", partial + "/reloc"}));
  EXPECT_EQ(steps[2].args,
            (std::vector<std::string>{"eval", "ate", "--gt", partial + "/gt.tum", "--est",
                                      partial + "/est.tum", "--align", "se3", "--json"}));
  EXPECT_EQ(steps[2].stdout_path, fs::path(partial) / "ate.json");
  for (const auto& s : steps) EXPECT_EQ(s.log_path, fs::path(partial) / "run.log");
  const auto q = queries_step(sweep, m, "maze");
  EXPECT_EQ(q.args,
            (std::vector<std::string>{"queries", "--env", "maze", "-n", "258", "--seed", "1",
                                      "--fidelity", "realistic", "-o", "/s/queries/maze.partial"}));
  g.reloc = false;
  EXPECT_EQ(run_steps(sweep, make_manifest(g), m.runs[4]).size(), 2u);
  g.map_reintegration = true;
  const auto with = run_steps(sweep, make_manifest(g), m.runs[4]);
  EXPECT_EQ(with[0].args,
            (std::vector<std::string>{"explore", "--env", "warehouse", "--planner", "rcp", "--seed",
                                      "1", "--duration", "30", "--fidelity", "realistic",
                                      "--map-reintegration", "-o", partial}));
}

TEST(SweepManifestJson, MapReintegrationIsRecordedOnlyWhenSet) {
  SweepGrid g = small_grid();
  const std::string without = manifest_json(make_manifest(g));
  EXPECT_EQ(without.find("map_reintegration"), std::string::npos);
  EXPECT_FALSE(parse_manifest(without, "m.json").grid.map_reintegration);
  g.map_reintegration = true;
  const SweepManifest m = make_manifest(g);
  const SweepManifest back = parse_manifest(manifest_json(m), "m.json");
  EXPECT_TRUE(back.grid.map_reintegration);
  EXPECT_EQ(manifest_difference(m, back), "");
  EXPECT_NE(manifest_difference(make_manifest(small_grid()), back).find("--map-reintegration"),
            std::string::npos);
  auto j = nlohmann::json::parse(manifest_json(m));
  j["map_reintegration"] = "yes";
  expect_input_error([&] { parse_manifest(j.dump(), "m.json"); }, "m.json", "true or false");
}

TEST(SweepQueries, CompleteOnlyAfterTheRename) {
  ScratchDir dir("queries");
  const SweepManifest m = make_manifest(small_grid());
  EXPECT_EQ(missing_queries(dir.path(), m), (std::vector<std::string>{"maze", "warehouse"}));
  begin_queries(dir.path(), "maze");
  touch(dir.path() / "queries/maze.partial/queries.json", "{}");
  EXPECT_FALSE(queries_complete(dir.path(), "maze"));
  finish_queries(dir.path(), "maze");
  EXPECT_TRUE(queries_complete(dir.path(), "maze"));
  EXPECT_EQ(missing_queries(dir.path(), m), (std::vector<std::string>{"warehouse"}));
  begin_queries(dir.path(), "warehouse");
  expect_input_error([&] { finish_queries(dir.path(), "warehouse"); },
                     (dir.path() / "queries/warehouse.partial/queries.json").string(),
                     "was not written");
  SweepGrid no_reloc = small_grid();
  no_reloc.reloc = false;
  EXPECT_TRUE(missing_queries(dir.path(), make_manifest(no_reloc)).empty());
}

TEST(SweepSlurm, ArraySpecCompressesRangesAndThrottles) {
  EXPECT_EQ(slurm_array_spec({0, 1, 2, 3, 5, 8, 9}, 2), "0-3,5,8-9%2");
  EXPECT_EQ(slurm_array_spec({4}, 0), "4");
  EXPECT_EQ(slurm_array_spec({0, 2, 4}, 0), "0,2,4");
}

TEST(SweepSlurm, ScriptRunsOneTaskPerRun) {
  SlurmConfig c;
  c.executable = "/opt/fpx/bin/fpx";
  c.max_parallel = 3;
  const std::string s = slurm_script("/data/sweep", {0, 1, 2, 3, 4, 5, 6, 7}, c);
  EXPECT_EQ(s.rfind("#!/bin/bash\n", 0), 0u);
  EXPECT_NE(s.find("\n#SBATCH --array=0-7%3\n"), std::string::npos) << s;
  EXPECT_NE(s.find("\n#SBATCH --output=/data/sweep/slurm/%A_%a.out\n"), std::string::npos);
  EXPECT_NE(s.find("\nexec '/opt/fpx/bin/fpx' sweep-task '/data/sweep' --index "
                   "\"$SLURM_ARRAY_TASK_ID\"\n"),
            std::string::npos)
      << s;
}

TEST(SweepSlurm, WritesOnlyTheIncompleteRunsAndNothingWhenDone) {
  ScratchDir dir("slurm");
  SweepGrid g = small_grid();
  g.reloc = false;
  const SweepManifest m = make_manifest(g);
  const fs::path sweep = dir.path() / "sweep";
  SlurmConfig c;
  c.executable = "/bin/fpx";
  const auto script = write_slurm_sweep(sweep, m, c);
  ASSERT_TRUE(script.has_value());
  EXPECT_NE(slurp(*script).find("--array=0-7\n"), std::string::npos);
  EXPECT_TRUE(fs::is_directory(sweep / "slurm"));
  EXPECT_EQ(slurp(sweep / "manifest.json"), manifest_json(m));
  for (std::size_t i : {0u, 1u, 2u, 5u, 6u, 7u}) touch(sweep / m.runs[i].dir / "DONE");
  EXPECT_NE(slurp(*write_slurm_sweep(sweep, m, c)).find("--array=3-4\n"), std::string::npos);
  for (std::size_t i : {3u, 4u}) touch(sweep / m.runs[i].dir / "DONE");
  EXPECT_FALSE(write_slurm_sweep(sweep, m, c).has_value());
  EXPECT_FALSE(fs::exists(sweep / "sweep.sbatch"));
  expect_input_error([&] { write_slurm_sweep("relative/dir", m, c); }, "relative/dir",
                     "--slurm needs");
}

}  // namespace
}  // namespace fpx::evaluation
