#include "dxf_curves.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace fpx::floorplan::dxf {

int arc_segments(double radius, double sweep, const ChordRule& rule) {
  const double turn = std::abs(sweep);
  if (!(turn > 0.0) || !(radius > 0.0)) return 1;
  double max_angle = std::numbers::pi / 2.0;
  if (rule.tolerance < radius) max_angle = 2.0 * std::acos(1.0 - rule.tolerance / radius);
  const double by_tolerance = std::ceil(turn / max_angle);
  const double by_minimum = std::ceil(turn / (2.0 * std::numbers::pi) * 8.0 - 1e-9);
  const double n = std::max({1.0, by_tolerance, by_minimum});
  return static_cast<int>(std::min(n, static_cast<double>(std::max(1, rule.max_segments))));
}

void append_arc(std::vector<Point2>& out, const Point2& centre, double radius, double a0,
                double sweep, const ChordRule& rule, bool include_start) {
  const int n = arc_segments(radius, sweep, rule);
  for (int k = include_start ? 0 : 1; k <= n; ++k) {
    const double a = a0 + sweep * static_cast<double>(k) / n;
    out.emplace_back(centre.x() + radius * std::cos(a), centre.y() + radius * std::sin(a));
  }
}

void append_bulge(std::vector<Point2>& out, const Point2& p0, const Point2& p1, double bulge,
                  const ChordRule& rule) {
  const Point2 chord = p1 - p0;
  const double c = chord.norm();
  if (bulge == 0.0 || c == 0.0) return;
  // Included angle theta = 4 atan(b). The centre lies on the chord's bisector at
  // signed distance d = (c / 2) / tan(theta / 2) = c (1 - b^2) / (4 b) to the left
  // of p0 -> p1; the radius is r = c (1 + b^2) / (4 |b|).
  const double theta = 4.0 * std::atan(bulge);
  const double radius = c * (1.0 + bulge * bulge) / (4.0 * std::abs(bulge));
  const double d = c * (1.0 - bulge * bulge) / (4.0 * bulge);
  const Point2 left(-chord.y() / c, chord.x() / c);
  const Point2 centre = 0.5 * (p0 + p1) + d * left;
  const double a0 = std::atan2(p0.y() - centre.y(), p0.x() - centre.x());
  const int n = arc_segments(radius, theta, rule);
  for (int k = 1; k < n; ++k) {
    const double a = a0 + theta * static_cast<double>(k) / n;
    out.emplace_back(centre.x() + radius * std::cos(a), centre.y() + radius * std::sin(a));
  }
}

void append_ellipse(std::vector<Point2>& out, const Point2& centre, const Point2& major,
                    const Point2& minor, double t0, double t1, const ChordRule& rule,
                    bool include_end) {
  // With uniform parameter steps the chord deviation is bounded by that of the
  // circle with the semi-major radius (the second derivative never exceeds |major|).
  const double a = std::max(major.norm(), minor.norm());
  const double sweep = t1 - t0;
  const int n = arc_segments(a, sweep, rule);
  for (int k = 0; k <= (include_end ? n : n - 1); ++k) {
    const double t = t0 + sweep * static_cast<double>(k) / n;
    out.push_back(centre + std::cos(t) * major + std::sin(t) * minor);
  }
}

}  // namespace fpx::floorplan::dxf
