// fpx sweep --envs maze,warehouse --planners all --seeds 1-5 -j N -o DIR: the
// exploration grid, each run in its own child process (explore, eval reloc,
// eval ate), resumable; --slurm writes a Slurm job array instead. The hidden
// `fpx sweep-task DIR --index I` performs one run (what each array task runs).

#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>

#include "commands.hpp"
#include "fidelity_option.hpp"
#include "fpx/evaluation/experiments/sweep_grid.hpp"
#include "fpx/evaluation/experiments/sweep_runner.hpp"
#include "fpx/evaluation/experiments/sweep_slurm.hpp"
#include "fpx/explorer/explore.hpp"
#include "fpx/floorplan/assets.hpp"
#include "fpx/floorplan/environment.hpp"
#include "fpx/geometry/input_error.hpp"
#include "fpx/geometry/path_checks.hpp"
#include "progress_bar.hpp"

namespace fpx::cli {

namespace {

namespace fs = std::filesystem;
using evaluation::SweepOutcome;

struct SweepOptions {
  std::string envs = "maze,warehouse";
  std::string planners = "all";
  std::string seeds = "1-5";
  std::string duration;  // empty: 30m in the maze, 20m in the warehouse
  std::size_t jobs = std::max(1u, std::thread::hardware_concurrency());
  std::size_t queries_n = 258;
  std::uint64_t queries_seed = 1;
  double d_thresh_m = 5.0;
  bool no_reloc = false;
  bool map_reintegration = false;
  bool slurm = false;
  bool jobs_given = false;
  std::string output;
  std::string fidelity = explorer::to_string(explorer::default_profile());
};

struct TaskOptions {
  std::string dir;
  std::size_t index = 0;
};

// The assets folder the built-in environments and planner presets come from.
fs::path assets_dir() {
  const fs::path dir = floorplan::assets_dir();
  if (!geometry::is_dir(dir / "environments"))
    throw geometry::InputError(dir.string(),
                               "the built-in environments are not found here "
                               "(FPX_ASSETS_DIR names another assets folder)");
  return dir;
}

fs::path absolute_dir(const std::string& text) {
  fs::path p = fs::absolute(text).lexically_normal();
  if (!p.has_filename() && p.has_parent_path()) p = p.parent_path();
  return p;
}

evaluation::SweepGrid make_grid(const SweepOptions& o) {
  const fs::path assets = assets_dir();
  evaluation::SweepGrid g;
  g.envs = evaluation::parse_name_list(o.envs, evaluation::list_yaml_stems(assets / "environments"),
                                       "environment", "--envs");
  g.planners = evaluation::parse_name_list(
      o.planners, evaluation::list_yaml_stems(assets / "planners"), "planner", "--planners");
  for (const auto& p : g.planners) explorer::load_planner_preset(p);  // a broken preset fails now
  g.seeds = evaluation::parse_seed_list(o.seeds);
  for (const auto& env : g.envs) {
    const auto d = o.duration.empty() ? evaluation::default_duration_s(env)
                                      : evaluation::parse_duration_s(o.duration, "--duration");
    if (!d)
      throw geometry::InputError(
          "--duration", "environment '" + env + "' has no default duration: give --duration");
    g.durations_s[env] = *d;
  }
  g.queries_n = o.queries_n;
  g.queries_seed = o.queries_seed;
  g.d_thresh_m = o.d_thresh_m;
  g.reloc = !o.no_reloc;
  g.map_reintegration = o.map_reintegration;
  explorer::read_fidelity(o.fidelity);  // a bad name or file fails now
  // A file is named by its absolute path: the runs start in other directories.
  g.fidelity = fs::is_regular_file(o.fidelity) ? fs::absolute(o.fidelity).string() : o.fidelity;
  return g;
}

std::size_t runs_failed(const SweepOutcome& outcome) {
  std::size_t n = 0;
  for (const auto& f : outcome.failures) n += f.label.rfind("queries/", 0) != 0;
  return n;
}

std::string describe(const evaluation::SweepFailure& f) {
  const std::string why = f.exit_code != 0 ? "exit " + std::to_string(f.exit_code) : f.reason;
  return f.label + " failed in " + f.step + " (" + why + "), log: " + f.log.string();
}

// Draws the bar and prints each new failure above it.
class SweepDisplay {
 public:
  void operator()(const SweepOutcome& o, const std::string& running) {
    for (; reported_ < o.failures.size(); ++reported_)
      std::fprintf(stderr, "\r%-*s\n", static_cast<int>(width_),
                   ("fpx sweep: " + describe(o.failures[reported_])).c_str());
    std::string note = std::to_string(runs_failed(o)) + " failed";
    if (!running.empty()) note += ", running " + running;
    width_ = std::max(width_, note.size() + 60);
    if (note.size() < last_note_) note.append(last_note_ - note.size(), ' ');
    last_note_ = note.size();
    const std::size_t done = o.complete + runs_failed(o);
    if (done == last_done_ && note == last_drawn_) return;
    last_done_ = done;
    last_drawn_ = note;
    bar_(done, o.total, note);
  }

