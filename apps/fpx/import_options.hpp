#pragma once
// The import options shared by every command that takes a PLAN argument
// (import, info, plot, mesh): any supported file works wherever a plan does.

#include <CLI/CLI.hpp>
#include <string>

#include "fpx/floorplan/import_settings.hpp"

namespace fpx::cli {

/// The CLI's import options are the library's import settings.
using ImportOptions = floorplan::ImportSettings;

/// Adds the PLAN argument (positional `plan`, or an option such as "--env")
/// and the import options to `command`.
void add_import_options(CLI::App& command, ImportOptions& options,
                        const std::string& plan_name = "plan");

}  // namespace fpx::cli
