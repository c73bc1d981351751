// fpx sweep at the command line: a tiny grid completes and a second start does
// nothing; a sweep killed with SIGKILL (its whole process group) and started
// again finishes every run exactly once; SIGTERM leaves no partial result;
// failing runs are listed with their logs; bad arguments exit 2 with one line.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <regex>
#include <thread>

#include "cli/cli_runner.hpp"

namespace fpx::test {
namespace {

namespace fs = std::filesystem;

std::size_t count_named(const fs::path& dir, const std::string& suffix) {
  std::size_t n = 0;
  if (!fs::exists(dir)) return 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    n += name.size() >= suffix.size() &&
         name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
  }
  return n;
}

// Starts `fpx <args>` in its own process group (stdout/stderr to files in `workdir`).
pid_t start_in_own_group(const std::vector<std::string>& args, const fs::path& workdir) {
  std::vector<std::string> argv_s{FPX_BINARY};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string err = (workdir / "bg.stderr").string();
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);
    const int fd = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 1);
    dup2(fd, 2);
    execv(FPX_BINARY, argv.data());
    _exit(127);
  }
  setpgid(pid, pid);  // also from the parent: no race with kill(-pid)
  return pid;
}

// Waits until `ready()` or `timeout`; returns whether it became ready.
template <typename F>
bool wait_until(F&& ready, std::chrono::seconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    if (ready()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return ready();
}

const char* kTiny = "sweep --envs maze --planners rcp,aep --seeds 1 --duration 20s --no-reloc -j 2";

TEST(SweepCli, TinySweepCompletesAndASecondStartDoesNothing) {
  TempDir dir("sweep_tiny");
  const CommandResult r = run_fpx(std::string(kTiny) + " -o out", dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("2/2 0 failed"), std::string::npos) << r.err;  // the progress bar
  const fs::path out = dir.path() / "out";
  const auto manifest = nlohmann::json::parse(read_text(out / "manifest.json"));
  EXPECT_EQ(manifest["format"], "fpx-sweep");
  EXPECT_EQ(manifest["durations_s"]["maze"], 20.0);
  ASSERT_EQ(manifest["runs"].size(), 2u);
  for (const char* planner : {"rcp", "aep"}) {
    const fs::path run = out / "runs" / "maze" / planner / "seed-1";
    ASSERT_TRUE(fs::exists(run / "DONE")) << run;
    const auto summary = nlohmann::json::parse(read_text(run / "summary.json"));
    EXPECT_EQ(summary["planner"], planner);
    EXPECT_EQ(summary["seed"], 1);
    EXPECT_NEAR(summary["simulated_s"].get<double>(), 20.0, 1e-9);
    // ate.json is what fpx eval ate prints for the run's trajectories.
    const CommandResult ate = run_fpx("eval ate --gt '" + (run / "gt.tum").string() + "' --est '" +
                                          (run / "est.tum").string() + "' --align se3 --json",
                                      dir.path());
    ASSERT_EQ(ate.status, 0) << ate.err;
    EXPECT_EQ(nlohmann::json::parse(read_text(run / "ate.json")), nlohmann::json::parse(ate.out));
    const std::string log = read_text(run / "run.log");
    EXPECT_NE(log.find("$ fpx explore --env maze --planner " + std::string(planner)),
              std::string::npos)
        << log;
    EXPECT_NE(log.find("$ fpx eval ate"), std::string::npos) << log;
  }
  EXPECT_EQ(count_named(out, ".partial"), 0u);
  const auto stamp = fs::last_write_time(out / "runs/maze/rcp/seed-1/summary.json");

  const CommandResult again = run_fpx(std::string(kTiny) + " -o out", dir.path());
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_NE(again.out.find("2 runs complete"), std::string::npos) << again.out;
  EXPECT_NE(again.out.find("(2 were complete before)"), std::string::npos) << again.out;
  EXPECT_EQ(fs::last_write_time(out / "runs/maze/rcp/seed-1/summary.json"), stamp);

  // Another grid into the same directory is refused and changes nothing.
  const CommandResult other = run_fpx(
      "sweep --envs maze --planners rcp --seeds 1-2 --duration 20s --no-reloc -o out", dir.path());
  expect_one_line_error(other, "belongs to another sweep: planners are [rcp] here");
  EXPECT_EQ(count_named(out, "DONE"), 2u);
}

TEST(SweepCli, WithRelocTheQuerySetIsMadeOnceAndEveryRunIsEvaluated) {
  TempDir dir("sweep_reloc");
  if (run_fpx("queries --help", dir.path()).status != 0 ||
      run_fpx("eval reloc --help", dir.path()).status != 0)
    GTEST_SKIP() << "fpx queries / fpx eval reloc are not built";
  const std::string args =
      "sweep --envs maze --planners rcp,aep --seeds 1 --duration 20s --queries-n 4 --queries-seed "
      "3 -j 2 -o out";
  const CommandResult r = run_fpx(args, dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  const fs::path out = dir.path() / "out";
  const auto queries = nlohmann::json::parse(read_text(out / "queries/maze/queries.json"));
  EXPECT_EQ(queries["format"], "fpx-queries");
  EXPECT_NE(read_text(out / "queries/maze.log").find("$ fpx queries --env maze -n 4 --seed 3"),
            std::string::npos);
  for (const char* planner : {"rcp", "aep"}) {
    const fs::path run = out / "runs/maze" / planner / "seed-1";
    ASSERT_TRUE(fs::exists(run / "DONE")) << run;
    const auto reloc = nlohmann::json::parse(read_text(run / "reloc/reloc.json"));
    EXPECT_EQ(reloc["format"], "fpx-reloc");
    EXPECT_EQ(reloc["queries"], 4);
    EXPECT_EQ(reloc["d_thresh_m"], 5.0);
    EXPECT_TRUE(fs::exists(run / "reloc/queries.csv"));
    EXPECT_TRUE(fs::exists(run / "ate.json"));
  }
  EXPECT_EQ(count_named(out, ".partial"), 0u);
  const auto stamp = fs::last_write_time(out / "queries/maze/queries.json");
  // A restart with a reloc-less grid is another sweep; the same one redoes nothing.
  expect_one_line_error(
      run_fpx("sweep --envs maze --planners rcp,aep --seeds 1 --duration 20s --no-reloc -o out",
              dir.path()),
      "reloc is false here but true in the manifest");
  ASSERT_EQ(run_fpx(args, dir.path()).status, 0);
  EXPECT_EQ(fs::last_write_time(out / "queries/maze/queries.json"), stamp);
}

TEST(SweepCli, KilledWithItsChildrenThenRestartedFinishesEveryRunOnce) {
  TempDir dir("sweep_kill");
  const fs::path out = dir.path() / "out";
  const std::vector<std::string> args = {
      "sweep",   "--envs", "maze",       "--planners", "rcp,aep,frontier",
      "--seeds", "1-2",    "--duration", "30s",        "--no-reloc",
      "-j",      "2",      "-o",         out.string()};
  const pid_t pid = start_in_own_group(args, dir.path());
  // Kill it once the first run is done and others are under way.
  const bool started =
      wait_until([&] { return count_named(out, "DONE") >= 1; }, std::chrono::seconds(120));
  ::kill(-pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(started) << read_text(dir.path() / "bg.stderr");
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  const std::size_t done_before = count_named(out, "DONE");
  ASSERT_LT(done_before, 6u) << "the sweep finished before it was killed";

  const CommandResult r = run_fpx(
      "sweep --envs maze --planners rcp,aep,frontier --seeds 1-2 --duration 30s --no-reloc -j 2 "
      "-o out",
      dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("6 runs complete"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(" + std::to_string(done_before) + " were complete before)"),
            std::string::npos)
      << r.out;
  for (const char* planner : {"rcp", "aep", "frontier"})
    for (int seed : {1, 2}) {
      const fs::path run = out / "runs/maze" / planner / ("seed-" + std::to_string(seed));
      EXPECT_TRUE(fs::exists(run / "DONE")) << run;
      EXPECT_TRUE(fs::exists(run / "ate.json")) << run;
      EXPECT_EQ(nlohmann::json::parse(read_text(run / "summary.json"))["seed"], seed);
    }
  EXPECT_EQ(count_named(out, "DONE"), 6u);
  EXPECT_EQ(count_named(out, ".partial"), 0u);
  EXPECT_EQ(count_named(out, ".failed"), 0u);
  std::size_t run_dirs = 0;  // runs/maze/<planner>/<entry>: exactly the six seed-N
  for (const auto& p : fs::directory_iterator(out / "runs/maze"))
    for (const auto& e : fs::directory_iterator(p.path())) {
      EXPECT_TRUE(std::regex_match(e.path().filename().string(), std::regex("seed-[12]")))
          << e.path();
      ++run_dirs;
    }
  EXPECT_EQ(run_dirs, 6u);
}

// SIGTERM to the sweep alone (it must stop its children itself) and SIGINT to
// the whole group (a terminal's ^C: the children die too, which is no failure).
TEST(SweepCli, StoppedSweepStopsItsChildrenAndLeavesNoPartialRun) {
  for (const bool group : {false, true}) {
    const int signal = group ? SIGINT : SIGTERM;
    TempDir dir(group ? "sweep_int" : "sweep_term");
    const fs::path out = dir.path() / "out";
    const pid_t pid =
        start_in_own_group({"sweep", "--envs", "maze", "--planners", "rcp,aep", "--seeds", "1-3",
                            "--duration", "60s", "--no-reloc", "-j", "2", "-o", out.string()},
                           dir.path());
    const bool running =
        wait_until([&] { return count_named(out, ".partial") >= 1; }, std::chrono::seconds(60));
    ::kill(group ? -pid : pid, signal);
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(running) << read_text(dir.path() / "bg.stderr");
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == signal) << status;
    EXPECT_EQ(count_named(out, ".partial"), 0u);
    EXPECT_EQ(count_named(out, ".failed"), 0u) << read_text(dir.path() / "bg.stderr");
    // No child is left in the group writing into the sweep.
    EXPECT_TRUE(wait_until([&] { return ::kill(-pid, 0) != 0; }, std::chrono::seconds(5)));
    const std::string err = read_text(dir.path() / "bg.stderr");
    EXPECT_NE(err.find("the same command resumes"), std::string::npos) << err;
    EXPECT_EQ(err.find("failed in"), std::string::npos) << err;
  }
}

TEST(SweepCli, FailingRunsAreListedWithTheirLogsAndTheSweepGoesOn) {
  TempDir dir("sweep_fail");
  // 0.1 s of flight gives too few poses for an se3 alignment: fpx eval ate exits 2.
  const CommandResult r = run_fpx(
      "sweep --envs maze --planners rcp,aep --seeds 1 --duration 0.1s --no-reloc -j 1 -o out",
      dir.path());
  EXPECT_EQ(r.status, 1) << r.err;
  for (const char* planner : {"rcp", "aep"}) {
    const std::string log = "out/runs/maze/" + std::string(planner) + "/seed-1.failed/run.log";
    EXPECT_NE(r.err.find("maze/" + std::string(planner) + "/seed-1 failed in ate (exit 2), log: "),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find(log), std::string::npos) << r.err;
    EXPECT_NE(read_text(dir.path() / log).find("fpx: error:"), std::string::npos);
  }
  EXPECT_NE(r.err.find("fpx: error: 2 of 2 runs failed"), std::string::npos) << r.err;
  EXPECT_EQ(count_named(dir.path() / "out", "DONE"), 0u);
}

TEST(SweepCli, BadArgumentsExitTwoWithOneLine) {
  TempDir dir("sweep_bad");
  for (const auto& [args, what] : std::vector<std::pair<std::string, std::string>>{
           {"--envs maze --planners nosuch", "unknown planner 'nosuch'"},
           {"--envs maze,atlantis --planners rcp", "unknown environment 'atlantis'"},
           {"--envs maze --seeds 5-1", "'5-1' is a reversed range"},
           {"--envs maze --seeds 1-x", "is not a seed list"},
           {"--envs maze --duration 30x", "must look like 30m"},
       }) {
    const CommandResult r = run_fpx("sweep " + args + " -o out", dir.path());
    expect_one_line_error(r, what, args);
    EXPECT_FALSE(fs::exists(dir.path() / "out")) << args;
  }
  const CommandResult task = run_fpx("sweep-task nosuchdir --index 0", dir.path());
  expect_one_line_error(task, "cannot be read");
}

}  // namespace
}  // namespace fpx::test
