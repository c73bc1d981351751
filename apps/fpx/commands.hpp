#pragma once
// Each `fpx <command>` lives in its own cmd_<name>.cpp and registers itself on
// the root app here. Commands report bad input by throwing
// fpx::geometry::InputError; main() prints it as one line and exits with 2.

#include <CLI/CLI.hpp>

namespace fpx::cli {

void add_import_command(CLI::App& app);
void add_info_command(CLI::App& app);
void add_plot_command(CLI::App& app);
void add_mesh_command(CLI::App& app);
void add_eval_command(CLI::App& app);
void add_tsp_command(CLI::App& app);
void add_coverage_command(CLI::App& app);
void add_route_command(CLI::App& app);
void add_simulate_command(CLI::App& app);
void add_explore_command(CLI::App& app);
void add_localize_command(CLI::App& app);
void add_report_command(CLI::App& app);
void add_sweep_command(CLI::App& app);
void add_queries_command(CLI::App& app);
/// `fpx eval reloc`, a subcommand of `fpx eval` (cmd_eval_reloc.cpp).
void add_eval_reloc_command(CLI::App& eval);

}  // namespace fpx::cli
