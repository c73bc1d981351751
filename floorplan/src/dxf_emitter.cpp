#include "dxf_emitter.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "dxf_curves.hpp"
#include "dxf_frame.hpp"
#include "dxf_hatch.hpp"
#include "dxf_spline.hpp"

namespace fpx::floorplan::dxf {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
// Nested MINSERTs multiply; a hostile or broken file must not expand forever.
constexpr long kMaxExpandedEntities = 5'000'000;

// R(degrees), exact for multiples of 90 degrees (cos and sin of the angle in
// radians are not: a block turned by 180 degrees would leave its walls 1e-16 off).
Eigen::Matrix2d rotation(double degrees) {
  double r = std::fmod(degrees, 360.0);
  if (r < 0.0) r += 360.0;
  double c = std::cos(r * kDegToRad), s = std::sin(r * kDegToRad);
  if (r == 0.0) c = 1.0, s = 0.0;
  if (r == 90.0) c = 0.0, s = 1.0;
  if (r == 180.0) c = -1.0, s = 0.0;
  if (r == 270.0) c = 0.0, s = -1.0;
  Eigen::Matrix2d m;
  m << c, -s, s, c;
  return m;
}

bool one_of(const std::string& type, std::initializer_list<const char*> types) {
  return std::any_of(types.begin(), types.end(), [&](const char* t) { return type == t; });
}

class Emitter {
 public:
  Emitter(const DxfConfig& config, const Drawing& drawing, Collected& out)
      : config_(config), drawing_(drawing), out_(out) {}

  void entity(const Entity& e, const Transform& to_m, const std::string& inherited_layer,
              int depth) {
    if (++expanded_ > kMaxExpandedEntities)
      throw std::runtime_error("the drawing expands to more than " +
                               std::to_string(kMaxExpandedEntities) +
                               " entities through its blocks");
    std::string layer = e.text(8, "0");
    if (layer == "0" && !inherited_layer.empty()) layer = inherited_layer;
    if (e.type == "INSERT") return insert(e, to_m, layer, depth);
    const bool start = !config_.start_layer.empty() && upper(layer) == upper(config_.start_layer);
    if (e.type == "POINT" && start) return point(e, to_m);
    LayerUse& use = out_.layers[upper(layer)];
    if (use.name.empty()) use.name = layer;
    ++use.entities;
    if (!one_of(e.type, {"LINE", "LWPOLYLINE", "POLYLINE", "ARC", "CIRCLE", "ELLIPSE", "SPLINE",
                         "HATCH", "SOLID", "TRACE"})) {
      ++out_.ignored[e.type];
      return;
    }
    use.geometry = true;
    if (e.type == "LINE") line(e, to_m, layer);
    if (e.type == "LWPOLYLINE") lwpolyline(e, to_m, layer);
    if (e.type == "POLYLINE") polyline(e, to_m, layer);
    if (e.type == "ARC" || e.type == "CIRCLE") arc(e, to_m, layer);
    if (e.type == "ELLIPSE") ellipse(e, to_m, layer);
    if (e.type == "SPLINE") spline(e, to_m, layer);
    if (e.type == "HATCH") hatch(e, to_m, layer);
    if (e.type == "SOLID" || e.type == "TRACE") solid(e, to_m, layer);
  }

 private:
  ChordRule rule_for(const Transform& to_m) const {
    const double scale = to_m.max_scale();
    return {scale > 0.0 && std::isfinite(scale) ? config_.chord_tolerance_m / scale
                                                : config_.chord_tolerance_m,
            config_.max_segments_per_arc};
  }

  // Local points -> metres without repeated points; false (counted) when a point
  // is not finite or beyond max_coordinate_m: stray entities far from the building.
  bool to_metres(const std::vector<Point2>& local, const Transform& to_m,
                 std::vector<Point2>& out) {
    for (const Point2& p : local) {
      const Point2 q = to_m.apply(p);
      if (!q.allFinite() || q.cwiseAbs().maxCoeff() > config_.max_coordinate_m) {
        ++out_.far_away;
        return false;
      }
      if (out.empty() || (q - out.back()).norm() > 1e-9) out.push_back(q);
    }
    return true;
  }

