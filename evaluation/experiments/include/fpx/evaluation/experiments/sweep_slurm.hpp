#pragma once
// A Slurm job array for a sweep: one array task per incomplete run, each
// running `fpx sweep-task DIR --index $SLURM_ARRAY_TASK_ID` (the atomic
// protocol of sweep_runs.hpp). There is no separate queries job: the first
// task of an environment generates its query set under a lock in DIR/.locks
// while the environment's other tasks wait for it.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "fpx/evaluation/experiments/sweep_manifest.hpp"

namespace fpx::evaluation {

struct SlurmConfig {
  std::string executable;        ///< absolute path of the fpx binary the tasks run
  std::size_t max_parallel = 0;  ///< [tasks] the array's %N throttle; 0: none
  std::string job_name = "fpx-sweep";
  std::size_t cpus_per_task = 1;  ///< [cpus]
};

/// "0-3,5,8-9" of sorted, distinct indices, then "%N" when max_parallel > 0.
std::string slurm_array_spec(const std::vector<std::size_t>& indices, std::size_t max_parallel);

/// The sbatch script (bash) for `indices` of the sweep in `sweep_dir` (absolute);
/// task output goes to DIR/slurm/<job>_<task>.out.
std::string slurm_script(const std::filesystem::path& sweep_dir,
                         const std::vector<std::size_t>& indices, const SlurmConfig& config);

/// Takes DIR/.lock, writes or checks the manifest, removes stale partial
/// results, then writes DIR/sweep.sbatch (atomically) for the incomplete runs
/// and creates DIR/slurm/. Returns the script's path, or nullopt when every
/// run is already complete (no script is written then). `sweep_dir` must be
/// absolute and free of whitespace and '%' (Slurm's #SBATCH lines).
std::optional<std::filesystem::path> write_slurm_sweep(const std::filesystem::path& sweep_dir,
                                                       const SweepManifest& manifest,
                                                       const SlurmConfig& config);

}  // namespace fpx::evaluation
