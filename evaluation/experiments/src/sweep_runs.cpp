#include "fpx/evaluation/experiments/sweep_runs.hpp"

#include <charconv>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "fpx/geometry/atomic_write.hpp"
#include "fpx/geometry/input_error.hpp"

namespace fpx::evaluation {

namespace fs = std::filesystem;
using geometry::InputError;

namespace {

std::string shortest(double v) {
  char buf[64];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

fs::path with_suffix(const fs::path& dir, const char* suffix) {
  return dir.parent_path() / (dir.filename().string() + suffix);
}

bool remove_tree(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(path, ec))) return false;
  fs::remove_all(path, ec);
  if (ec) throw InputError(path.string(), "cannot be removed: " + ec.message());
  return true;
}

void rename_dir(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::rename(from, to, ec);
  if (ec)
    throw InputError(from.string(), "cannot be renamed to " + to.string() + ": " + ec.message());
}

std::string read_all(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "is missing");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string command_line(const StepCommand& step) {
  std::string s = "fpx";
  for (const auto& a : step.args) s += " " + a;
  return s;
}

}  // namespace

std::string run_label(const SweepRun& run) {
  return run.env + "/" + run.planner + "/seed-" + std::to_string(run.seed);
}

RunPaths run_paths(const fs::path& sweep_dir, const SweepRun& run) {
  RunPaths p;
  p.final_dir = sweep_dir / run.dir;
  p.partial_dir = with_suffix(p.final_dir, ".partial");
  p.failed_dir = with_suffix(p.final_dir, ".failed");
  p.log = p.partial_dir / "run.log";
  return p;
}

RunState run_state(const fs::path& sweep_dir, const SweepRun& run) {
  const RunPaths p = run_paths(sweep_dir, run);
  if (fs::is_regular_file(p.final_dir / "DONE")) return RunState::kComplete;
  if (fs::exists(p.partial_dir) || fs::exists(p.final_dir)) return RunState::kPartial;
  if (fs::exists(p.failed_dir)) return RunState::kFailed;
  return RunState::kMissing;
}

SweepStatus scan_sweep(const fs::path& sweep_dir, const SweepManifest& manifest) {
  SweepStatus s;
  for (const SweepRun& run : manifest.runs) {
    const RunState state = run_state(sweep_dir, run);
    s.states.push_back(state);
    switch (state) {
      case RunState::kComplete:
        ++s.complete;
        break;
      case RunState::kPartial:
        ++s.partial;
        break;
      case RunState::kFailed:
        ++s.failed;
        break;
      case RunState::kMissing:
        ++s.missing;
        break;
    }
  }
  return s;
}

std::size_t remove_stale(const fs::path& sweep_dir, const SweepManifest& manifest) {
  std::size_t removed = 0;
  for (const SweepRun& run : manifest.runs) {
    const RunPaths p = run_paths(sweep_dir, run);
    removed += remove_tree(p.partial_dir);
    if (!fs::is_regular_file(p.final_dir / "DONE")) removed += remove_tree(p.final_dir);
  }
  for (const auto& env : manifest.grid.envs)
    removed += remove_tree(queries_paths(sweep_dir, env).partial_dir);
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(sweep_dir, ec))
    if (entry.path().filename().string().rfind("manifest.json.tmp.", 0) == 0)
      removed += remove_tree(entry.path());
  return removed;
}

std::vector<StepCommand> run_steps(const fs::path& sweep_dir, const SweepManifest& manifest,
                                   const SweepRun& run) {
  const RunPaths p = run_paths(sweep_dir, run);
  const std::string dir = p.partial_dir.string();
  std::vector<std::string> explore{"explore",
                                   "--env",
                                   run.env,
                                   "--planner",
                                   run.planner,
                                   "--seed",
                                   std::to_string(run.seed),
                                   "--duration",
                                   shortest(manifest.grid.durations_s.at(run.env)),
                                   "--fidelity",
                                   manifest.grid.fidelity};
  if (manifest.grid.map_reintegration) explore.push_back("--map-reintegration");
  explore.insert(explore.end(), {"-o", dir});
  std::vector<StepCommand> steps;
  steps.push_back({"explore", std::move(explore), {}, p.log});
  if (manifest.grid.reloc)
    steps.push_back({"reloc",
                     {"eval", "reloc", dir, "--queries",
                      queries_paths(sweep_dir, run.env).final_dir.string(), "--d-thresh",
                      shortest(manifest.grid.d_thresh_m), "-o", (p.partial_dir / "reloc").string()},
                     {},
                     p.log});
  steps.push_back({"ate",
                   {"eval", "ate", "--gt", (p.partial_dir / "gt.tum").string(), "--est",
                    (p.partial_dir / "est.tum").string(), "--align", "se3", "--json"},
                   p.partial_dir / "ate.json",
                   p.log});
  return steps;
}

