// fpx queries --env ENV [-n 258] [--seed S] -o DIR: the re-localization query
// set of an environment (queries.json, queries.svg, summary.json), shared by
// every planner's run.

#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "commands.hpp"
#include "fidelity_option.hpp"
#include "fpx/explorer/sim/queries.hpp"
#include "fpx/explorer/sim/run_log.hpp"
#include "fpx/floorplan/plan_svg.hpp"
#include "fpx/geometry/atomic_write.hpp"
#include "fpx/geometry/input_error.hpp"
#include "import_options.hpp"
#include "progress_bar.hpp"

namespace fpx::cli {

namespace {

struct QueriesOptions {
  ImportOptions env;
  explorer::QueryConfig config;
  std::uint64_t seed = 1;
  std::uint64_t world_seed = 0;
  std::string output;
  bool progress = false;
  std::string fidelity = explorer::to_string(explorer::default_profile());
};

void run_queries(const QueriesOptions& o) {
  if (o.config.count == 0)
    throw geometry::InputError("-n", "the query set needs at least one query");
  explorer::WorldConfig world_config;
  explorer::QueryConfig config = o.config;
  const explorer::FidelityConfig fidelity =
      apply_fidelity_option(o.fidelity, world_config, config.simulation);
  floorplan::EnvironmentPlan env = o.env.import_environment();
  const std::string env_name = env.environment.name;
  const explorer::World world(std::move(env), world_config, o.world_seed);
  explorer::QueryProgress progress;
  if (o.progress || ::isatty(STDERR_FILENO)) {
    auto bar = std::make_shared<ProgressBar>("queries");
    progress = [bar](std::size_t done, std::size_t total) { (*bar)(done, total); };
  }
  std::vector<explorer::QueryTrajectory> queries;
  try {
    queries = explorer::generate_queries(world, config, o.seed, progress);
  } catch (const std::runtime_error& e) {
    throw geometry::InputError(o.env.input, e.what());
  }

  const std::filesystem::path dir(o.output);
  std::filesystem::create_directories(dir);
  geometry::write_file_atomically(
      (dir / "queries.json").string(),
      explorer::format_queries_json(queries, env_name, o.world_seed, o.seed, o.config));

  // A picture of the set: every query's true path over the plan.
  floorplan::SvgStyle style;
  style.title = env_name + ": " + std::to_string(queries.size()) + " re-localization queries";
  std::size_t keyframes = 0, measurements = 0;
  for (const auto& q : queries) {
    floorplan::SvgPolyline path;
    path.colour = "#d62728";
    if (style.paths.empty()) path.label = "true paths of the queries";
    for (const auto& kf : q.keyframes) {
      path.points.push_back(kf.truth.T_W_B.translation.head<2>());
      measurements += kf.measurements.size();
    }
    keyframes += q.keyframes.size();
    style.paths.push_back(std::move(path));
  }
  floorplan::write_plan_svg(world.plan(), (dir / "queries.svg").string(), style);

  nlohmann::ordered_json j;
  j["format"] = "fpx-queries-summary";
  j["version"] = 1;
  j["environment"] = env_name;
  j["seed"] = o.seed;
  j["world_seed"] = o.world_seed;
  j["queries"] = queries.size();
  j["keyframes"] = keyframes;
  j["keyframes_per_query"] = double(keyframes) / double(queries.size());
  j["measurements_per_keyframe"] = keyframes ? double(measurements) / double(keyframes) : 0.0;
  j["fidelity"] = explorer::fidelity_json(fidelity);
  geometry::write_file_atomically((dir / "summary.json").string(), j.dump(2) + "\n");
  std::cout << "wrote " << queries.size() << " queries (" << keyframes << " keyframes) to "
            << (dir / "queries.json").string() << '\n';
}

}  // namespace

void add_queries_command(CLI::App& app) {
  auto o = std::make_shared<QueriesOptions>();
  CLI::App* c = app.add_subcommand(
      "queries",
      "Generate the re-localization query set of an environment: short trajectories (about 7 s, "
      "2.5 m) from seeded random start points, heights and headings, each flown with its own "
      "drifting odometry and noisy landmark measurements. Every planner's map is evaluated "
      "against the same set (fpx eval reloc). Writes DIR/queries.json, queries.svg and "
      "summary.json.");
  add_import_options(*c, o->env, "--env");
  c->add_option("-n,--count", o->config.count, "Number of queries")->capture_default_str();
  c->add_option("--seed", o->seed, "Seed of the query set")->capture_default_str();
  c->add_option("--world-seed", o->world_seed,
                "Seed of the world: landmarks, as-built draws (must match the runs': fpx explore "
                "--world-seed)")
      ->capture_default_str();
  c->add_option("--length", o->config.length_m, "Length of each query [m]")->capture_default_str();
  c->add_option("--query-duration", o->config.duration_s, "Flight time of each query [s]")
      ->capture_default_str();
  c->add_option("-o,--output", o->output, "Output directory (created if missing)")->required();
  add_fidelity_option(*c, o->fidelity);
  c->add_flag("--progress", o->progress,
              "Show the progress bar even when stderr is not a terminal");
  c->callback([o] { run_queries(*o); });
}

}  // namespace fpx::cli
