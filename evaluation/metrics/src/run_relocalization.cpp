#include "fpx/evaluation/metrics/run_relocalization.hpp"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "fpx/evaluation/metrics/keyframe_records.hpp"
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
  const std::filesystem::path summary = run / "summary.json";
  std::ifstream in(summary);
  if (!in) return run.string();  // a bare keyframes.json folder
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw geometry::InputError(summary.string(), std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object()) throw geometry::InputError(summary.string(), "not a JSON object");
  try {
    const std::string env = j.value("environment", std::string());
    if (!env.empty() && env != set.environment)
      throw geometry::InputError(queries_file, "the queries are of environment '" +
                                                   set.environment + "', the run of '" + env + "'");
    if (j.contains("world_seed") && j["world_seed"].get<std::uint64_t>() != set.world_seed)
      throw geometry::InputError(
          queries_file, "the queries' world seed differs from the run's (landmarks differ)");
    return env + "/" + j.value("planner", std::string("?")) + "/seed-" +
           std::to_string(j.value("seed", std::uint64_t(0)));
  } catch (const nlohmann::json::exception& e) {
    throw geometry::InputError(summary.string(), std::string("unexpected content: ") + e.what());
  }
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