 private:
  ProgressBar bar_{"sweep"};
  std::size_t reported_ = 0;
  std::size_t width_ = 0;
  std::size_t last_note_ = 0;
  std::size_t last_done_ = static_cast<std::size_t>(-1);
  std::string last_drawn_;
};

// Failures are listed; an interruption re-raises its signal after the cleanup.
void conclude(const SweepOutcome& outcome, const fs::path& dir) {
  if (outcome.interrupted_by) {
    std::fprintf(stderr,
                 "\nfpx sweep: interrupted (signal %d): %zu of %zu runs complete in %s; the same "
                 "command resumes\n",
                 outcome.interrupted_by, outcome.complete, outcome.total, dir.c_str());
    std::signal(outcome.interrupted_by, SIG_DFL);
    std::raise(outcome.interrupted_by);
    throw std::runtime_error("interrupted");
  }
  if (!outcome.failures.empty()) {
    std::fprintf(stderr, "fpx sweep: failed:\n");
    for (const auto& f : outcome.failures) std::fprintf(stderr, "  %s\n", describe(f).c_str());
    throw std::runtime_error(std::to_string(runs_failed(outcome)) + " of " +
                             std::to_string(outcome.total) + " runs failed (listed above)");
  }
}

void run_sweep_command(const SweepOptions& o) {
  const evaluation::SweepManifest manifest = evaluation::make_manifest(make_grid(o));
  const fs::path dir = absolute_dir(o.output);
  if (o.slurm) {
    evaluation::SlurmConfig config;
    config.executable = fs::read_symlink("/proc/self/exe").string();
    config.max_parallel = o.jobs_given ? o.jobs : 0;
    const auto script = evaluation::write_slurm_sweep(dir, manifest, config);
    if (!script) {
      std::printf("sweep: all %zu runs in %s are complete; nothing to submit\n",
                  manifest.runs.size(), dir.c_str());
      return;
    }
    std::printf("sweep: wrote %s and %s (%zu runs); submit with:\nsbatch %s\n", script->c_str(),
                (dir / "manifest.json").c_str(), manifest.runs.size(), script->c_str());
    return;
  }
  SweepDisplay display;
  const SweepOutcome outcome = evaluation::run_sweep(
      dir, manifest, {.jobs = o.jobs},
      [&display](const SweepOutcome& so_far, const std::string& note) { display(so_far, note); });
  conclude(outcome, dir);
  std::printf("sweep: %zu runs complete in %s (%zu were complete before)\n", outcome.complete,
              dir.c_str(), outcome.already_complete);
}

void run_task_command(const TaskOptions& o) {
  const fs::path dir = absolute_dir(o.dir);
  const SweepOutcome outcome = evaluation::run_sweep_task(dir, o.index, {}, {});
  conclude(outcome, dir);
  std::printf("sweep-task %zu: %s\n", o.index,
              outcome.already_complete ? "was already complete" : "complete");
}

}  // namespace

void add_sweep_command(CLI::App& app) {
  auto o = std::make_shared<SweepOptions>();
  CLI::App* c = app.add_subcommand(
      "sweep",
      "Run the exploration grid environments x planners x seeds, each run in its own child "
      "process (fpx explore, fpx eval reloc against the environment's query set from fpx "
      "queries, fpx eval ate --align se3), up to -j at a time, into DIR/runs/<env>/<planner>/"
      "seed-<N>/ (run.log holds the children's output). Resumable: a run works in seed-<N>.partial "
      "and is renamed with a DONE marker only when every step succeeded, so the same command "
      "started again (also after SIGKILL) does only the missing runs. DIR/manifest.json fixes the "
      "grid: another grid into the same DIR is an error. Failed runs are listed (their logs kept "
      "in seed-<N>.failed/) and retried by the next start; the exit status is then 1.");
  c->add_option("--envs", o->envs,
                "Comma list of built-in environments (assets/environments/), or all")
      ->capture_default_str();
  c->add_option("--planners", o->planners,
                "Comma list of planner presets (assets/planners/), or all")
      ->capture_default_str();
  c->add_option("--seeds", o->seeds, "Run seeds: a range 1-5, a list 1,3,5, or both 1-3,7")
      ->capture_default_str();
  c->add_option("--duration", o->duration,
                "Simulated duration of every run (30m, 90s, 1h or seconds); default 30m in the "
                "maze and 20m in the warehouse");
  c->add_option("-j,--jobs", o->jobs,
                "Runs at a time (default: the number of CPUs); with --slurm the array's %N "
                "throttle (default: none)")
      ->check(CLI::PositiveNumber)
      ->each([o](const std::string&) { o->jobs_given = true; });
  c->add_option("--queries-n", o->queries_n, "Re-localization queries per environment")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  c->add_option("--queries-seed", o->queries_seed, "Seed of the query sets")->capture_default_str();
  c->add_option("--d-thresh", o->d_thresh_m,
                "Re-localization: pose edges with a residual above this are dropped [m]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  add_fidelity_option(*c, o->fidelity);
  c->add_flag("--no-reloc", o->no_reloc,
              "No query sets and no re-localization step: a run is explore + ATE");
  c->add_flag("--map-reintegration", o->map_reintegration,
              "Every run builds its map again after loop closures (fpx explore "
              "--map-reintegration); recorded in the manifest");
  c->add_flag("--slurm", o->slurm,
              "Do not run: write DIR/manifest.json and the Slurm job array DIR/sweep.sbatch (one "
              "task per incomplete run, each `fpx sweep-task DIR --index I`; the first task of an "
              "environment generates its query set) and print the sbatch command");
  c->add_option("-o,--output", o->output, "Sweep directory (created if missing)")->required();
  c->callback([o] { run_sweep_command(*o); });

  auto t = std::make_shared<TaskOptions>();
  CLI::App* task = app.add_subcommand(
      "sweep-task", "One run of a sweep (what each Slurm array task of fpx sweep --slurm runs)");
  task->group("");  // hidden from fpx --help
  task->add_option("dir", t->dir, "Sweep directory with manifest.json")->required();
  task->add_option("--index", t->index, "Index of the run in manifest.json's runs")->required();
  task->callback([t] { run_task_command(*t); });
}

}  // namespace fpx::cli