  void emit(const std::vector<Point2>& local, bool closed, const Transform& to_m,
            const std::string& layer) {
    Polyline pl;
    pl.layer = layer;
    if (!to_metres(local, to_m, pl.points)) return;
    if (closed && pl.points.size() > 1 && (pl.points.front() - pl.points.back()).norm() <= 1e-9)
      pl.points.pop_back();
    pl.closed = closed && pl.points.size() >= 3;
    if (pl.points.size() < 2) return void(++out_.degenerate);
    out_.curves.push_back(std::move(pl));
  }

  void line(const Entity& e, const Transform& to_m, const std::string& layer) {
    emit({{e.number(10, 0.0), e.number(20, 0.0)}, {e.number(11, 0.0), e.number(21, 0.0)}}, false,
         to_m, layer);
  }

  // Vertices with bulges; bulge i belongs to the segment from vertex i to i+1
  // (to vertex 0 for the closing segment of a closed polyline).
  void bulged(const std::vector<Point2>& v, const std::vector<double>& bulge, bool closed,
              const Transform& to_m, const std::string& layer) {
    const ChordRule rule = rule_for(to_m);
    std::vector<Point2> pts;
    const std::size_t n = v.size();
    for (std::size_t i = 0; i < n; ++i) {
      pts.push_back(v[i]);
      if (i + 1 < n)
        append_bulge(pts, v[i], v[i + 1], bulge[i], rule);
      else if (closed)
        append_bulge(pts, v[i], v[0], bulge[i], rule);
    }
    emit(pts, closed, to_m, layer);
  }

  void lwpolyline(const Entity& e, const Transform& to_m, const std::string& layer) {
    const auto frame = object_frame(e, e.number(38, 0.0));
    if (!frame) return void(++out_.off_plane);
    std::vector<Point2> v;
    std::vector<double> bulge;
    for (const Group& g : e.groups) {
      if (g.code == 10) {
        v.emplace_back(to_double(g), 0.0);
        bulge.push_back(0.0);
      } else if (g.code == 20 && !v.empty()) {
        v.back().y() = to_double(g);
      } else if (g.code == 42 && !v.empty()) {
        bulge.back() = to_double(g);
      }
    }
    bulged(v, bulge, (e.integer(70, 0) & 1) != 0, to_m.then(*frame), layer);
  }

  void polyline(const Entity& e, const Transform& to_m, const std::string& layer) {
    const long flags = e.integer(70, 0);
    if (flags & (16 | 64)) return void(++out_.ignored["POLYLINE (polygon/polyface mesh)"]);
    const bool is_3d = (flags & 8) != 0;  // 3D polyline: WCS vertices, no bulges
    std::optional<Transform> frame = Transform{};
    if (!is_3d) frame = object_frame(e, e.number(30, 0.0));
    if (!frame) return void(++out_.off_plane);
    std::vector<Point2> v;
    std::vector<double> bulge;
    for (const Entity& vertex : e.vertices) {
      if (vertex.integer(70, 0) & 16) continue;  // spline frame control point
      v.emplace_back(vertex.number(10, 0.0), vertex.number(20, 0.0));
      bulge.push_back(is_3d ? 0.0 : vertex.number(42, 0.0));
    }
    bulged(v, bulge, (flags & 1) != 0, to_m.then(*frame), layer);
  }

  void arc(const Entity& e, const Transform& to_m, const std::string& layer) {
    const auto frame = object_frame(e, e.number(30, 0.0));
    if (!frame) return void(++out_.off_plane);
    const Point2 centre(e.number(10, 0.0), e.number(20, 0.0));
    const double radius = e.number(40, 0.0);
    if (!(radius > 0.0)) return void(++out_.degenerate);
    const Transform t = to_m.then(*frame);
    const ChordRule rule = rule_for(t);
    std::vector<Point2> pts;
    if (e.type == "CIRCLE") {
      // n points at angles 2 pi k / n, k < n; the closing chord is implicit.
      const int n = arc_segments(radius, 2.0 * std::numbers::pi, rule);
      for (int k = 0; k < n; ++k) {
        const double a = 2.0 * std::numbers::pi * k / n;
        pts.emplace_back(centre.x() + radius * std::cos(a), centre.y() + radius * std::sin(a));
      }
      return emit(pts, true, t, layer);
    }
    // ARC: counter-clockwise from start angle 50 to end angle 51 [deg].
    const double a0 = e.number(50, 0.0) * kDegToRad;
    double sweep = e.number(51, 360.0) * kDegToRad - a0;
    sweep = std::fmod(sweep, 2.0 * std::numbers::pi);
    if (sweep <= 0.0) sweep += 2.0 * std::numbers::pi;
    append_arc(pts, centre, radius, a0, sweep, rule, true);
    emit(pts, false, t, layer);
  }

