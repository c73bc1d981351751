// report.html: one self-contained page (inline SVG and CSS, no scripts or
// external assets) with the summary, sensor settings, the coverage drawing,
// coverage charts against time and distance, and the unseen regions.

#include <filesystem>
#include <iomanip>
#include <numbers>
#include <sstream>

#include "fpx/coverage/coverage_report.hpp"
#include "fpx/geometry/svg.hpp"

namespace fpx::coverage {

namespace {

using geometry::xml_escape;

void row(std::ostream& out, const std::string& name, const std::string& value) {
  out << "<tr><th>" << xml_escape(name) << "</th><td>" << xml_escape(value) << "</td></tr>\n";
}

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

}  // namespace

std::string coverage_report_html(const CoverageReport& report, const CoverageSvgStyle& style) {
  const CoverageResult& r = report.result;
  constexpr double kDegree = 180.0 / std::numbers::pi;
  const std::string name = std::filesystem::path(report.plan_file).filename().string();
  std::ostringstream out;
  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>Coverage: "
      << xml_escape(name) << "</title>\n<style>\n"
      << "body{font-family:sans-serif;margin:2em;max-width:1100px;color:#222}\n"
      << "table{border-collapse:collapse;margin:0.5em 0 1.5em}\n"
      << "th,td{border:1px solid #ccc;padding:0.25em 0.7em;text-align:left}\n"
      << "th{background:#f0f0f0}\ntd.n{text-align:right}\n"
      << ".figure svg{max-width:100%;height:auto;border:1px solid "
         "#ccc}\n</style>\n</head>\n<body>\n";
  out << "<h1>Coverage of " << xml_escape(name) << "</h1>\n";
  out << "<p>Trajectory <code>" << xml_escape(report.trajectory_file) << "</code>, exact method "
      << "(range/FOV-limited visibility polygons, exact union).</p>\n";
  out << "<h2>Summary</h2>\n<table>\n";
  row(out, "free area", fixed(r.free_area_m2, 2) + " m\u00b2");
  row(out, "seen area",
      fixed(r.seen_area_m2, 2) + " m\u00b2 (" + fixed(100.0 * r.area_fraction, 2) + " %)");
  row(out, "wall length", fixed(r.wall_length_m, 2) + " m");
  row(out, "seen wall length",
      fixed(r.seen_wall_length_m, 2) + " m (" + fixed(100.0 * r.wall_fraction, 2) + " %)");
  row(out, "path length", fixed(r.path_length_m, 2) + " m");
  row(out, "duration", fixed(r.duration_s, 2) + " s");
  row(out, "pose samples",
      std::to_string(r.samples.size()) + " (" + std::to_string(r.poses_outside) +
          " outside the free region)");
  row(out, "unseen regions", std::to_string(r.unseen_regions.size()));
  out << "</table>\n<h2>Sensor and sampling</h2>\n<table>\n";
  row(out, "range", fixed(report.sensor.range_m, 2) + " m");
  row(out, "field of view", fixed(report.sensor.fov_rad * kDegree, 1) + " deg");
  row(out, "mount yaw", fixed(report.sensor.mount_yaw_rad * kDegree, 1) + " deg");
  row(out, "arc chord error", fixed(report.sensor.max_chord_error_m, 4) + " m");
  row(out, "sample step",
      fixed(report.sampling.step_m, 3) + " m or " + fixed(report.sampling.step_rad * kDegree, 1) +
          " deg, whichever first");
  out << "</table>\n<h2>Map</h2>\n<p>Green: seen; red outlines: unseen regions (labels U1, U2, ... "
         "as in the "
      << "table); walls black where seen, red where not; blue: the trajectory (green dot: "
         "start).</p>\n"
      << "<div class=\"figure\">\n"
      << coverage_svg(report, style) << "</div>\n";
  out << "<h2>Coverage over time</h2>\n<div class=\"figure\">\n"
      << coverage_chart_svg(r, false) << "</div>\n";
  out << "<h2>Coverage over distance</h2>\n<div class=\"figure\">\n"
      << coverage_chart_svg(r, true) << "</div>\n";
  out << "<h2>Unseen regions</h2>\n";
  if (r.unseen_regions.empty()) {
    out << "<p>None above the size threshold.</p>\n";
  } else {
    out << "<table>\n<tr><th>region</th><th>area [m\u00b2]</th><th>centroid x [m]</th><th>centroid "
           "y [m]</th></tr>\n";
    for (std::size_t i = 0; i < r.unseen_regions.size(); ++i) {
      const UnseenRegion& u = r.unseen_regions[i];
      out << "<tr><td>U" << i + 1 << "</td><td class=\"n\">" << fixed(u.area_m2, 3)
          << "</td><td class=\"n\">" << fixed(u.centroid.x(), 2) << "</td><td class=\"n\">"
          << fixed(u.centroid.y(), 2) << "</td></tr>\n";
    }
    out << "</table>\n";
  }
  out << "</body>\n</html>\n";
  return out.str();
}

}  // namespace fpx::coverage
