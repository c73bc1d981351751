// coverage.svg: the plan, seen shading, optional heat map, walls seen/unseen,
// the trajectory and the unseen regions with labels. Metres, y up (the
// drawing is flipped with scale(1,-1) as in floorplan::plan_to_svg).

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "fpx/coverage/coverage_report.hpp"
#include "fpx/geometry/svg.hpp"

namespace fpx::coverage {

namespace {

void polygon_path(std::ostream& out, const geometry::PolygonWithHoles& p,
                  const std::string& attributes) {
  out << "<path fill-rule=\"evenodd\" " << attributes << " d=\"";
  geometry::svg_polygon_path(out, p);
  out << "\"/>\n";
}

// A perceptual-ish ramp from pale blue (seen once) to dark purple (max).
std::string heat_colour(double s) {
  const double r = 0.85 - 0.55 * s, g = 0.9 - 0.8 * s, b = 1.0 - 0.45 * s;
  char text[16];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", static_cast<int>(255 * r),
                static_cast<int>(255 * g), static_cast<int>(255 * b));
  return text;
}

void heat_map(std::ostream& out, const HeatMap& h) {
  const std::uint32_t top = std::max<std::uint32_t>(h.max_count(), 1);
  out << "<g shape-rendering=\"crispEdges\">\n";
  for (int row = 0; row < h.rows; ++row) {
    const std::size_t base = static_cast<std::size_t>(row) * h.cols;
    int col = 0;
    while (col < h.cols) {
      const std::uint32_t v = h.counts[base + col];
      int end = col + 1;
      while (end < h.cols && h.counts[base + end] == v) ++end;
      if (v > 0)
        out << "<rect x=\"" << h.origin.x() + col * h.cell_m << "\" y=\""
            << h.origin.y() + row * h.cell_m << "\" width=\"" << (end - col) * h.cell_m
            << "\" height=\"" << h.cell_m << "\" fill=\""
            << heat_colour(std::log1p(v) / std::log1p(top)) << "\"/>\n";
      col = end;
    }
  }
  out << "</g>\n";
}

}  // namespace

std::string coverage_svg(const CoverageReport& report, const CoverageSvgStyle& style) {
  const CoverageResult& r = report.result;
  Eigen::AlignedBox2d box = geometry::bounding_box(report.plan.free);
  const double m = style.margin_m;
  const double header = 1.5;  // room for the title [m]
  const double x0 = box.min().x() - m, x1 = box.max().x() + m;
  const double y0 = box.min().y() - m, y1 = box.max().y() + m + header;
  const double w = x1 - x0, h = y1 - y0;
  const double line = std::max(w, h) / 800.0;
  const double text = std::max(w, h) / 45.0;

  std::ostringstream out;
  out << std::setprecision(7);
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w * style.pixels_per_metre
      << "\" height=\"" << h * style.pixels_per_metre << "\" viewBox=\"" << x0 << ' ' << -y1 << ' '
      << w << ' ' << h << "\">\n";
  out << "<rect x=\"" << x0 << "\" y=\"" << -y1 << "\" width=\"" << w << "\" height=\"" << h
      << "\" fill=\"#b8b8b8\"/>\n";
  out << "<g transform=\"scale(1,-1)\">\n";
  polygon_path(out, report.plan.free, "fill=\"#ffffff\" stroke=\"none\"");
  if (style.heat_map && !r.heat.counts.empty()) heat_map(out, r.heat);
  for (const auto& p : r.seen)
    polygon_path(out, p,
                 std::string("fill=\"#3aa655\" fill-opacity=\"") +
                     (style.heat_map ? "0.2" : "0.35") + "\" stroke=\"none\"");
  for (const UnseenRegion& u : r.unseen_regions)
    polygon_path(out, u.polygon,
                 "fill=\"#e04040\" fill-opacity=\"0.25\" stroke=\"#c00000\" stroke-width=\"" +
                     std::to_string(1.5 * line) + "\" stroke-dasharray=\"" +
                     std::to_string(6 * line) + "\"");
  // Walls: all in dark red (unseen), the seen portions over them in black.
  polygon_path(
      out, report.plan.free,
      "fill=\"none\" stroke=\"#b00000\" stroke-width=\"" + std::to_string(3 * line) + "\"");
  out << "<path fill=\"none\" stroke=\"#000000\" stroke-width=\"" << 3 * line
      << "\" stroke-linecap=\"round\" d=\"";
  for (const auto& s : r.seen_walls)
    out << 'M' << s.a.x() << ' ' << s.a.y() << 'L' << s.b.x() << ' ' << s.b.y();
  out << "\"/>\n";
  if (!report.samples.empty()) {
    out << "<polyline fill=\"none\" stroke=\"#1f5fd0\" stroke-width=\"" << 2 * line
        << "\" stroke-linejoin=\"round\" points=\"";
    for (const PoseSample& s : report.samples)
      out << s.position.x() << ',' << s.position.y() << ' ';
    out << "\"/>\n";
    const auto& a = report.samples.front().position;
    const auto& b = report.samples.back().position;
    out << "<circle cx=\"" << a.x() << "\" cy=\"" << a.y() << "\" r=\"" << 0.4 * text
        << "\" fill=\"#1a9e3a\"/>\n";
    out << "<circle cx=\"" << b.x() << "\" cy=\"" << b.y() << "\" r=\"" << 0.4 * text
        << "\" fill=\"#1f5fd0\"/>\n";
  }
  out << "</g>\n";
  out << "<g font-family=\"sans-serif\" font-size=\"" << text << "\" fill=\"#000\">\n";
  for (std::size_t i = 0; i < r.unseen_regions.size(); ++i) {
    const UnseenRegion& u = r.unseen_regions[i];
    out << "<text x=\"" << u.centroid.x() << "\" y=\"" << -u.centroid.y() << "\" font-size=\""
        << 0.6 * text << "\" text-anchor=\"middle\" fill=\"#900000\">U" << i + 1 << "</text>\n";
  }
  const std::string title = style.title.empty()
                                ? std::filesystem::path(report.plan_file).filename().string()
                                : style.title;
  out << std::fixed << std::setprecision(1);
  out << "<text x=\"" << x0 + 0.5 * m << "\" y=\"" << -(y1 - 0.9 * header) << "\">"
      << geometry::xml_escape(title) << ": area " << 100.0 * r.area_fraction << " %, walls "
      << 100.0 * r.wall_fraction << " %, path " << r.path_length_m << " m</text>\n";
  out << "</g>\n</svg>\n";
  return out.str();
}

