#pragma once
// The grid of an exploration sweep (environments x planners x seeds) and the
// parsing of its command-line lists. Bad lists throw geometry::InputError with
// the option's name as the "file".

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace fpx::evaluation {

struct SweepGrid {
  std::vector<std::string> envs;              ///< environment names, in run order
  std::vector<std::string> planners;          ///< planner preset names, in run order
  std::vector<std::uint64_t> seeds;           ///< run seeds, in run order
  std::map<std::string, double> durations_s;  ///< [s] simulated duration per environment
  std::size_t queries_n = 258;                ///< [queries] re-localization queries per env
  std::uint64_t queries_seed = 1;             ///< seed of the query set
  double d_thresh_m = 5.0;                    ///< [m] re-localization edge residual threshold
  bool reloc = true;                          ///< false: no queries, no re-localization step
  /// The fidelity every run and query set is simulated with: a profile name
  /// or the absolute path of a fidelity YAML (fpx explore --fidelity).
  std::string fidelity = "realistic";
  /// Every run builds its map again after loop closures (fpx explore --map-reintegration).
  bool map_reintegration = false;
};

/// One run of the grid; `dir` is relative to the sweep directory.
struct SweepRun {
  std::string env;
  std::string planner;
  std::uint64_t seed = 0;
  std::string dir;  ///< "runs/<env>/<planner>/seed-<N>"
};

/// "1-5", "3", "1,3,5", "1-3,7": ascending or not, but no empty item, no
/// reversed range (5-1) and no seed twice.
std::vector<std::uint64_t> parse_seed_list(const std::string& text);

/// "all" (every name of `available`, in its order) or a comma list of names
/// from `available`; `what` names the kind ("planner", "environment") and
/// `option` is the option reported as the error's file.
std::vector<std::string> parse_name_list(const std::string& text,
                                         const std::vector<std::string>& available,
                                         const std::string& what, const std::string& option);

/// The stems of the *.yaml files in `dir`, sorted; empty when `dir` is absent.
std::vector<std::string> list_yaml_stems(const std::filesystem::path& dir);

/// "30m", "90s", "1h" or plain seconds ("1800") -> seconds.
double parse_duration_s(const std::string& text, const std::string& option);

/// The sweep's default simulated duration of a built-in environment: maze
/// 1800 s, warehouse 1200 s; nullopt for any other.
std::optional<double> default_duration_s(const std::string& env);

/// "runs/<env>/<planner>/seed-<N>".
std::string run_dir_name(const std::string& env, const std::string& planner, std::uint64_t seed);

/// Every run, environment-major, then planner, then seed.
std::vector<SweepRun> expand_grid(const SweepGrid& grid);

}  // namespace fpx::evaluation
