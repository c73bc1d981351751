#pragma once
// Small pieces shared by the SVG and HTML writers (plan.svg, coverage.svg,
// report.html): path data of polygons, XML escaping, scale-bar lengths.

#include <ostream>
#include <string>

#include "fpx/geometry/polygon.hpp"

namespace fpx::geometry {

/// "M x y L x y ... Z " for one ring.
void svg_ring_path(std::ostream& out, const Ring& ring);
/// The rings of a polygon with holes as one path's data (draw with fill-rule evenodd).
void svg_polygon_path(std::ostream& out, const PolygonWithHoles& polygon);
/// Text safe inside XML content and attribute values (< > & ").
std::string xml_escape(const std::string& text);
/// Largest 1, 2 or 5 times a power of ten not above a quarter of `span` [same unit].
double scale_bar_length(double span);

}  // namespace fpx::geometry
