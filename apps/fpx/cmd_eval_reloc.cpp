// fpx eval reloc RUN_DIR --queries QDIR -o OUT: the re-localization metric of
// a run's map against a query set (reloc.json, queries.csv).

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "commands.hpp"
#include "fpx/evaluation/relocalization.hpp"
#include "fpx/geometry/atomic_write.hpp"
#include "fpx/geometry/input_error.hpp"
#include "fpx/geometry/path_checks.hpp"

namespace fpx::cli {
namespace {

struct RelocOptions {
  std::string run;
  std::string queries;
  std::string output;
  std::string align = "posyaw";
  double max_view_angle_deg = 30.0;
  evaluation::RelocalizationConfig config;
};

// The run's environment and world seed from its summary.json (when present),
// which must be the query set's: landmark ids only correspond within one world.
// Returns the run's name, "<environment>/<planner>/seed-<N>" (the folder
// name without a summary: a sweep evaluates runs before renaming them).
std::string check_same_world(const std::filesystem::path& run, const evaluation::QuerySet& set,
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
  const std::string env = j.value("environment", std::string());
  if (!env.empty() && env != set.environment)
    throw geometry::InputError(queries_file, "the queries are of environment '" + set.environment +
                                                 "', the run of '" + env + "'");
  if (j.contains("world_seed") && j["world_seed"].get<std::uint64_t>() != set.world_seed)
    throw geometry::InputError(queries_file,
                               "the queries' world seed differs from the run's (landmarks differ)");
  return env + "/" + j.value("planner", std::string("?")) + "/seed-" +
         std::to_string(j.value("seed", std::uint64_t(0)));
}

void run_reloc(RelocOptions o) {
  const std::filesystem::path run(o.run);
  const std::filesystem::path queries_file = geometry::is_dir(o.queries)
                                                 ? std::filesystem::path(o.queries) / "queries.json"
                                                 : std::filesystem::path(o.queries);
  try {
    o.config.alignment = evaluation::parse_alignment(o.align);
  } catch (const std::invalid_argument&) {
    throw geometry::InputError("--align", "must be none, se3, sim3 or posyaw");
  }
  o.config.max_view_angle_rad = o.max_view_angle_deg * std::numbers::pi / 180.0;
  const auto map = evaluation::read_keyframes_json((run / "keyframes.json").string());
  const evaluation::QuerySet set = evaluation::read_queries_json(queries_file.string());
  const std::string name = check_same_world(run, set, queries_file.string());
  // The run's fidelity decides the matcher: words when its measurements carry them.
  o.config.match = evaluation::detect_match(map);
  if (evaluation::detect_match(set) != o.config.match)
    throw geometry::InputError(queries_file.string(),
                               "the query set and the run were simulated with different "
                               "fidelities (appearance words in one only): regenerate the queries "
                               "with the run's --fidelity");
  const evaluation::RelocalizationResult r =
      evaluation::evaluate_relocalization(map, set, o.config);
  const std::filesystem::path out(o.output);
  std::filesystem::create_directories(out);
  geometry::write_file_atomically((out / "queries.csv").string(),
                                  evaluation::format_relocalization_csv(r));
  geometry::write_file_atomically((out / "reloc.json").string(),
                                  evaluation::format_relocalization_json(r, o.config, name));
  std::printf(
      "%zu of %zu queries localized (%zu map landmarks); error mean %.2f m, median %.2f m\n",
      r.localized, r.queries.size(), r.map_landmarks, r.mean_error_m, r.median_error_m);
  std::printf("error [m]  ");
  for (int b = 0; b < 7; ++b) std::printf(" %d-%d", b, b + 1);
  std::printf("  >=7\nqueries    ");
  for (int b = 0; b < 8; ++b) std::printf(" %3zu", r.histogram[std::size_t(b)]);
  std::printf("\n");
}

}  // namespace

void add_eval_reloc_command(CLI::App& eval) {
  auto o = std::make_shared<RelocOptions>();
  CLI::App* c = eval.add_subcommand(
      "reloc",
      "Re-localization metric: localize every query keyframe in the run's map (landmarks placed "
      "from the optimized keyframes; by appearance words when the run has them, else by landmark "
      "id from a similar viewpoint; RANSAC 3D-3D fit), drop "
      "edges longer than --d-thresh, count a query localized with --min-edges edges, align its "
      "odometry onto the matched map positions and score the mean distance of its keyframes to "
      "ground truth. Writes OUT/reloc.json (number localized, histogram in 1 m bins to 7 m) and "
      "OUT/queries.csv (query,localized,keyframes,edges,inliers,error_m).");
  c->add_option("run", o->run, "Run directory (keyframes.json; summary.json is checked)")
      ->required();
  c->add_option("--queries", o->queries, "Query set: a directory from fpx queries, or queries.json")
      ->required();
  c->add_option("-o,--output", o->output, "Output directory (created if missing)")->required();
  c->add_option("--d-thresh", o->config.d_thresh_m, "Drop edges longer than this [m]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  c->add_option("--min-edges", o->config.min_edges, "Edges needed to localize a query")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  c->add_option("--max-view-angle", o->max_view_angle_deg,
                "A match needs a mapped viewpoint within this angle [deg]")
      ->capture_default_str();
  c->add_option("--align", o->align, "Alignment of a query onto its edges: posyaw, se3, sim3")
      ->capture_default_str();
  c->add_option("--seed", o->config.seed, "Seed of the RANSAC draws")->capture_default_str();
  c->callback([o] { run_reloc(*o); });
}

}  // namespace fpx::cli
