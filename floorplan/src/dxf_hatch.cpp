#include "dxf_hatch.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "dxf_spline.hpp"

namespace fpx::floorplan::dxf {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Reads the boundary groups in the order the DXF reference gives them.
class Cursor {
 public:
  Cursor(const Entity& e, std::size_t at) : e_(e), at_(at) {}

  bool next_is(int code) const { return at_ < e_.groups.size() && e_.groups[at_].code == code; }
  const Group& take(int code) {
    if (!next_is(code)) {
      const int line = at_ < e_.groups.size() ? e_.groups[at_].line : e_.line;
      throw std::runtime_error("line " + std::to_string(line) + ": HATCH boundary: group " +
                               std::to_string(code) + " expected");
    }
    return e_.groups[at_++];
  }
  double number(int code) { return to_double(take(code)); }
  long integer(int code) { return to_int(take(code)); }
  Point2 point(int x_code) {
    const double x = number(x_code);
    return {x, number(x_code + 10)};
  }
  // A count that cannot exceed the groups left (each item takes at least `per_item`).
  std::size_t count(int code, std::size_t per_item) {
    const long n = integer(code);
    if (n < 0 || static_cast<std::size_t>(n) > (e_.groups.size() - at_) / per_item)
      throw std::runtime_error("line " + std::to_string(e_.groups[at_ - 1].line) +
                               ": HATCH boundary: implausible count " + std::to_string(n));
    return static_cast<std::size_t>(n);
  }
  void skip_source_objects() {
    if (!next_is(97)) return;
    const std::size_t n = count(97, 1);
    for (std::size_t i = 0; i < n; ++i) take(330);
  }

