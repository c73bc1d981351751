#include "fpx/floorplan/plan_svg.hpp"

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "fpx/geometry/atomic_write.hpp"
#include "fpx/geometry/svg.hpp"

namespace fpx::floorplan {

namespace {

void polygon_path(std::ostream& out, const geometry::PolygonWithHoles& p, const char* fill,
                  const char* stroke, double stroke_width) {
  out << "<path fill-rule=\"evenodd\" fill=\"" << fill << "\" stroke=\"" << stroke
      << "\" stroke-width=\"" << stroke_width << "\" stroke-linejoin=\"round\" d=\"";
  geometry::svg_polygon_path(out, p);
  out << "\"/>\n";
}

// A room label's outline (or its box), dashed blue over the plan.
void room_outline(std::ostream& out, const LabelledBox& room, double line) {
  geometry::Ring ring = room.outline;
  if (ring.points.empty())
    ring.points = {room.min, {room.max.x(), room.min.y()}, room.max, {room.min.x(), room.max.y()}};
  out << "<polygon fill=\"none\" stroke=\"#2f5f9f\" stroke-width=\"" << line
      << "\" stroke-dasharray=\"" << 4 * line << ' ' << 3 * line << "\" points=\"";
  for (const geometry::Point2& q : ring.points) out << q.x() << ',' << q.y() << ' ';
  out << "\"/>\n";
}

}  // namespace

std::string plan_to_svg(const Plan& plan, const SvgStyle& style) {
  Eigen::AlignedBox2d box = geometry::bounding_box(plan.free);
  for (const auto& r : plan.other_regions) box.extend(geometry::bounding_box(r));
  const double m = style.margin_m;
  const double header = 1.5;  // room for the title [m]
  const double x0 = box.min().x() - m, x1 = box.max().x() + m;
  const double y0 = box.min().y() - m, y1 = box.max().y() + m + header;
  const double w = x1 - x0, h = y1 - y0;
  // Thin lines scale with the drawing so small and large plans both read well.
  const double line = std::max(w, h) / 800.0;
  const double text = std::min(std::max(w, h) / 45.0, w / 36.0);
  const PlanSummary summary = summarize(plan);

  std::ostringstream out;
  out << std::setprecision(7);
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w * style.pixels_per_metre
      << "\" height=\"" << h * style.pixels_per_metre << "\" viewBox=\"" << x0 << ' ' << -y1 << ' '
      << w << ' ' << h << "\">\n";
  out << "<rect x=\"" << x0 << "\" y=\"" << -y1 << "\" width=\"" << w << "\" height=\"" << h
      << "\" fill=\"#b8b8b8\"/>\n";
  out << "<g transform=\"scale(1,-1)\">\n";
  for (const auto& r : plan.other_regions) polygon_path(out, r, "#f3e9c6", "#555555", line);
  polygon_path(out, plan.free, "#ffffff", "#000000", 2.0 * line);
  for (const auto& o : plan.obstacles)
    polygon_path(out, {o.footprint, {}}, "#f0a040", "#8a4a00", line);
  for (const auto& r : plan.rooms) room_outline(out, r, line);
  for (const SvgPolyline& path : style.paths) {
    if (path.points.size() < 2) continue;
    out << "<polyline fill=\"none\" stroke=\"" << geometry::xml_escape(path.colour)
        << "\" stroke-width=\"" << 1.5 * line << "\" stroke-linejoin=\"round\" points=\"";
    for (const geometry::Point2& q : path.points) out << q.x() << ',' << q.y() << ' ';
    out << "\"/>\n";
  }
  if (plan.start)
    out << "<circle cx=\"" << plan.start->x() << "\" cy=\"" << plan.start->y() << "\" r=\""
        << 4 * text / 10 << "\" fill=\"#1a9e3a\"/>\n";
  // Scale bar in the lower left margin.
  const double bar = geometry::scale_bar_length(box.max().x() - box.min().x());
  const double bx = box.min().x(), by = box.min().y() - 0.6 * m;
  out << "<rect x=\"" << bx << "\" y=\"" << by << "\" width=\"" << bar << "\" height=\"" << 0.15 * m
      << "\" fill=\"#000\"/>\n";
  out << "</g>\n";
  out << "<g font-family=\"sans-serif\" font-size=\"" << text << "\" fill=\"#000\">\n";
  out << "<text x=\"" << bx + bar + 0.3 * m << "\" y=\"" << -by << "\">" << bar << " m</text>\n";
  const std::string title = style.title.empty()
                                ? std::filesystem::path(plan.source.path).filename().string()
                                : style.title;
  out << "<text x=\"" << x0 + 0.5 * m << "\" y=\"" << -(y1 - 0.9 * header) << "\">"
      << geometry::xml_escape(title) << ": " << std::fixed << std::setprecision(1)
      << summary.reachable_area_m2 << " m\u00b2 reachable, " << summary.holes << " holes, "
      << plan.other_regions.size() << " other regions</text>\n";
  // Legend of the paths, right of the scale bar.
  double lx = bx + bar + 4.0 * m;
  for (const SvgPolyline& path : style.paths) {
    if (path.label.empty()) continue;  // unlabelled paths stay out of the legend
    out << "<rect x=\"" << lx << "\" y=\"" << -by - 0.3 * text << "\" width=\"" << text
        << "\" height=\"" << 0.3 * text << "\" fill=\"" << geometry::xml_escape(path.colour)
        << "\"/>\n<text x=\"" << lx + 1.3 * text << "\" y=\"" << -by << "\">"
        << geometry::xml_escape(path.label) << "</text>\n";
    lx += 1.3 * text + 0.6 * text * static_cast<double>(path.label.size()) + 2.0 * text;
  }
  for (const auto& r : plan.rooms) {
    if (r.label.empty()) continue;
    const Eigen::Vector2d c = 0.5 * (r.min + r.max);
    out << "<text x=\"" << c.x() << "\" y=\"" << -c.y() << "\" font-size=\"" << 0.5 * text
        << "\" text-anchor=\"middle\" fill=\"#2f5f9f\">" << geometry::xml_escape(r.label)
        << "</text>\n";
  }
  for (const auto& o : plan.obstacles) {
    const Eigen::AlignedBox2d footprint_box = geometry::bounding_box({o.footprint, {}});
    const Eigen::Vector2d c = footprint_box.center();
    out << "<text x=\"" << c.x() << "\" y=\"" << -c.y() << "\" font-size=\"" << 0.6 * text
        << "\" text-anchor=\"middle\">" << std::setprecision(1) << o.height_m << " m</text>\n";
  }
  out << "</g>\n</svg>\n";
  return out.str();
}

void write_plan_svg(const Plan& plan, const std::string& path, const SvgStyle& style) {
  geometry::write_file_atomically(path, plan_to_svg(plan, style));
}

}  // namespace fpx::floorplan
