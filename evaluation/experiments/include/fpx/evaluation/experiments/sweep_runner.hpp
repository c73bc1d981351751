#pragma once
// Runs a sweep's query sets and runs as child processes of the fpx binary,
// with the on-disk protocol of sweep_runs.hpp. SIGINT, SIGTERM and SIGHUP
// stop the children and remove their .partial directories; the caller then
// re-raises the signal.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "fpx/evaluation/experiments/sweep_manifest.hpp"

namespace fpx::evaluation {

struct SweepRunnerConfig {
  std::size_t jobs = 1;                       ///< [processes] runs at a time (>= 1)
  std::string executable = "/proc/self/exe";  ///< the fpx binary every step runs
};

struct SweepFailure {
  std::string label;          ///< "maze/rcp/seed-1" or "queries/maze"
  std::string step;           ///< "explore", "reloc", "ate", "queries", "outputs"
  int exit_code = 0;          ///< the child's status (128 + signal when killed); 0: not a child
  std::string reason;         ///< for exit_code 0: what was wrong
  std::filesystem::path log;  ///< where the step's stderr went
};

struct SweepOutcome {
  std::size_t total = 0;               ///< runs in the grid (or 1 for one task)
  std::size_t complete = 0;            ///< complete now, including those complete before
  std::size_t already_complete = 0;    ///< complete when this sweep started
  std::vector<SweepFailure> failures;  ///< runs and query sets that failed
  int interrupted_by = 0;              ///< signal that stopped the sweep, 0 if none
};

/// Called after every change (a step started, a run or a query set finished).
/// `note` names what is running.
using SweepObserver = std::function<void(const SweepOutcome&, const std::string& note)>;

/// The whole sweep on this machine: takes DIR/.lock exclusively (InputError
/// when another sweep holds it), writes or checks the manifest, removes stale
/// partial results, generates the missing query sets, then runs every
/// incomplete run, `config.jobs` at a time.
SweepOutcome run_sweep(const std::filesystem::path& sweep_dir, const SweepManifest& manifest,
                       const SweepRunnerConfig& config, const SweepObserver& observer);

/// One run of an existing sweep (a Slurm array task): DIR/.lock shared, the
/// run's own lock exclusive; generates the environment's query set first if no
/// task has (under a per-environment lock); a complete run is left as it is.
SweepOutcome run_sweep_task(const std::filesystem::path& sweep_dir, std::size_t index,
                            const SweepRunnerConfig& config, const SweepObserver& observer);

}  // namespace fpx::evaluation
