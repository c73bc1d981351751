#pragma once
// Private to vector_plan.cpp: polygons that reach CGAL's Boolean operations are
// built by constructions that cannot produce an invalid polygon, and exact
// results come back to doubles only through a check.

#include <CGAL/Polygon_set_2.h>

#include <string>
#include <vector>

#include "fpx/geometry/cgal_types.hpp"
#include "fpx/geometry/polygon.hpp"

namespace fpx::floorplan::exact {

using Kernel = geometry::cgal::Kernel;
using Point = Kernel::Point_2;
using PolygonSet = CGAL::Polygon_set_2<Kernel>;

/// Regions smaller than this are dropped when they cannot be represented as valid
/// double polygons (slivers between nearly coincident walls) [m^2].
inline constexpr double kNegligibleArea_m2 = 1e-6;

/// The rectangle of width `thickness` around ab, extended by half the thickness past
/// both ends (a wall of that thickness). Its corners are exact: a -/+ w -/+ n and
/// b -/+ w -/+ n with w a double approximation of (thickness / 2) (b - a) / |b - a|
/// whose components have the exact signs of b - a, and n = w turned by 90 degrees
/// exactly. It is a parallelogram with sides (b - a) + 2w and 2n whose signed area
/// 4 ((b - a) . w + 2 |w|^2) is positive, so it is simple and counter-clockwise for
/// any a, b (a == b gives a square) and thickness > 0.
geometry::cgal::Polygon thick_segment(const Point& a, const Point& b, double thickness);

/// Appends the pieces of `set` as double polygons, each of which passes
/// geometry::find_polygon_problem: rings whose rounding to doubles repeats a vertex
/// or folds back are cleaned, rings that touch themselves (a pillar touching the
/// wall, CGAL's relatively simple boundaries) are split into simple loops and
/// reassembled by containment. Pieces below kNegligibleArea_m2 that are still
/// invalid are dropped; a larger one throws InputError(file, ...).
void append_pieces(const PolygonSet& set, std::vector<geometry::PolygonWithHoles>& out,
                   const std::string& file);

}  // namespace fpx::floorplan::exact
