#include "fpx/evaluation/experiments/sweep_runner.hpp"

#include <algorithm>
#include <deque>
#include <fstream>
#include <stdexcept>

#include "fpx/evaluation/experiments/sweep_runs.hpp"
#include "fpx/geometry/input_error.hpp"
#include "process.hpp"

namespace fpx::evaluation {

namespace fs = std::filesystem;
using geometry::InputError;

namespace {

/// A query set or a run moving through its steps.
struct Job {
  bool queries = false;
  std::size_t run = 0;  ///< manifest index (runs)
  std::string env;      ///< (query sets)
  std::vector<StepCommand> steps;
  std::size_t step = 0;
  pid_t pid = 0;
};

void append_line(const fs::path& log, const std::string& line) {
  std::ofstream(log, std::ios::app) << line << '\n';
}

std::string command_line(const StepCommand& step) {
  std::string s = "$ fpx";
  for (const auto& a : step.args) s += " " + a;
  return s;
}

class Runner {
 public:
  Runner(const fs::path& dir, const SweepManifest& manifest, const SweepRunnerConfig& config,
         const SweepObserver& observer, SweepOutcome& outcome, const process::SignalBlock& signals)
      : dir_(dir),
        manifest_(manifest),
        config_(config),
        observer_(observer),
        outcome_(outcome),
        signals_(signals) {}

  /// Runs `pending` to the end; returns the interrupting signal, or 0.
  int run(std::deque<Job> pending) {
    std::vector<Job> active;
    while (!pending.empty() || !active.empty()) {
      while (active.size() < std::max<std::size_t>(config_.jobs, 1) && !pending.empty()) {
        Job job = std::move(pending.front());
        pending.pop_front();
        if (begin(job)) active.push_back(std::move(job));
      }
      notify(active);
      if (active.empty()) continue;
      const int signal = signals_.wait_signal();
      if (signal != SIGCHLD) {
        interrupt(active);
        return signal;
      }
      while (const auto exit = process::reap_any()) {
        const auto it = std::find_if(active.begin(), active.end(),
                                     [&](const Job& j) { return j.pid == exit->pid; });
        if (it != active.end() && !advance(*it, exit->code)) active.erase(it);
      }
    }
    notify(active);
    return 0;
  }

 private:
  std::string label(const Job& job) const {
    return job.queries ? "queries/" + job.env : run_label(manifest_.runs[job.run]);
  }
  fs::path log_of(const Job& job) const {
    return job.queries ? queries_paths(dir_, job.env).log
                       : run_paths(dir_, manifest_.runs[job.run]).log;
  }

  void notify(const std::vector<Job>& active) const {
    if (!observer_) return;
    std::string note;
    for (const Job& j : active) note += (note.empty() ? "" : " ") + label(j);
    observer_(outcome_, note);
  }

  void fail(const Job& job, const std::string& step, int code, const std::string& reason) {
    fs::path log = log_of(job);
    try {
      if (!reason.empty()) append_line(log, "fpx sweep: " + reason);
      if (job.queries)
        abandon_queries(dir_, job.env);
      else
        log = fail_run(dir_, manifest_.runs[job.run]);
    } catch (const std::exception& e) {
      outcome_.failures.push_back({label(job), "cleanup", 0, e.what(), log});
    }
    outcome_.failures.push_back({label(job), step, code, reason, log});
  }

  bool spawn_step(Job& job) {
    const StepCommand& step = job.steps[job.step];
    try {
      append_line(step.log_path, command_line(step));
      job.pid = process::spawn({config_.executable, step.args, step.stdout_path, step.log_path},
                               signals_);
      return true;
    } catch (const std::exception& e) {
      fail(job, step.name, 0, e.what());
      return false;
    }
  }

  bool begin(Job& job) {
    try {
      if (job.queries) {
        begin_queries(dir_, job.env);
        job.steps = {queries_step(dir_, manifest_, job.env)};
      } else {
        const SweepRun& run = manifest_.runs[job.run];
        if (manifest_.grid.reloc && !queries_complete(dir_, run.env)) {
          outcome_.failures.push_back({label(job), "queries", 0,
                                       "the query set of " + run.env + " is missing",
                                       queries_paths(dir_, run.env).log});
          return false;
        }
        begin_run(dir_, run);
        job.steps = run_steps(dir_, manifest_, run);
      }
    } catch (const std::exception& e) {
      fail(job, "start", 0, e.what());
      return false;
    }
    return spawn_step(job);
  }

  /// A step exited with `code`; returns true while the job has more to run.
  bool advance(Job& job, int code) {
    const StepCommand& step = job.steps[job.step];
    if (code != 0) {
      fail(job, step.name, code, {});
      return false;
    }
    if (++job.step < job.steps.size()) return spawn_step(job);
    try {
      if (job.queries) {
        finish_queries(dir_, job.env);
      } else {
        finish_run(dir_, manifest_, manifest_.runs[job.run]);
        ++outcome_.complete;
      }
    } catch (const std::exception& e) {
      fail(job, "outputs", 0, e.what());
    }
    return false;
  }

