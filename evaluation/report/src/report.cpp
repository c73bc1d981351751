#include "fpx/evaluation/report/report.hpp"

#include <algorithm>

#include "fpx/geometry/atomic_write.hpp"
#include "fpx/geometry/input_error.hpp"
#include "report_parts.hpp"

namespace fpx::evaluation {

namespace report_detail {

std::string planner_colour(const SweepResults& sweep, const std::string& planner) {
  static constexpr const char* kTab10[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                           "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
  const auto it = std::find(sweep.planners.begin(), sweep.planners.end(), planner);
  const auto k = static_cast<std::size_t>(it - sweep.planners.begin());
  return kTab10[k % std::size(kTab10)];
}

}  // namespace report_detail

Report build_report(const SweepResults& sweep, const std::map<std::string, EnvironmentMap>& maps,
                    const std::string& html_name, const ReportConfig& config) {
  Report report;
  report.aggregate = aggregate_sweep(sweep, config.aggregate);
  report.files.push_back(
      {html_name, report_detail::report_html(sweep, report.aggregate, maps, config)});
  report.files.push_back({"summary.json", report_detail::summary_json(sweep, report.aggregate)});
  for (ReportFile& f : report_detail::csv_tables(sweep, report.aggregate))
    report.files.push_back(std::move(f));
  return report;
}

void write_report(const Report& report, const std::filesystem::path& dir) {
  std::error_code ec;
  if (!dir.empty()) std::filesystem::create_directories(dir, ec);
  if (ec) throw geometry::InputError(dir.string(), "cannot create directory: " + ec.message());
  for (const ReportFile& f : report.files)
    geometry::write_file_atomically((dir / f.name).string(), f.content);
}

}  // namespace fpx::evaluation
