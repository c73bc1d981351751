// fpx: floor-plan exploration toolkit command line. Thin: parses, calls the
// libraries, prints.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "commands.hpp"
#include "fpx/geometry/input_error.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "fpx: import floor plans, compute coverage routes, simulate exploration planners and "
      "evaluate the maps they build.",
      "fpx"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "fpx 0.1.0");
  fpx::cli::add_import_command(app);
  fpx::cli::add_info_command(app);
  fpx::cli::add_plot_command(app);
  fpx::cli::add_mesh_command(app);
  fpx::cli::add_eval_command(app);
  fpx::cli::add_tsp_command(app);
  fpx::cli::add_coverage_command(app);
  fpx::cli::add_route_command(app);
  fpx::cli::add_simulate_command(app);
  fpx::cli::add_explore_command(app);
  fpx::cli::add_localize_command(app);
  fpx::cli::add_report_command(app);
  fpx::cli::add_sweep_command(app);
  fpx::cli::add_queries_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const fpx::geometry::InputError& e) {
    std::fprintf(stderr, "fpx: error: %s: %s\n", e.file().c_str(), e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fpx: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