 private:
  const Entity& e_;
  std::size_t at_;
};

// Polyline path: 72 has-bulge, 73 closed, 93 count, then 10/20 [42] per vertex.
std::vector<Point2> polyline_path(Cursor& c, const ChordRule& rule) {
  const bool has_bulge = c.integer(72) != 0;
  c.integer(73);  // a hatch boundary is closed whatever this flag says
  const std::size_t n = c.count(93, 2);
  std::vector<Point2> v;
  std::vector<double> bulge;
  for (std::size_t i = 0; i < n; ++i) {
    v.push_back(c.point(10));
    bulge.push_back(has_bulge && c.next_is(42) ? c.number(42) : 0.0);
  }
  std::vector<Point2> pts;
  for (std::size_t i = 0; i < n; ++i) {
    pts.push_back(v[i]);
    append_bulge(pts, v[i], v[(i + 1) % n], bulge[i], rule);
  }
  return pts;
}

// Circular (minor == perp(major)) or elliptic arc edge from angle a0 sweeping
// `sweep` counter-clockwise; a clockwise edge is the mirror image across the major axis.
std::vector<Point2> arc_edge(const Point2& centre, const Point2& major, const Point2& minor,
                             double t0, double sweep, bool ccw, const ChordRule& rule) {
  std::vector<Point2> pts;
  append_ellipse(pts, Point2::Zero(), major, minor, t0, t0 + sweep, rule, true);
  for (Point2& p : pts) {
    if (!ccw) {  // reflect across the major axis: the minor component changes sign
      const double along = p.dot(major) / major.squaredNorm();
      p = 2.0 * along * major - p;
    }
    p += centre;
  }
  return pts;
}

double ccw_sweep(double a0, double a1) {
  double sweep = std::fmod(a1 - a0, kTwoPi);
  if (sweep <= 1e-12) sweep += kTwoPi;
  return sweep;
}

// The ellipse parameter of the point at angle a from the major axis (ratio = b / a).
double ellipse_parameter(double angle, double ratio) {
  return std::atan2(std::sin(angle) / ratio, std::cos(angle));
}

std::vector<Point2> spline_edge(Cursor& c, const ChordRule& rule) {
  BSpline s;
  s.degree = static_cast<int>(c.integer(94));
  const bool rational = c.integer(73) != 0;
  c.integer(74);  // periodic: the knots say all that is needed
  const std::size_t knots = c.count(95, 1), controls = c.count(96, 2);
  for (std::size_t i = 0; i < knots; ++i) s.knots.push_back(c.number(40));
  for (std::size_t i = 0; i < controls; ++i) {
    s.control.push_back(c.point(10));
    if (rational || c.next_is(42)) s.weights.push_back(c.next_is(42) ? c.number(42) : 1.0);
  }
  std::vector<Point2> fit;
  if (c.next_is(97)) {
    const std::size_t n = c.count(97, 2);
    for (std::size_t i = 0; i < n; ++i) fit.push_back(c.point(11));
  }
  std::optional<Point2> t0, t1;
  if (c.next_is(12)) t0 = c.point(12);
  if (c.next_is(13)) t1 = c.point(13);
  if (s.control.empty() && fit.size() >= 2) s = interpolate_spline(fit, s.degree, t0, t1);
  if (auto problem = spline_problem(s)) throw std::runtime_error("HATCH spline edge: " + *problem);
  return discretize_spline(s, rule);
}

std::vector<Point2> edge(Cursor& c, const ChordRule& rule) {
  const long type = c.integer(72);
  if (type == 1) {
    const Point2 a = c.point(10);
    return {a, c.point(11)};
  }
  if (type == 2 || type == 3) {
    const Point2 centre = c.point(10);
    Point2 major;
    double ratio = 1.0;
    if (type == 2) {
      major = {c.number(40), 0.0};
    } else {
      major = c.point(11);
      ratio = c.number(40);
    }
    double a0 = c.number(50) * kDegToRad, a1 = c.number(51) * kDegToRad;
    const bool ccw = c.integer(73) != 0;
    if (!(major.norm() > 0.0) || !(ratio > 0.0))
      throw std::runtime_error("HATCH arc edge with zero radius");
    if (type == 3) {
      a0 = ellipse_parameter(a0, ratio);
      a1 = ellipse_parameter(a1, ratio);
    }
    const Point2 minor = ratio * Point2(-major.y(), major.x());
    return arc_edge(centre, major, minor, a0, ccw_sweep(a0, a1), ccw, rule);
  }
  if (type == 4) return spline_edge(c, rule);
  throw std::runtime_error("HATCH boundary: unknown edge type " + std::to_string(type));
}

// Joins edges end to end (reversing an edge drawn the other way round).
HatchLoop chain(const std::vector<std::vector<Point2>>& edges, double tolerance) {
  HatchLoop loop;
  for (std::vector<Point2> e : edges) {
    if (e.empty()) continue;
    if (!loop.points.empty()) {
      const Point2 end = loop.points.back();
      if ((e.back() - end).norm() < (e.front() - end).norm()) std::reverse(e.begin(), e.end());
      if ((e.front() - end).norm() > tolerance) loop.gap = true;
    }
    for (const Point2& p : e)
      if (loop.points.empty() || p != loop.points.back()) loop.points.push_back(p);
  }
  if (loop.points.size() > 1) {
    if ((loop.points.front() - loop.points.back()).norm() > tolerance) loop.gap = true;
    if (loop.points.front() == loop.points.back()) loop.points.pop_back();
  }
  return loop;
}

HatchLoop boundary_path(Cursor& c, const ChordRule& rule) {
  const long flags = c.integer(92);
  HatchLoop loop;
  if (flags & 2) {
    loop.points = polyline_path(c, rule);
    if (loop.points.size() > 1 && loop.points.front() == loop.points.back()) loop.points.pop_back();
  } else {
    const std::size_t n = c.count(93, 3);
    std::vector<std::vector<Point2>> edges;
    for (std::size_t i = 0; i < n; ++i) edges.push_back(edge(c, rule));
    loop = chain(edges, rule.tolerance);
  }
  c.skip_source_objects();
  loop.flags = flags;
  return loop;
}

}  // namespace

std::vector<HatchLoop> read_hatch_loops(const Entity& e, const ChordRule& rule) {
  const auto first =
      std::find_if(e.groups.begin(), e.groups.end(), [](const Group& g) { return g.code == 91; });
  if (first == e.groups.end())
    throw std::runtime_error("line " + std::to_string(e.line) + ": HATCH without boundary paths");
  Cursor c(e, static_cast<std::size_t>(first - e.groups.begin()));
  const std::size_t n = c.count(91, 2);
  std::vector<HatchLoop> loops;
  for (std::size_t i = 0; i < n; ++i) loops.push_back(boundary_path(c, rule));
  const long style = e.integer(75, 0);
  const long wanted = style == 2 ? 1 : style == 1 ? (1 | 16) : ~0L;
  std::vector<HatchLoop> chosen;
  for (const HatchLoop& loop : loops)
    if (style == 0 || (loop.flags & wanted)) chosen.push_back(loop);
  return chosen.empty() ? loops : chosen;
}

}  // namespace fpx::floorplan::dxf