void begin_run(const fs::path& sweep_dir, const SweepRun& run) {
  const RunPaths p = run_paths(sweep_dir, run);
  remove_tree(p.partial_dir);
  remove_tree(p.failed_dir);
  if (!fs::is_regular_file(p.final_dir / "DONE")) remove_tree(p.final_dir);
  std::error_code ec;
  fs::create_directories(p.partial_dir, ec);
  if (ec) throw InputError(p.partial_dir.string(), "cannot be created: " + ec.message());
}

void finish_run(const fs::path& sweep_dir, const SweepManifest& manifest, const SweepRun& run) {
  const RunPaths p = run_paths(sweep_dir, run);
  const auto check_json = [](const fs::path& path, const char* key) {
    try {
      if (!nlohmann::json::parse(read_all(path)).contains(key))
        throw InputError(path.string(), std::string("has no '") + key + "'");
    } catch (const nlohmann::json::exception& e) {
      throw InputError(path.string(), std::string("is not valid JSON: ") + e.what());
    }
  };
  check_json(p.partial_dir / "summary.json", "free_area_fraction");
  check_json(p.partial_dir / "ate.json", "translation");
  if (manifest.grid.reloc) check_json(p.partial_dir / "reloc" / "reloc.json", "localized");
  nlohmann::ordered_json done{{"env", run.env}, {"planner", run.planner}, {"seed", run.seed}};
  done["steps"] = nlohmann::ordered_json::array();
  for (const StepCommand& step : run_steps(sweep_dir, manifest, run))
    done["steps"].push_back(command_line(step));
  geometry::write_file_atomically((p.partial_dir / "DONE").string(), done.dump(2) + "\n");
  rename_dir(p.partial_dir, p.final_dir);
}

fs::path fail_run(const fs::path& sweep_dir, const SweepRun& run) {
  const RunPaths p = run_paths(sweep_dir, run);
  if (!fs::exists(p.partial_dir)) return p.log;
  remove_tree(p.failed_dir);
  rename_dir(p.partial_dir, p.failed_dir);
  return p.failed_dir / "run.log";
}

void abandon_run(const fs::path& sweep_dir, const SweepRun& run) {
  remove_tree(run_paths(sweep_dir, run).partial_dir);
}

QueriesPaths queries_paths(const fs::path& sweep_dir, const std::string& env) {
  QueriesPaths p;
  p.final_dir = sweep_dir / "queries" / env;
  p.partial_dir = sweep_dir / "queries" / (env + ".partial");
  p.log = sweep_dir / "queries" / (env + ".log");
  return p;
}

bool queries_complete(const fs::path& sweep_dir, const std::string& env) {
  return fs::is_regular_file(queries_paths(sweep_dir, env).final_dir / "queries.json");
}

StepCommand queries_step(const fs::path& sweep_dir, const SweepManifest& manifest,
                         const std::string& env) {
  const QueriesPaths p = queries_paths(sweep_dir, env);
  return {"queries",
          {"queries", "--env", env, "-n", std::to_string(manifest.grid.queries_n), "--seed",
           std::to_string(manifest.grid.queries_seed), "--fidelity", manifest.grid.fidelity, "-o",
           p.partial_dir.string()},
          {},
          p.log};
}

void begin_queries(const fs::path& sweep_dir, const std::string& env) {
  const QueriesPaths p = queries_paths(sweep_dir, env);
  remove_tree(p.partial_dir);
  if (!queries_complete(sweep_dir, env)) remove_tree(p.final_dir);
  std::error_code ec;
  fs::create_directories(p.log.parent_path(), ec);
  std::ofstream(p.log, std::ios::trunc);
}

void finish_queries(const fs::path& sweep_dir, const std::string& env) {
  const QueriesPaths p = queries_paths(sweep_dir, env);
  if (!fs::is_regular_file(p.partial_dir / "queries.json"))
    throw InputError((p.partial_dir / "queries.json").string(), "was not written by fpx queries");
  rename_dir(p.partial_dir, p.final_dir);
}

void abandon_queries(const fs::path& sweep_dir, const std::string& env) {
  remove_tree(queries_paths(sweep_dir, env).partial_dir);
}

std::vector<std::string> missing_queries(const fs::path& sweep_dir, const SweepManifest& manifest) {
  std::vector<std::string> envs;
  if (!manifest.grid.reloc) return envs;
  for (const auto& env : manifest.grid.envs)
    if (!queries_complete(sweep_dir, env)) envs.push_back(env);
  return envs;
}

}  // namespace fpx::evaluation
