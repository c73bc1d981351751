#pragma once
// Private to the DXF reader: B-splines (SPLINE entities, HATCH spline edges)
// evaluated and discretized into chords within the chord tolerance.

#include <optional>
#include <string>
#include <vector>

#include "dxf_curves.hpp"

namespace fpx::floorplan::dxf {

/// A (rational) B-spline: control points with knots and optional weights.
struct BSpline {
  int degree = 3;
  std::vector<double> knots;    ///< control.size() + degree + 1 non-decreasing values
  std::vector<Point2> control;  ///< control points
  std::vector<double> weights;  ///< empty (all 1) or one positive weight per control point
};

/// Why the spline cannot be evaluated (degree, counts, knot order, weights), or nullopt.
std::optional<std::string> spline_problem(const BSpline& s);

/// The point at parameter t, clamped to the domain [knots[degree], knots[n]]
/// (de Boor's algorithm in homogeneous coordinates). Requires a valid spline.
Point2 spline_point(const BSpline& s, double t);

/// Points from the start to the end of a valid spline: every knot span is halved
/// until the curve at the quarter points of each chord lies within rule.tolerance
/// of it; at most rule.max_segments chords per knot span.
std::vector<Point2> discretize_spline(const BSpline& s, const ChordRule& rule);

/// The spline through `fit` points (global interpolation with chord-length
/// parameters, Piegl & Tiller, The NURBS Book, 9.2.1 and, with end tangents,
/// 9.2.2) of degree min(degree, 3 or what the points allow). Repeated points are
/// dropped. Returns a spline with no control points when the system is singular
/// or fewer than two distinct points remain.
BSpline interpolate_spline(const std::vector<Point2>& fit, int degree,
                           const std::optional<Point2>& start_tangent,
                           const std::optional<Point2>& end_tangent);

}  // namespace fpx::floorplan::dxf