  void ellipse(const Entity& e, const Transform& to_m, const std::string& layer) {
    // Centre and major axis are in WCS; the minor axis is ratio * (N x major).
    const Eigen::Vector3d c(e.number(10, 0.0), e.number(20, 0.0), e.number(30, 0.0));
    const Eigen::Vector3d major(e.number(11, 0.0), e.number(21, 0.0), e.number(31, 0.0));
    const Eigen::Vector3d n = extrusion(e);
    if (std::abs(n.z()) < 1e-3) return void(++out_.off_plane);
    const double ratio = e.number(40, 1.0);
    if (!(major.norm() > 0.0) || !(ratio > 0.0)) return void(++out_.degenerate);
    const Eigen::Vector3d minor = ratio * n.cross(major);
    const double t0 = e.number(41, 0.0);
    double sweep = std::fmod(e.number(42, 2.0 * std::numbers::pi) - t0, 2.0 * std::numbers::pi);
    if (sweep <= 1e-12) sweep += 2.0 * std::numbers::pi;
    const bool full = std::abs(sweep - 2.0 * std::numbers::pi) < 1e-9;
    std::vector<Point2> pts;
    append_ellipse(pts, c.head<2>(), major.head<2>(), minor.head<2>(), t0, t0 + sweep,
                   rule_for(to_m), !full);
    emit(pts, full, to_m, layer);
  }

  // SPLINE: WCS control points (10/20) with knots (40) and weights (41), or fit
  // points (11/21) with optional end tangents (12/22, 13/23); flag 70 & 1 closed.
  void spline(const Entity& e, const Transform& to_m, const std::string& layer) {
    BSpline s;
    s.degree = static_cast<int>(e.integer(71, 3));
    std::vector<Point2> fit;
    std::optional<Point2> t0, t1;
    for (const Group& g : e.groups) {
      switch (g.code) {
        case 40:
          s.knots.push_back(to_double(g));
          break;
        case 41:
          s.weights.push_back(to_double(g));
          break;
        case 10:
          s.control.emplace_back(to_double(g), 0.0);
          break;
        case 20:
          if (!s.control.empty()) s.control.back().y() = to_double(g);
          break;
        case 11:
          fit.emplace_back(to_double(g), 0.0);
          break;
        case 21:
          if (!fit.empty()) fit.back().y() = to_double(g);
          break;
        case 12:
          t0 = Point2(to_double(g), 0.0);
          break;
        case 22:
          if (t0) t0->y() = to_double(g);
          break;
        case 13:
          t1 = Point2(to_double(g), 0.0);
          break;
        case 23:
          if (t1) t1->y() = to_double(g);
          break;
        default:
          break;
      }
    }
    if (s.control.empty() && fit.size() >= 2) s = interpolate_spline(fit, s.degree, t0, t1);
    if (spline_problem(s)) return void(++out_.bad_splines);
    emit(discretize_spline(s, rule_for(to_m)), (e.integer(70, 0) & 1) != 0, to_m, layer);
  }

  void fill(const std::vector<std::vector<Point2>>& loops, const Transform& t,
            const std::string& layer, const std::string& type) {
    FilledArea area{layer, type, {}};
    for (const std::vector<Point2>& loop : loops) {
      geometry::Ring ring;
      if (!to_metres(loop, t, ring.points)) continue;
      if (ring.points.size() > 1 && (ring.points.front() - ring.points.back()).norm() <= 1e-9)
        ring.points.pop_back();
      if (ring.points.size() < 3) {
        ++out_.degenerate;
        continue;
      }
      area.loops.push_back(std::move(ring));
    }
    if (!area.loops.empty()) out_.fills.push_back(std::move(area));
  }