std::string coverage_chart_svg(const CoverageResult& result, bool by_distance) {
  const double width = 640, height = 300, left = 55, right = 15, top = 15, bottom = 45;
  const double pw = width - left - right, ph = height - top - bottom;
  double x_min = 0.0, x_max = 1.0;
  if (!result.samples.empty()) {
    auto key = [&](const CoverageSample& s) { return by_distance ? s.distance_m : s.t_s; };
    x_min = key(result.samples.front());
    x_max = std::max(key(result.samples.back()), x_min + 1e-9);
  }
  auto px = [&](double x) { return left + pw * (x - x_min) / (x_max - x_min); };
  auto py = [&](double f) { return top + ph * (1.0 - f); };
  std::ostringstream out;
  out << std::setprecision(6);
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  out << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << pw << "\" height=\"" << ph
      << "\" fill=\"#fafafa\" stroke=\"#888\"/>\n";
  for (int k = 0; k <= 4; ++k) {
    const double y = py(k / 4.0);
    out << "<line x1=\"" << left << "\" y1=\"" << y << "\" x2=\"" << left + pw << "\" y2=\"" << y
        << "\" stroke=\"#ddd\"/><text x=\"" << left - 6 << "\" y=\"" << y + 4
        << "\" text-anchor=\"end\">" << 25 * k << " %</text>\n";
  }
  // 1-2-5 ticks on x.
  const double span = x_max - x_min;
  const double raw = span / 6.0;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  double tick = decade;
  for (double f : {1.0, 2.0, 5.0, 10.0})
    if (f * decade >= raw) {
      tick = f * decade;
      break;
    }
  for (double x = std::ceil(x_min / tick) * tick; x <= x_max + 1e-9 * span; x += tick)
    out << "<line x1=\"" << px(x) << "\" y1=\"" << top + ph << "\" x2=\"" << px(x) << "\" y2=\""
        << top + ph + 4 << "\" stroke=\"#888\"/><text x=\"" << px(x) << "\" y=\"" << top + ph + 18
        << "\" text-anchor=\"middle\">" << x << "</text>\n";
  out << "<text x=\"" << left + pw / 2 << "\" y=\"" << height - 8 << "\" text-anchor=\"middle\">"
      << (by_distance ? "distance travelled [m]" : "time [s]") << "</text>\n";
  const char* colours[2] = {"#2a8f45", "#1f3fa0"};
  for (int series = 0; series < 2; ++series) {
    out << "<polyline fill=\"none\" stroke=\"" << colours[series]
        << "\" stroke-width=\"2\" points=\"";
    for (const CoverageSample& s : result.samples)
      out << px(by_distance ? s.distance_m : s.t_s) << ','
          << py(series == 0 ? s.area_fraction : s.wall_fraction) << ' ';
    out << "\"/>\n";
  }
  out << "<text x=\"" << left + 10 << "\" y=\"" << top + 16 << "\" fill=\"" << colours[0]
      << "\">area</text><text x=\"" << left + 50 << "\" y=\"" << top + 16 << "\" fill=\""
      << colours[1] << "\">walls</text>\n";
  out << "</svg>\n";
  return out.str();
}

}  // namespace fpx::coverage
