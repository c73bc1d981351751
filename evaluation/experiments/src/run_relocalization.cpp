#include "fpx/evaluation/experiments/run_relocalization.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>

#include "fpx/evaluation/metrics/keyframe_records.hpp"
#include "fpx/explorer/run_summary_record.hpp"
#include "fpx/geometry/atomic_write.hpp"
#include "fpx/geometry/input_error.hpp"
#include "fpx/geometry/path_checks.hpp"

namespace fpx::evaluation {

namespace {

// The run's environment and world seed from its summary.json (when present),
// which must be the query set's: landmark ids only correspond within one world.
// Returns the run's name, "<environment>/<planner>/seed-<N>" (the folder
// name without a summary: a sweep evaluates runs before renaming them).
std::string check_same_world(const std::filesystem::path& run, const QuerySet& set,
                             const std::string& queries_file) {
  const std::filesystem::path summary_file = run / "summary.json";
  if (!std::filesystem::exists(summary_file)) return run.string();  // a bare keyframes.json folder
  const explorer::RunSummary summary = explorer::read_run_summary(summary_file.string());
  if (summary.environment != set.environment)
    throw geometry::InputError(queries_file, "the queries are of environment '" + set.environment +
                                                 "', the run of '" + summary.environment + "'");
  if (summary.world_seed != set.world_seed)
    throw geometry::InputError(queries_file,
                               "the queries' world seed differs from the run's (landmarks differ)");
  const std::string planner = summary.planner.empty() ? "?" : summary.planner;
  return summary.environment + "/" + planner + "/seed-" + std::to_string(summary.seed);
}

}  // namespace

RunRelocalization evaluate_run_relocalization(const std::string& run_dir,
                                              const std::string& queries,
                                              RelocalizationConfig config) {
  const std::filesystem::path run(run_dir);
  const std::filesystem::path queries_file = geometry::is_dir(queries)
                                                 ? std::filesystem::path(queries) / "queries.json"
                                                 : std::filesystem::path(queries);
  const auto map = read_keyframes_json((run / "keyframes.json").string());
  const QuerySet set = read_queries_json(queries_file.string());
  RunRelocalization out;
  out.name = check_same_world(run, set, queries_file.string());
  // The run's fidelity decides the matcher: words when its measurements carry them.
  config.match = detect_match(map);
  if (detect_match(set) != config.match)
    throw geometry::InputError(queries_file.string(),
                               "the query set and the run were simulated with different "
                               "fidelities (appearance words in one only): regenerate the queries "
                               "with the run's --fidelity");
  out.result = evaluate_relocalization(map, set, config);
  out.config = config;
  return out;
}

void write_run_relocalization(const std::string& out_dir, const RunRelocalization& r) {
  const std::filesystem::path out(out_dir);
  std::filesystem::create_directories(out);
  geometry::write_file_atomically((out / "queries.csv").string(),
                                  format_relocalization_csv(r.result));
  geometry::write_file_atomically((out / "reloc.json").string(),
                                  format_relocalization_json(r.result, r.config, r.name));
}

}  // namespace fpx::evaluation
