#pragma once
// The pieces of build_report(): the HTML page and the tables (summary.json, CSVs).

#include <map>
#include <string>
#include <vector>

#include "fpx/evaluation/report/report.hpp"

namespace fpx::evaluation::report_detail {

/// A fixed colour per planner (manifest order), the same in every figure.
std::string planner_colour(const SweepResults& sweep, const std::string& planner);

std::string report_html(const SweepResults& sweep, const SweepAggregate& aggregate,
                        const std::map<std::string, EnvironmentMap>& maps,
                        const ReportConfig& config);

std::string summary_json(const SweepResults& sweep, const SweepAggregate& aggregate);

/// name -> content of every CSV table.
std::vector<ReportFile> csv_tables(const SweepResults& sweep, const SweepAggregate& aggregate);

}  // namespace fpx::evaluation::report_detail