  void hatch(const Entity& e, const Transform& to_m, const std::string& layer) {
    const auto frame = object_frame(e, e.number(30, 0.0));  // 10/20/30: (0, 0, elevation)
    if (!frame) return void(++out_.off_plane);
    const Transform t = to_m.then(*frame);
    std::vector<HatchLoop> loops;
    try {
      loops = read_hatch_loops(e, rule_for(t));
    } catch (const std::runtime_error&) {
      return void(++out_.bad_hatches);
    }
    std::vector<std::vector<Point2>> points;
    for (HatchLoop& loop : loops) {
      if (loop.gap) ++out_.hatch_gaps;
      points.push_back(std::move(loop.points));
    }
    fill(points, t, layer, "HATCH");
  }

  // SOLID / TRACE: corners 10, 11, 12, 13 (13 = 12 for a triangle), outlined in
  // the order 10, 11, 13, 12.
  void solid(const Entity& e, const Transform& to_m, const std::string& layer) {
    const auto frame = object_frame(e, e.number(30, 0.0));
    if (!frame) return void(++out_.off_plane);
    const Point2 p2(e.number(12, 0.0), e.number(22, 0.0));
    fill({{{e.number(10, 0.0), e.number(20, 0.0)},
           {e.number(11, 0.0), e.number(21, 0.0)},
           {e.number(13, p2.x()), e.number(23, p2.y())},
           p2}},
         to_m.then(*frame), layer, "SOLID");
  }

  void point(const Entity& e, const Transform& to_m) {
    const Point2 p = to_m.apply({e.number(10, 0.0), e.number(20, 0.0)});
    if (out_.start) return void(++out_.extra_starts);
    out_.start = p;
  }

  void insert(const Entity& e, const Transform& to_m, const std::string& layer, int depth) {
    const std::string name = e.text(2, "");
    const auto it = drawing_.blocks.find(upper(name));
    if (it == drawing_.blocks.end()) return void(++out_.undefined_blocks[name]);
    const Block& block = it->second;
    if (block.external) return void(out_.external_blocks.insert(name));
    if (depth >= config_.max_block_depth)
      throw std::runtime_error("line " + std::to_string(e.line) + ": INSERT nesting deeper than " +
                               std::to_string(config_.max_block_depth) + " (block '" + name +
                               "' inserts itself?)");
    const auto frame = object_frame(e, e.number(30, 0.0));
    if (!frame) return void(++out_.off_plane);
    // block point p -> OCS: insertion + R(rotation) (S (p - base) + array offset)
    const Eigen::Matrix2d rot = rotation(e.number(50, 0.0));
    const Eigen::Matrix2d scale =
        Eigen::Vector2d(e.number(41, 1.0), e.number(42, 1.0)).asDiagonal();
    const long columns = std::max(1L, e.integer(70, 1));
    const long rows = std::max(1L, e.integer(71, 1));
    if (columns > 100000 || rows > 100000 || columns * rows > 100000)
      throw std::runtime_error("line " + std::to_string(e.line) + ": MINSERT of " +
                               std::to_string(columns * rows) + " copies is implausible");
    const Point2 insertion(e.number(10, 0.0), e.number(20, 0.0));
    const double column_spacing = e.number(44, 0.0);
    const double row_spacing = e.number(45, 0.0);
    for (long r = 0; r < rows; ++r) {
      for (long c = 0; c < columns; ++c) {
        const Point2 array_offset(c * column_spacing, r * row_spacing);
        Transform local;
        local.linear = rot * scale;
        local.offset = insertion + rot * (array_offset - scale * block.base);
        const Transform child = to_m.then(*frame).then(local);
        for (const Entity& inner : block.entities) entity(inner, child, layer, depth + 1);
      }
    }
  }

  const DxfConfig& config_;
  const Drawing& drawing_;
  Collected& out_;
  long expanded_ = 0;
};

}  // namespace

Collected collect(const Drawing& drawing, const DxfConfig& config, double metres_per_unit) {
  Collected out;
  Transform to_m;
  to_m.linear *= metres_per_unit;
  Emitter emitter(config, drawing, out);
  for (const Entity& e : drawing.entities) {
    if (e.integer(67, 0) == 1) {  // paper space: layout sheets, not the building
      ++out.paper_space;
      continue;
    }
    emitter.entity(e, to_m, "", 0);
  }
  return out;
}

}  // namespace fpx::floorplan::dxf
