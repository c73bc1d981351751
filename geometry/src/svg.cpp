#include "fpx/geometry/svg.hpp"

#include <algorithm>
#include <cmath>

namespace fpx::geometry {

void svg_ring_path(std::ostream& out, const Ring& ring) {
  for (std::size_t i = 0; i < ring.points.size(); ++i)
    out << (i == 0 ? 'M' : 'L') << ring.points[i].x() << ' ' << ring.points[i].y() << ' ';
  out << "Z ";
}

void svg_polygon_path(std::ostream& out, const PolygonWithHoles& polygon) {
  svg_ring_path(out, polygon.outer);
  for (const auto& h : polygon.holes) svg_ring_path(out, h);
}

std::string xml_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

double scale_bar_length(double span) {
  const double target = std::max(span / 4.0, 1e-3);
  const double decade = std::pow(10.0, std::floor(std::log10(target)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * decade <= target) return m * decade;
  return decade;
}

}  // namespace fpx::geometry
