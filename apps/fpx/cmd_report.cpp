// fpx report DIR -o report.html: the sweep's tables and figures as one
// self-contained HTML page, plus summary.json and CSV tables next to it.

#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "fpx/evaluation/report.hpp"
#include "fpx/floorplan/import.hpp"
#include "fpx/geometry/input_error.hpp"
#include "fpx/geometry/path_checks.hpp"

namespace fpx::cli {

namespace {

struct ReportOptions {
  std::string sweep;
  std::string output;
  evaluation::ReportConfig config;
};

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
  const auto maps = load_maps(sweep);
  const evaluation::Report report =
      evaluation::build_report(sweep, maps, out.filename().string(), o.config);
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
      "floorplan_localization) next to the page. Runs without DONE are listed as missing.");
  c->add_option("dir", o->sweep, "Sweep directory (has manifest.json)")->required();
  c->add_option("-o,--output", o->output,
                "Output HTML file; the JSON and CSV tables go into the same directory")
      ->required();
  c->add_option("--title", o->config.title, "Page title")->capture_default_str();
  c->add_option("--map-width", o->config.map_width_px,
                "Width of each trajectory map [px] (default 320)");
  c->callback([o] { run_report(*o); });
}

}  // namespace fpx::cli
