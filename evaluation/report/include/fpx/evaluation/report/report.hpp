#pragma once
// `fpx report`: one self-contained HTML page (inline CSS and SVG, no script)
// with the seed thesis' chapter 6 tables and figures for a sweep, plus
// summary.json (every aggregated number) and CSV tables next to it.
//
// The report is built in memory first; write_report() then writes each file
// atomically, so a bad input never leaves half-written output.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "fpx/evaluation/experiments/sweep_aggregate.hpp"
#include "fpx/evaluation/experiments/sweep_results.hpp"
#include "fpx/geometry/polygon.hpp"

namespace fpx::evaluation {

/// The plan of an environment for the trajectory maps (loaded by the caller:
/// evaluation does not read floor plans).
struct EnvironmentMap {
  std::vector<geometry::PolygonWithHoles> free;  ///< free space; walls are its boundary [m]
  std::vector<geometry::Ring> obstacles;         ///< raised obstacles [m]
  std::string unavailable;  ///< non-empty: why there is no plan (the map shows only trajectories)
};

struct ReportConfig {
  std::string title = "fpx sweep report";
  AggregateConfig aggregate;
  double map_width_px = 320.0;        ///< width of each trajectory map [px]
  std::size_t max_map_points = 3000;  ///< trajectories are thinned to this many poses
};

struct ReportFile {
  std::string name;  ///< file name inside the output directory
  std::string content;
};

struct Report {
  SweepAggregate aggregate;
  std::vector<ReportFile> files;  ///< the HTML page first, then summary.json and the CSVs
};

/// Builds every output file. `html_name` is the page's file name (e.g. report.html).
/// Throws geometry::InputError on malformed trajectories or inconsistent runs.
Report build_report(const SweepResults& sweep, const std::map<std::string, EnvironmentMap>& maps,
                    const std::string& html_name, const ReportConfig& config = {});

/// Writes each file of the report into `dir` atomically (created if missing).
void write_report(const Report& report, const std::filesystem::path& dir);

}  // namespace fpx::evaluation
