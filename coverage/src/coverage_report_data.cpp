// report.json, coverage.csv and heatmap.csv.

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "fpx/coverage/coverage_report.hpp"
#include "fpx/geometry/atomic_write.hpp"
#include "fpx/geometry/input_error.hpp"
#include "fpx/geometry/path_checks.hpp"

namespace fpx::coverage {

namespace {

constexpr double kDegree = 180.0 / std::numbers::pi;

// Shortest text that reads back to the same double.
std::string number(double v) {
  char text[32];
  for (int precision = 6; precision <= 17; ++precision) {
    std::snprintf(text, sizeof text, "%.*g", precision, v);
    if (std::strtod(text, nullptr) == v) break;
  }
  return text;
}

}  // namespace

std::string coverage_report_json(const CoverageReport& report) {
  const CoverageResult& r = report.result;
  nlohmann::ordered_json j;
  j["plan"] = report.plan_file;
  j["trajectory"] = report.trajectory_file;
  j["method"] = "exact";
  j["free_area_m2"] = r.free_area_m2;
  j["seen_area_m2"] = r.seen_area_m2;
  j["area_fraction"] = r.area_fraction;
  j["wall_length_m"] = r.wall_length_m;
  j["seen_wall_length_m"] = r.seen_wall_length_m;
  j["wall_fraction"] = r.wall_fraction;
  j["path_length_m"] = r.path_length_m;
  j["duration_s"] = r.duration_s;
  j["poses"] = r.samples.size();
  j["poses_outside"] = r.poses_outside;
  nlohmann::ordered_json regions = nlohmann::ordered_json::array();
  for (const UnseenRegion& u : r.unseen_regions)
    regions.push_back({{"area_m2", u.area_m2}, {"centroid", {u.centroid.x(), u.centroid.y()}}});
  j["unseen_regions"] = regions;
  // Unseen wall pieces, longest first: [[x0, y0], [x1, y1]] in plan metres.
  std::vector<geometry::Segment2> unseen = r.unseen_walls;
  std::stable_sort(unseen.begin(), unseen.end(), [](const auto& a, const auto& b) {
    return (a.b - a.a).norm() > (b.b - b.a).norm();
  });
  nlohmann::ordered_json walls = nlohmann::ordered_json::array();
  for (const auto& s : unseen)
    if ((s.b - s.a).norm() >= 1e-6)
      walls.push_back({{"from", {s.a.x(), s.a.y()}},
                       {"to", {s.b.x(), s.b.y()}},
                       {"length_m", (s.b - s.a).norm()}});
  j["unseen_walls"] = walls;
  j["sensor"] = {{"range_m", report.sensor.range_m},
                 {"fov_deg", report.sensor.fov_rad * kDegree},
                 {"mount_yaw_deg", report.sensor.mount_yaw_rad * kDegree},
                 {"max_chord_error_m", report.sensor.max_chord_error_m},
                 {"step_m", report.sampling.step_m},
                 {"step_deg", report.sampling.step_rad * kDegree}};
  const HeatMap& h = r.heat;
  std::size_t free_cells = 0;
  double sum = 0.0;
  for (std::size_t k = 0; k < h.counts.size(); ++k)
    if (h.free[k]) {
      ++free_cells;
      sum += h.counts[k];
    }
  j["heat_map"] = {{"cell_m", h.cell_m},
                   {"cols", h.cols},
                   {"rows", h.rows},
                   {"origin", {h.origin.x(), h.origin.y()}},
                   {"max_count", h.max_count()},
                   {"mean_count_free", free_cells ? sum / free_cells : 0.0}};
  return j.dump(2) + "\n";
}

std::string coverage_csv(const CoverageResult& result) {
  std::string out = "t_s,distance_m,area_fraction,wall_fraction,inside\n";
  for (const CoverageSample& s : result.samples)
    out += number(s.t_s) + ',' + number(s.distance_m) + ',' + number(s.area_fraction) + ',' +
           number(s.wall_fraction) + ',' + (s.inside ? "1" : "0") + '\n';
  return out;
}

std::string heat_map_csv(const HeatMap& heat) {
  std::ostringstream out;
  out << "# heat map: pose samples that saw each cell centre; cell " << number(heat.cell_m)
      << " m, lower-left corner (" << number(heat.origin.x()) << ", " << number(heat.origin.y())
      << "), top row first, -1 outside the free region\n";
  for (int row = heat.rows - 1; row >= 0; --row) {
    for (int col = 0; col < heat.cols; ++col) {
      const std::size_t k = static_cast<std::size_t>(row) * heat.cols + col;
      if (col) out << ',';
      if (heat.free[k])
        out << heat.counts[k];
      else
        out << "-1";
    }
    out << '\n';
  }
  return out.str();
}

void write_coverage_report(const std::string& dir, const CoverageReport& report,
                           const CoverageSvgStyle& style) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error || !geometry::is_dir(dir))
    throw geometry::InputError(dir, "cannot create the output directory");
  const std::filesystem::path base(dir);
  geometry::write_file_atomically((base / "report.json").string(), coverage_report_json(report));
  geometry::write_file_atomically((base / "coverage.csv").string(), coverage_csv(report.result));
  geometry::write_file_atomically((base / "heatmap.csv").string(),
                                  heat_map_csv(report.result.heat));
  geometry::write_file_atomically((base / "coverage.svg").string(), coverage_svg(report, style));
  geometry::write_file_atomically((base / "report.html").string(),
                                  coverage_report_html(report, style));
}

}  // namespace fpx::coverage
