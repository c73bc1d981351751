#include "fpx/evaluation/experiments/sweep_slurm.hpp"

#include "fpx/evaluation/experiments/sweep_runs.hpp"
#include "fpx/geometry/atomic_write.hpp"
#include "fpx/geometry/input_error.hpp"
#include "process.hpp"

namespace fpx::evaluation {

namespace fs = std::filesystem;
using geometry::InputError;

namespace {

std::string shell_quoted(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

std::string slurm_array_spec(const std::vector<std::size_t>& indices, std::size_t max_parallel) {
  std::string spec;
  for (std::size_t i = 0; i < indices.size();) {
    std::size_t j = i;
    while (j + 1 < indices.size() && indices[j + 1] == indices[j] + 1) ++j;
    if (!spec.empty()) spec += ',';
    spec += std::to_string(indices[i]);
    if (j > i) spec += "-" + std::to_string(indices[j]);
    i = j + 1;
  }
  if (max_parallel > 0) spec += "%" + std::to_string(max_parallel);
  return spec;
}

std::string slurm_script(const fs::path& sweep_dir, const std::vector<std::size_t>& indices,
                         const SlurmConfig& config) {
  const std::string dir = sweep_dir.string();
  std::string s;
  s += "#!/bin/bash\n";
  s += "# fpx sweep as a Slurm job array: one task per incomplete run of " + dir +
       "/manifest.json.\n";
  s += "# Submit with: sbatch " + dir + "/sweep.sbatch\n";
  s += "# Each task runs one run with the sweep's atomic protocol (work in seed-N.partial,\n";
  s += "# DONE, rename). The first task of an environment generates its query set under a\n";
  s += "# lock in .locks/ while the others wait. A complete run is skipped; writing the\n";
  s += "# script again (fpx sweep ... --slurm) lists only the runs still to do.\n";
  s += "#SBATCH --job-name=" + config.job_name + "\n";
  s += "#SBATCH --array=" + slurm_array_spec(indices, config.max_parallel) + "\n";
  s += "#SBATCH --ntasks=1\n";
  s += "#SBATCH --cpus-per-task=" + std::to_string(config.cpus_per_task) + "\n";
  s += "#SBATCH --output=" + dir + "/slurm/%A_%a.out\n";
  s += "set -eu\n";
  s += "exec " + shell_quoted(config.executable) + " sweep-task " + shell_quoted(dir) +
       " --index \"$SLURM_ARRAY_TASK_ID\"\n";
  return s;
}

std::optional<fs::path> write_slurm_sweep(const fs::path& sweep_dir, const SweepManifest& manifest,
                                          const SlurmConfig& config) {
  const std::string dir = sweep_dir.string();
  if (!sweep_dir.is_absolute() || dir.find_first_of(" \t\n%") != std::string::npos)
    throw InputError(dir, "--slurm needs a directory path without whitespace or '%'");
  std::error_code ec;
  fs::create_directories(sweep_dir, ec);
  if (ec) throw InputError(dir, "cannot be created: " + ec.message());
  const process::FileLock lock(sweep_dir / ".lock", process::FileLock::Mode::kExclusive, false);
  if (!lock.held())
    throw InputError(dir,
                     "another fpx sweep (or a Slurm task of one) is working in this directory");
  establish_manifest(sweep_dir, manifest);
  fs::create_directories(sweep_dir / "slurm", ec);
  if (ec) throw InputError((sweep_dir / "slurm").string(), "cannot be created: " + ec.message());
  remove_stale(sweep_dir, manifest);
  const SweepStatus status = scan_sweep(sweep_dir, manifest);
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < status.states.size(); ++i)
    if (status.states[i] != RunState::kComplete) todo.push_back(i);
  const fs::path script = sweep_dir / "sweep.sbatch";
  if (todo.empty()) {
    fs::remove(script, ec);
    return std::nullopt;
  }
  geometry::write_file_atomically(script.string(), slurm_script(sweep_dir, todo, config));
  return script;
}

}  // namespace fpx::evaluation