  void interrupt(std::vector<Job>& active) {
    for (const Job& j : active) ::kill(j.pid, SIGTERM);
    for (const Job& j : active) {
      process::reap(j.pid);
      try {
        if (j.queries)
          abandon_queries(dir_, j.env);
        else
          abandon_run(dir_, manifest_.runs[j.run]);
      } catch (const std::exception&) {
        // The .partial directory is never trusted: the next sweep removes it.
      }
    }
    active.clear();
  }

  const fs::path& dir_;
  const SweepManifest& manifest_;
  const SweepRunnerConfig& config_;
  const SweepObserver& observer_;
  SweepOutcome& outcome_;
  const process::SignalBlock& signals_;
};

Job queries_job(const std::string& env) {
  Job j;
  j.queries = true;
  j.env = env;
  return j;
}

Job run_job(std::size_t index) {
  Job j;
  j.run = index;
  return j;
}

}  // namespace

SweepOutcome run_sweep(const fs::path& sweep_dir, const SweepManifest& manifest,
                       const SweepRunnerConfig& config, const SweepObserver& observer) {
  const process::SignalBlock signals;
  std::error_code ec;
  fs::create_directories(sweep_dir, ec);
  if (ec) throw InputError(sweep_dir.string(), "cannot be created: " + ec.message());
  const process::FileLock lock(sweep_dir / ".lock", process::FileLock::Mode::kExclusive, false);
  if (!lock.held())
    throw InputError(sweep_dir.string(),
                     "another fpx sweep (or a Slurm task of one) is working in this directory");
  establish_manifest(sweep_dir, manifest);
  remove_stale(sweep_dir, manifest);

  SweepOutcome outcome;
  outcome.total = manifest.runs.size();
  const SweepStatus status = scan_sweep(sweep_dir, manifest);
  outcome.complete = outcome.already_complete = status.complete;
  Runner runner(sweep_dir, manifest, config, observer, outcome, signals);

  std::deque<Job> queries;
  for (const auto& env : missing_queries(sweep_dir, manifest)) {
    // Only the environments that still have runs to do need their query set.
    for (std::size_t i = 0; i < manifest.runs.size(); ++i)
      if (manifest.runs[i].env == env && status.states[i] != RunState::kComplete) {
        queries.push_back(queries_job(env));
        break;
      }
  }
  outcome.interrupted_by = runner.run(std::move(queries));
  if (outcome.interrupted_by) return outcome;

  std::deque<Job> runs;
  for (std::size_t i = 0; i < manifest.runs.size(); ++i)
    if (status.states[i] != RunState::kComplete) runs.push_back(run_job(i));
  outcome.interrupted_by = runner.run(std::move(runs));
  return outcome;
}

SweepOutcome run_sweep_task(const fs::path& sweep_dir, std::size_t index,
                            const SweepRunnerConfig& config, const SweepObserver& observer) {
  const process::SignalBlock signals;
  const SweepManifest manifest = read_manifest(sweep_dir);
  if (index >= manifest.runs.size())
    throw InputError("--index", std::to_string(index) + " is beyond the sweep's " +
                                    std::to_string(manifest.runs.size()) + " runs");
  const SweepRun& run = manifest.runs[index];
  const process::FileLock sweep_lock(sweep_dir / ".lock", process::FileLock::Mode::kShared, false);
  if (!sweep_lock.held())
    throw InputError(sweep_dir.string(), "a local fpx sweep is working in this directory");
  const process::FileLock run_lock(
      sweep_dir / ".locks" / ("run-" + std::to_string(index) + ".lock"),
      process::FileLock::Mode::kExclusive, false);
  if (!run_lock.held())
    throw InputError(sweep_dir.string(), run_label(run) + " is being run by another task");

  SweepOutcome outcome;
  outcome.total = 1;
  if (run_state(sweep_dir, run) == RunState::kComplete) {
    outcome.complete = outcome.already_complete = 1;
    return outcome;
  }
  Runner runner(sweep_dir, manifest, config, observer, outcome, signals);
  if (manifest.grid.reloc && !queries_complete(sweep_dir, run.env)) {
    const process::FileLock queries_lock(sweep_dir / ".locks" / ("queries-" + run.env + ".lock"),
                                         process::FileLock::Mode::kExclusive, true);
    if (!queries_complete(sweep_dir, run.env)) {
      outcome.interrupted_by = runner.run({queries_job(run.env)});
      if (outcome.interrupted_by || !outcome.failures.empty()) return outcome;
    }
  }
  outcome.interrupted_by = runner.run({run_job(index)});
  return outcome;
}

}  // namespace fpx::evaluation
