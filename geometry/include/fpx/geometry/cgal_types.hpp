#pragma once
// Exact CGAL types and conversions to the double types of polygon.hpp.
// Include only from .cpp files: CGAL headers are heavy.

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <optional>
#include <string>

#include "fpx/geometry/polygon.hpp"

namespace fpx::geometry::cgal {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = Kernel::Point_2;
using Segment = Kernel::Segment_2;
using Polygon = CGAL::Polygon_2<Kernel>;
using PolygonWithHoles = CGAL::Polygon_with_holes_2<Kernel>;

inline Point to_cgal(const Point2& p) { return Point(p.x(), p.y()); }
inline Point2 to_eigen(const Point& p) { return {CGAL::to_double(p.x()), CGAL::to_double(p.y())}; }

Polygon to_cgal(const Ring& ring);
PolygonWithHoles to_cgal(const fpx::geometry::PolygonWithHoles& polygon);
Ring to_ring(const Polygon& polygon);
fpx::geometry::PolygonWithHoles to_polygon(const PolygonWithHoles& polygon);

}  // namespace fpx::geometry::cgal
