#pragma once
// Private to the DXF reader: discretizing circular and elliptic arcs and
// polyline bulges into chords with a bounded chord deviation.

#include <vector>

#include "fpx/geometry/polygon.hpp"

namespace fpx::floorplan::dxf {

using geometry::Point2;

struct ChordRule {
  double tolerance = 0.01;  ///< largest chord-to-arc distance, in the curve's own units
  int max_segments = 4096;  ///< cap on chords per arc
};

/// Chords needed for an arc of `radius` sweeping `sweep` radians: the sagitta of
/// a chord spanning angle t is r (1 - cos(t/2)), so t_max = 2 acos(1 - tol / r).
/// At least 8 chords per full turn, at least 1, at most rule.max_segments.
int arc_segments(double radius, double sweep, const ChordRule& rule);

/// Appends the points of a circular arc at angles a0 + sweep k / n, k = first..n.
void append_arc(std::vector<Point2>& out, const Point2& centre, double radius, double a0,
                double sweep, const ChordRule& rule, bool include_start);

/// Appends the interior points (neither end) of the polyline segment p0 -> p1
/// with bulge b = tan(theta / 4) (theta the included angle, > 0 counter-clockwise).
void append_bulge(std::vector<Point2>& out, const Point2& p0, const Point2& p1, double bulge,
                  const ChordRule& rule);

/// Appends an elliptic arc c + cos(t) major + sin(t) minor for t from t0 to t1,
/// both ends included (include_end = false leaves out t1, for a closed curve).
void append_ellipse(std::vector<Point2>& out, const Point2& centre, const Point2& major,
                    const Point2& minor, double t0, double t1, const ChordRule& rule,
                    bool include_end);

}  // namespace fpx::floorplan::dxf
