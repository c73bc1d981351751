#pragma once
// The on-disk protocol of a sweep's runs and query sets.
//
// A run works in DIR/<run.dir>.partial; its steps (fpx explore, fpx eval reloc,
// fpx eval ate) write there, DONE is written last, and only then is the
// directory renamed to DIR/<run.dir>. A run is complete iff DIR/<run.dir>/DONE
// exists. A failed run's directory is renamed to <run.dir>.failed (its log
// kept) and is retried by the next sweep. Query sets work the same way in
// DIR/queries/<env>.partial, renamed to DIR/queries/<env>.

#include <filesystem>
#include <string>
#include <vector>

#include "fpx/evaluation/experiments/sweep_manifest.hpp"

namespace fpx::evaluation {

enum class RunState {
  kMissing,   ///< nothing on disk
  kPartial,   ///< a .partial directory (or a run directory without DONE): never trusted
  kFailed,    ///< a .failed directory from an earlier attempt
  kComplete,  ///< DIR/<run.dir>/DONE exists
};

struct RunPaths {
  std::filesystem::path final_dir;    ///< DIR/<run.dir>
  std::filesystem::path partial_dir;  ///< DIR/<run.dir>.partial
  std::filesystem::path failed_dir;   ///< DIR/<run.dir>.failed
  std::filesystem::path log;          ///< run.log inside the directory being worked on
};

RunPaths run_paths(const std::filesystem::path& sweep_dir, const SweepRun& run);

RunState run_state(const std::filesystem::path& sweep_dir, const SweepRun& run);

struct SweepStatus {
  std::vector<RunState> states;  ///< one per manifest run
  std::size_t complete = 0;
  std::size_t partial = 0;
  std::size_t failed = 0;
  std::size_t missing = 0;
};

SweepStatus scan_sweep(const std::filesystem::path& sweep_dir, const SweepManifest& manifest);

/// Removes what a killed sweep leaves behind and a restart must not trust:
/// every run's .partial directory, a run directory without DONE, the query
/// sets' .partial directories and temporary files of atomic writes in DIR.
/// Completed runs and .failed logs are kept. Returns the number of entries removed.
std::size_t remove_stale(const std::filesystem::path& sweep_dir, const SweepManifest& manifest);

/// One child process: `fpx <args...>`; stdout to `stdout_path` (truncated) or,
/// when empty, appended to `log_path` like stderr.
struct StepCommand {
  std::string name;  ///< "explore", "reloc", "ate", "queries"
  std::vector<std::string> args;
  std::filesystem::path stdout_path;
  std::filesystem::path log_path;
};

/// The steps of one run, in order, all writing into the run's .partial directory.
std::vector<StepCommand> run_steps(const std::filesystem::path& sweep_dir,
                                   const SweepManifest& manifest, const SweepRun& run);

/// Clears every trace of an earlier attempt (.partial, .failed, a run
/// directory without DONE) and creates an empty .partial directory.
void begin_run(const std::filesystem::path& sweep_dir, const SweepRun& run);

/// After every step succeeded: checks the outputs (summary.json, ate.json
/// parses; reloc/reloc.json when reloc is on), writes DONE atomically and
/// renames .partial to the run directory. Throws InputError if an output is
/// missing or malformed (the run then has to be failed).
void finish_run(const std::filesystem::path& sweep_dir, const SweepManifest& manifest,
                const SweepRun& run);

/// A step failed: the .partial directory becomes .failed (replacing an older one).
/// Returns the log's new path.
std::filesystem::path fail_run(const std::filesystem::path& sweep_dir, const SweepRun& run);

/// The sweep was interrupted: the .partial directory is removed.
void abandon_run(const std::filesystem::path& sweep_dir, const SweepRun& run);

// ---- query sets (one per environment, only when manifest.grid.reloc) ----

struct QueriesPaths {
  std::filesystem::path final_dir;    ///< DIR/queries/<env>
  std::filesystem::path partial_dir;  ///< DIR/queries/<env>.partial
  std::filesystem::path log;          ///< DIR/queries/<env>.log (kept, also on failure)
};

QueriesPaths queries_paths(const std::filesystem::path& sweep_dir, const std::string& env);

/// The query set is complete iff DIR/queries/<env>/queries.json exists.
bool queries_complete(const std::filesystem::path& sweep_dir, const std::string& env);

/// `fpx queries --env ENV -n N --seed S -o DIR/queries/<env>.partial`.
StepCommand queries_step(const std::filesystem::path& sweep_dir, const SweepManifest& manifest,
                         const std::string& env);

/// Removes an old .partial and truncates the log.
void begin_queries(const std::filesystem::path& sweep_dir, const std::string& env);

/// Checks queries.json exists in .partial and renames it to the final directory.
void finish_queries(const std::filesystem::path& sweep_dir, const std::string& env);

/// Removes the .partial directory (failure or interruption).
void abandon_queries(const std::filesystem::path& sweep_dir, const std::string& env);

/// The environments of the grid whose query set still has to be generated
/// (none when reloc is off).
std::vector<std::string> missing_queries(const std::filesystem::path& sweep_dir,
                                         const SweepManifest& manifest);

/// "maze/rcp/seed-1".
std::string run_label(const SweepRun& run);

}  // namespace fpx::evaluation
