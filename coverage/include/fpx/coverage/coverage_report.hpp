#pragma once
// Coverage report files: report.json, coverage.csv, coverage.svg, heatmap.csv
// and a self-contained report.html (inline SVG, tables, coverage charts).

#include <string>
#include <vector>

#include "fpx/coverage/coverage_exact.hpp"

namespace fpx::coverage {

/// Everything a report shows (views, not owned).
struct CoverageReport {
  const floorplan::Plan& plan;
  const CoverageResult& result;
  const std::vector<PoseSample>& samples;  // the evaluated poses (drawn as the trajectory)
  CoverageSensor sensor;                   // as used
  SamplingConfig sampling;                 // as used
  std::string plan_file;
  std::string trajectory_file;
};

struct CoverageSvgStyle {
  double pixels_per_metre = 20.0;  // output scale [px/m]
  double margin_m = 1.0;           // border around the plan [m]
  bool heat_map = false;           // draw how often each cell was seen under the seen shading
  std::string title;               // empty: the plan file name
};

std::string coverage_report_json(const CoverageReport& report);
/// "t_s,distance_m,area_fraction,wall_fraction,inside" then one line per sample.
std::string coverage_csv(const CoverageResult& result);
/// The heat map as CSV: one line per row, top row first; -1 for cells outside the free region.
std::string heat_map_csv(const HeatMap& heat);
std::string coverage_svg(const CoverageReport& report, const CoverageSvgStyle& style);
/// A line chart of area and wall fraction against time (by_distance = false)
/// or distance travelled.
std::string coverage_chart_svg(const CoverageResult& result, bool by_distance);
std::string coverage_report_html(const CoverageReport& report, const CoverageSvgStyle& style);

/// Creates `dir` and writes report.json, coverage.csv, coverage.svg,
/// heatmap.csv and report.html in it, each atomically. InputError on failure.
void write_coverage_report(const std::string& dir, const CoverageReport& report,
                           const CoverageSvgStyle& style);

}  // namespace fpx::coverage
