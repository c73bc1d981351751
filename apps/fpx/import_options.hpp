#pragma once
// The import options shared by every command that takes a PLAN argument
// (import, info, plot, mesh): any supported file works wherever a plan does.

#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <vector>

#include "fpx/floorplan/import.hpp"

namespace fpx::cli {

struct ImportOptions {
  std::string input;
  std::string format = "auto";
  double resolution = 0.0;
  std::vector<double> origin;
  std::vector<double> start;
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  std::string mode = "trinary";
  std::string unknown = "occupied";
  int occupied_min = 50;
  double simplify = 0.05;
  double min_passage_width = 0.0;
  std::uint64_t max_pixels = 200'000'000;
  std::vector<std::string> layers;
  std::string units;
  std::string dxf_layers = "auto";  ///< DXF layer policy when no --layer is given: auto|all
  double dangling_wall_thickness = 0.05;
  double min_region_width = 0.3;
  std::vector<std::string> roles;  ///< GeoJSON KEY=VALUE:ROLE rules
  std::string level;               ///< GeoJSON level name or ordinal; empty: the only one

  /// The validated configuration; throws InputError(input, ...) on bad values.
  floorplan::ImportConfig config() const;
  floorplan::Plan import() const;
  /// The plan with its environment (defaults for a plain plan file).
  floorplan::EnvironmentPlan import_environment() const;
};

/// Adds the PLAN argument (positional `plan`, or an option such as "--env")
/// and the import options to `command`.
void add_import_options(CLI::App& command, ImportOptions& options,
                        const std::string& plan_name = "plan");

}  // namespace fpx::cli
