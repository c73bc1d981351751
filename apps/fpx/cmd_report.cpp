// fpx report DIR -o report.html: the sweep's tables and figures as one
// self-contained HTML page, plus summary.json and CSV tables next to it.

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "fpx/evaluation/report/report.hpp"
#include "fpx/floorplan/import.hpp"
#include "fpx/geometry/input_error.hpp"
#include "fpx/geometry/path_checks.hpp"

namespace fpx::cli {

namespace {

struct ReportOptions {
  std::string sweep;
  std::string output;
  std::string baseline = "rcp";  ///< "none": no comparison
  bool baseline_given = false;   ///< --baseline on the command line: it must be in the sweep
  evaluation::ReportConfig config;
};

// --baseline: "none" or a planner of the sweep (the default rcp may be absent).
void set_baseline(const ReportOptions& o, const evaluation::SweepResults& sweep,
                  evaluation::BaselineConfig& baseline) {
  baseline.planner = o.baseline == "none" ? "" : o.baseline;
  if (!o.baseline_given || baseline.planner.empty()) return;
  const auto& planners = sweep.planners;
  if (std::find(planners.begin(), planners.end(), baseline.planner) != planners.end()) return;
  std::string list;
  for (const std::string& p : planners) list += (list.empty() ? "" : ", ") + p;
  throw geometry::InputError((std::filesystem::path(o.sweep) / "manifest.json").string(),
                             "--baseline '" + baseline.planner +
                                 "' is not a planner of the sweep (planners: " + list + ")");
}

/// The plan of each environment for the trajectory maps: the name in the runs'
/// summary.json ("maze", "warehouse" or an environment file), imported like --env.
std::map<std::string, evaluation::EnvironmentMap> load_maps(const evaluation::SweepResults& sweep) {
  std::map<std::string, evaluation::EnvironmentMap> maps;
  for (const std::string& env : sweep.envs) {
    std::string name = env;
    for (const auto& r : sweep.runs)
      if (r.env == env && r.status == evaluation::RunStatus::kComplete) {
        name = r.summary.environment;
        break;
      }
    evaluation::EnvironmentMap m;
    try {
      const floorplan::EnvironmentPlan e = floorplan::import_environment(name);
      m.free.push_back(e.plan.free);
      for (const auto& o : e.plan.obstacles) m.obstacles.push_back(o.footprint);
    } catch (const geometry::InputError& e) {
      m.unavailable = "'" + name + "': " + e.what();
    }
    maps[env] = std::move(m);
  }
  return maps;
}

void run_report(const ReportOptions& o) {
  const std::filesystem::path out(o.output);
  if (out.filename().empty() || geometry::is_dir(out))
    throw geometry::InputError(o.output, "-o must name the HTML file, e.g. out/report.html");
  const evaluation::SweepResults sweep = evaluation::read_sweep(o.sweep);
  evaluation::ReportConfig config = o.config;
  set_baseline(o, sweep, config.aggregate.baseline);
  const auto maps = load_maps(sweep);
  const evaluation::Report report =
      evaluation::build_report(sweep, maps, out.filename().string(), config);
  evaluation::write_report(report, out.parent_path());
  std::size_t complete = 0;
  for (const auto& r : sweep.runs) complete += r.status == evaluation::RunStatus::kComplete;
  std::cout << "wrote " << o.output << " (" << complete << " of " << sweep.runs.size()
            << " runs complete) and " << report.files.size() - 1 << " tables in "
            << (out.parent_path().empty() ? std::string(".") : out.parent_path().string()) << '\n';
}

}  // namespace

void add_report_command(CLI::App& app) {
  auto o = std::make_shared<ReportOptions>();
  CLI::App* c = app.add_subcommand(
      "report",
      "Report a sweep (fpx sweep -o DIR) as one self-contained HTML page with inline SVG "
      "figures: re-localization error histograms (mean and 95 % CI over seeds), queries "
      "localized and runs diverged, ATE box plots, coverage over time, localized keyframes per "
      "query, floor-plan localization error and top-down maps with trajectories. Writes "
      "summary.json (every aggregated number) and CSV tables (runs, reloc_localized, "
      "reloc_histogram, reloc_heatmap, ate, ate_boxes, coverage_final, coverage_curve, "
      "floorplan_localization, baseline_ratios) next to the page. Every planner is compared "
      "with the baseline (--baseline) seed by seed: the ratio of means of queries localized "
      "within 1 m, of queries localized, of the final coverage and of the time to cover "
      "--coverage-fraction of the free area (over the seeds where both runs get there), with a "
      "paired percentile bootstrap interval. Runs without DONE are listed as missing.");
  c->add_option("dir", o->sweep, "Sweep directory (has manifest.json)")->required();
  c->add_option("-o,--output", o->output,
                "Output HTML file; the JSON and CSV tables go into the same directory")
      ->required();
  c->add_option("--title", o->config.title, "Page title")->capture_default_str();
  c->add_option("--map-width", o->config.map_width_px,
                "Width of each trajectory map [px] (default 320)");
  auto& bootstrap = o->config.aggregate.baseline.bootstrap;
  c->add_option("--baseline", o->baseline,
                "Planner every other one is compared with, seed by seed, or 'none' (default "
                "rcp, skipped when the sweep has no rcp runs)")
      ->each([o](const std::string&) { o->baseline_given = true; });
  c->add_option("--bootstrap-resamples", bootstrap.resamples,
                "Bootstrap resamples of each ratio's interval (>= 100)")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t{100}, std::size_t{100000000}));
  c->add_option("--bootstrap-seed", bootstrap.seed, "Seed of the bootstrap's resampling")
      ->capture_default_str();
  c->add_option("--coverage-fraction", o->config.aggregate.baseline.coverage_fraction,
                "Share of the free area whose time to cover is reported and compared, in (0, 1]")
      ->capture_default_str()
      ->check(CLI::Validator(
          [](const std::string& value) {
            double f = 0.0;
            const bool number = CLI::detail::lexical_cast(value, f);
            return number && f > 0.0 && f <= 1.0 ? std::string()
                                                 : "must be a number in (0, 1], got " + value;
          },
          "in (0, 1]"));
  c->callback([o] { run_report(*o); });
}

}  // namespace fpx::cli
