// DXF reader: entities (and expanded blocks) -> wall polylines in metres.

#include "fpx/floorplan/dxf_reader.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "dxf_curves.hpp"
#include "dxf_model.hpp"
#include "dxf_tokens.hpp"
#include "fpx/geometry/input_error.hpp"

namespace fpx::floorplan {
namespace {

using dxf::Entity;
using geometry::Point2;

constexpr double kDegToRad = std::numbers::pi / 180.0;

/// p -> linear * p + offset: drawing (or block, or object) coordinates to metres.
struct Transform {
  Eigen::Matrix2d linear = Eigen::Matrix2d::Identity();
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();

  Point2 apply(const Point2& p) const { return linear * p + offset; }
  Transform then(const Transform& inner) const {  // this o inner
    return {linear * inner.linear, linear * inner.offset + offset};
  }
  double max_scale() const { return Eigen::JacobiSVD<Eigen::Matrix2d>(linear).singularValues()(0); }
};

/// The object coordinate system of a planar entity with extrusion direction N
/// (groups 210/220/230), by the DXF arbitrary-axis algorithm:
///   Ax = (|Nx| < 1/64 and |Ny| < 1/64) ? Wy x N : Wz x N,   Ay = N x Ax,
///   world = x Ax + y Ay + elevation N, projected to XY.
/// Returns nullopt when the entity's plane is (nearly) perpendicular to the floor.
std::optional<Transform> object_frame(const Entity& e, double elevation) {
  Eigen::Vector3d n(e.number(210, 0.0), e.number(220, 0.0), e.number(230, 1.0));
  if (n.norm() == 0.0) n = Eigen::Vector3d::UnitZ();
  n.normalize();
  if (std::abs(n.z()) < 1e-3) return std::nullopt;
  if (n == Eigen::Vector3d::UnitZ() && elevation == 0.0) return Transform{};
  const double limit = 1.0 / 64.0;
  Eigen::Vector3d ax = (std::abs(n.x()) < limit && std::abs(n.y()) < limit)
                           ? Eigen::Vector3d::UnitY().cross(n)
                           : Eigen::Vector3d::UnitZ().cross(n);
  ax.normalize();
  const Eigen::Vector3d ay = n.cross(ax).normalized();
  Transform t;
  t.linear.col(0) = ax.head<2>();
  t.linear.col(1) = ay.head<2>();
  t.offset = elevation * n.head<2>();
  return t;
}

bool equals_ignore_case(std::string_view a, std::string_view b) {
  return dxf::upper(a) == dxf::upper(b);
}

class Emitter {
 public:
  Emitter(const DxfConfig& config, const dxf::Drawing& drawing, VectorInput& out)
      : config_(config), drawing_(drawing), out_(out) {}

  void entity(const Entity& e, const Transform& to_m, const std::string& inherited_layer,
              int depth) {
    // Nested MINSERTs multiply; a hostile or broken file must not expand forever.
    if (++expanded_ > kMaxExpandedEntities)
      throw std::runtime_error("the drawing expands to more than " +
                               std::to_string(kMaxExpandedEntities) +
                               " entities through its blocks");
    std::string layer = e.text(8, "0");
    if (layer == "0" && !inherited_layer.empty()) layer = inherited_layer;
    if (e.type == "INSERT") return insert(e, to_m, layer, depth);
    if (e.type == "POINT") return point(e, to_m, layer);
    static const char* const kCurves[] = {"LINE", "LWPOLYLINE", "POLYLINE",
                                          "ARC",  "CIRCLE",     "ELLIPSE"};
    if (std::find(std::begin(kCurves), std::end(kCurves), e.type) == std::end(kCurves)) {
      ++ignored_[e.type];
      return;
    }
    auto& seen = layers_[dxf::upper(layer)];
    seen.first = layer;
    ++seen.second;
    if (!keep_layer(layer)) return;
    if (e.type == "LINE") line(e, to_m, layer);
    if (e.type == "LWPOLYLINE") lwpolyline(e, to_m, layer);
    if (e.type == "POLYLINE") polyline(e, to_m, layer);
    if (e.type == "ARC" || e.type == "CIRCLE") arc(e, to_m, layer);
    if (e.type == "ELLIPSE") ellipse(e, to_m, layer);
  }

  void finish() {
    for (const auto& [type, count] : ignored_)
      out_.warnings.push_back("ignored " + std::to_string(count) + " " + type + " entities");
    if (degenerate_ > 0)
      out_.warnings.push_back("skipped " + std::to_string(degenerate_) +
                              " degenerate curves (zero length or radius)");
    if (off_plane_ > 0)
      out_.warnings.push_back("skipped " + std::to_string(off_plane_) +
                              " curves whose plane is perpendicular to the floor");
  }

  /// "A-WALL (12), DOORS (3)" or "none".
  std::string layers_found() const {
    std::string s;
    for (const auto& [key, entry] : layers_)
      s += (s.empty() ? "" : ", ") + entry.first + " (" + std::to_string(entry.second) + ")";
    return s.empty() ? "none" : s;
  }

 private:
  bool keep_layer(const std::string& layer) const {
    if (config_.layers.empty()) return true;
    return std::any_of(config_.layers.begin(), config_.layers.end(),
                       [&](const std::string& l) { return equals_ignore_case(l, layer); });
  }

  dxf::ChordRule rule_for(const Transform& to_m) const {
    const double scale = to_m.max_scale();
    return {scale > 0.0 ? config_.chord_tolerance_m / scale : config_.chord_tolerance_m,
            config_.max_segments_per_arc};
  }

  // Local points -> metres, dropping repeated points; degenerate curves are counted.
  void emit(const std::vector<Point2>& local, bool closed, const Transform& to_m,
            const std::string& layer) {
    Polyline pl;
    pl.layer = layer;
    for (const Point2& p : local) {
      const Point2 q = to_m.apply(p);
      if (!pl.points.empty() && (q - pl.points.back()).norm() <= 1e-9) continue;
      pl.points.push_back(q);
    }
    if (closed && pl.points.size() > 1 && (pl.points.front() - pl.points.back()).norm() <= 1e-9)
      pl.points.pop_back();
    pl.closed = closed && pl.points.size() >= 3;
    if (pl.points.size() < 2) {
      ++degenerate_;
      return;
    }
    out_.walls.push_back(std::move(pl));
  }

  void line(const Entity& e, const Transform& to_m, const std::string& layer) {
    emit({{e.number(10, 0.0), e.number(20, 0.0)}, {e.number(11, 0.0), e.number(21, 0.0)}}, false,
         to_m, layer);
  }

  // Vertices with bulges; bulge i belongs to the segment from vertex i to i+1
  // (to vertex 0 for the closing segment of a closed polyline).
  void bulged(const std::vector<Point2>& v, const std::vector<double>& bulge, bool closed,
              const Transform& to_m, const std::string& layer) {
    const dxf::ChordRule rule = rule_for(to_m);
    std::vector<Point2> pts;
    const std::size_t n = v.size();
    for (std::size_t i = 0; i < n; ++i) {
      pts.push_back(v[i]);
      if (i + 1 < n)
        dxf::append_bulge(pts, v[i], v[i + 1], bulge[i], rule);
      else if (closed)
        dxf::append_bulge(pts, v[i], v[0], bulge[i], rule);
    }
    emit(pts, closed, to_m, layer);
  }

  void lwpolyline(const Entity& e, const Transform& to_m, const std::string& layer) {
    const auto frame = object_frame(e, e.number(38, 0.0));
    if (!frame) return void(++off_plane_);
    std::vector<Point2> v;
    std::vector<double> bulge;
    for (const dxf::Group& g : e.groups) {
      if (g.code == 10) {
        v.emplace_back(dxf::to_double(g), 0.0);
        bulge.push_back(0.0);
      } else if (g.code == 20 && !v.empty()) {
        v.back().y() = dxf::to_double(g);
      } else if (g.code == 42 && !v.empty()) {
        bulge.back() = dxf::to_double(g);
      }
    }
    bulged(v, bulge, (e.integer(70, 0) & 1) != 0, to_m.then(*frame), layer);
  }

  void polyline(const Entity& e, const Transform& to_m, const std::string& layer) {
    const long flags = e.integer(70, 0);
    if (flags & (16 | 64)) {
      ++ignored_["POLYLINE (polygon/polyface mesh)"];
      return;
    }
    const bool is_3d = (flags & 8) != 0;  // 3D polyline: WCS vertices, no bulges
    std::optional<Transform> frame = Transform{};
    if (!is_3d) frame = object_frame(e, e.number(30, 0.0));
    if (!frame) return void(++off_plane_);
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
    if (!frame) return void(++off_plane_);
    const Point2 centre(e.number(10, 0.0), e.number(20, 0.0));
    const double radius = e.number(40, 0.0);
    if (!(radius > 0.0)) return void(++degenerate_);
    const Transform t = to_m.then(*frame);
    const dxf::ChordRule rule = rule_for(t);
    std::vector<Point2> pts;
    if (e.type == "CIRCLE") {
      // n points at angles 2 pi k / n, k < n; the closing chord is implicit.
      const int n = dxf::arc_segments(radius, 2.0 * std::numbers::pi, rule);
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
    dxf::append_arc(pts, centre, radius, a0, sweep, rule, true);
    emit(pts, false, t, layer);
  }

  void ellipse(const Entity& e, const Transform& to_m, const std::string& layer) {
    // Centre and major axis are in WCS; the minor axis is ratio * (N x major).
    const Eigen::Vector3d c(e.number(10, 0.0), e.number(20, 0.0), e.number(30, 0.0));
    const Eigen::Vector3d major(e.number(11, 0.0), e.number(21, 0.0), e.number(31, 0.0));
    Eigen::Vector3d n(e.number(210, 0.0), e.number(220, 0.0), e.number(230, 1.0));
    if (n.norm() == 0.0) n = Eigen::Vector3d::UnitZ();
    n.normalize();
    if (std::abs(n.z()) < 1e-3) return void(++off_plane_);
    const double ratio = e.number(40, 1.0);
    if (!(major.norm() > 0.0) || !(ratio > 0.0)) return void(++degenerate_);
    const Eigen::Vector3d minor = ratio * n.cross(major);
    const double t0 = e.number(41, 0.0);
    double sweep = std::fmod(e.number(42, 2.0 * std::numbers::pi) - t0, 2.0 * std::numbers::pi);
    if (sweep <= 1e-12) sweep += 2.0 * std::numbers::pi;
    const bool full = std::abs(sweep - 2.0 * std::numbers::pi) < 1e-9;
    std::vector<Point2> pts;
    dxf::append_ellipse(pts, c.head<2>(), major.head<2>(), minor.head<2>(), t0, t0 + sweep,
                        rule_for(to_m), !full);
    emit(pts, full, to_m, layer);
  }

  void point(const Entity& e, const Transform& to_m, const std::string& layer) {
    if (config_.start_layer.empty() || !equals_ignore_case(layer, config_.start_layer)) {
      ++ignored_["POINT"];
      return;
    }
    const Point2 p = to_m.apply({e.number(10, 0.0), e.number(20, 0.0)});
    if (out_.start) {
      out_.warnings.push_back("more than one POINT on layer " + config_.start_layer +
                              "; the first is the start");
      return;
    }
    out_.start = p;
  }

  void insert(const Entity& e, const Transform& to_m, const std::string& layer, int depth) {
    const std::string name = e.text(2, "");
    const auto it = drawing_.blocks.find(dxf::upper(name));
    if (it == drawing_.blocks.end()) {
      out_.warnings.push_back("line " + std::to_string(e.line) + ": INSERT of undefined block '" +
                              name + "' ignored");
      return;
    }
    const dxf::Block& block = it->second;
    if (block.external) {
      out_.warnings.push_back("external reference block '" + name + "' not loaded");
      return;
    }
    if (depth >= config_.max_block_depth)
      throw std::runtime_error("line " + std::to_string(e.line) + ": INSERT nesting deeper than " +
                               std::to_string(config_.max_block_depth) + " (block '" + name +
                               "' inserts itself?)");
    const auto frame = object_frame(e, e.number(30, 0.0));
    if (!frame) return void(++off_plane_);
    // block point p -> OCS: insertion + R(rotation) (S (p - base) + array offset)
    const double rotation = e.number(50, 0.0) * kDegToRad;
    const Eigen::Matrix2d rot = Eigen::Rotation2Dd(rotation).toRotationMatrix();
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
  const dxf::Drawing& drawing_;
  VectorInput& out_;
  std::map<std::string, std::pair<std::string, int>> layers_;  // upper name -> (name, count)
  std::map<std::string, int> ignored_;
  int degenerate_ = 0;
  int off_plane_ = 0;
  long expanded_ = 0;
  static constexpr long kMaxExpandedEntities = 5'000'000;
};

std::string format_number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

double unit_name_to_metres(const std::string& name) {
  static const std::map<std::string, double> kNames{
      {"m", 1.0},       {"metre", 1.0},   {"meter", 1.0},     {"metres", 1.0}, {"meters", 1.0},
      {"cm", 1e-2},     {"mm", 1e-3},     {"dm", 1e-1},       {"km", 1e3},     {"um", 1e-6},
      {"in", 0.0254},   {"inch", 0.0254}, {"inches", 0.0254}, {"ft", 0.3048},  {"foot", 0.3048},
      {"feet", 0.3048}, {"yd", 0.9144}};
  const auto it = kNames.find(name);
  if (it == kNames.end())
    throw std::runtime_error("config: unknown units '" + name +
                             "' (expected m, cm, mm, dm, km, um, in, ft or yd)");
  return it->second;
}

// Metres per drawing unit and the note explaining where it came from.
std::pair<double, std::string> resolve_units(const DxfConfig& config, std::optional<int> insunits) {
  const std::string header = insunits ? "$INSUNITS=" + std::to_string(*insunits) + " (" +
                                            dxf_insunits_name(*insunits) + ")"
                                      : "no $INSUNITS";
  if (!(config.unit_scale >= 0.0) || !std::isfinite(config.unit_scale))
    throw std::runtime_error("config: unit_scale must be a finite number >= 0");
  if (config.unit_scale > 0.0)
    return {config.unit_scale, "unit_scale override: " + format_number(config.unit_scale) +
                                   " m per drawing unit (header: " + header + ")"};
  if (!config.units.empty()) {
    const double s = unit_name_to_metres(config.units);
    return {s, "units override '" + config.units + "': " + format_number(s) +
                   " m per drawing unit (header: " + header + ")"};
  }
  if (insunits && *insunits != 0) {
    double s = 0.0;
    try {
      s = dxf_insunits_to_metres(*insunits);
    } catch (const std::out_of_range&) {
      throw std::runtime_error("header $INSUNITS=" + std::to_string(*insunits) +
                               " is not a defined unit code; set units in the config");
    }
    return {s, header + ": " + format_number(s) + " m per drawing unit"};
  }
  if (!(config.unitless_scale > 0.0) || !std::isfinite(config.unitless_scale))
    throw std::runtime_error("config: unitless_scale must be a finite number > 0");
  return {config.unitless_scale, header + " (unitless): assuming " +
                                     format_number(config.unitless_scale) + " m per drawing unit"};
}

// True when the text starts like an ASCII DXF: (0, SECTION) after optional comments.
bool looks_like_dxf(std::string_view text) {
  std::istringstream in{std::string(text.substr(0, 4096))};
  std::string code, value;
  while (std::getline(in, code) && std::getline(in, value)) {
    const auto trim = [](std::string s) {
      s.erase(0, s.find_first_not_of(" \t\r\xEF\xBB\xBF"));
      s.erase(s.find_last_not_of(" \t\r") + 1);
      return s;
    };
    code = trim(code);
    if (code == "999") continue;
    return code == "0" && trim(value) == "SECTION";
  }
  return false;
}

}  // namespace

VectorInput parse_dxf(std::string_view text, const std::string& source, const DxfConfig& config) {
  if (text.substr(0, 18) == "AutoCAD Binary DXF")
    throw geometry::InputError(source,
                               "binary DXF is not supported; save the drawing as ASCII DXF");
  if (!looks_like_dxf(text))
    throw geometry::InputError(source,
                               "not a DXF file: expected group-code/value lines starting with "
                               "0 / SECTION");
  try {
    const dxf::Drawing drawing = dxf::build_drawing(dxf::tokenize(text));
    VectorInput out;
    const auto [metres_per_unit, note] = resolve_units(config, drawing.insunits);
    out.units_note = note;
    out.warnings = drawing.warnings;
    if (!(config.chord_tolerance_m > 0.0))
      throw std::runtime_error("config: chord_tolerance_m must be > 0");
    Transform to_m;
    to_m.linear *= metres_per_unit;
    Emitter emitter(config, drawing, out);
    for (const Entity& e : drawing.entities) {
      if (e.integer(67, 0) == 1) continue;  // paper space: layout sheets, not the building
      emitter.entity(e, to_m, "", 0);
    }
    emitter.finish();
    if (out.walls.empty()) {
      std::string filter;
      for (const std::string& l : config.layers) filter += (filter.empty() ? "" : ", ") + l;
      throw std::runtime_error(
          "no walls: no LINE/LWPOLYLINE/POLYLINE/ARC/CIRCLE/ELLIPSE " +
          (filter.empty() ? std::string("in the drawing") : "on layers [" + filter + "]") +
          "; layers with such entities: " + emitter.layers_found());
    }
    return out;
  } catch (const geometry::InputError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw geometry::InputError(source, e.what());
  }
}

VectorInput read_dxf(const std::string& path, const DxfConfig& config) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw geometry::InputError(path, "cannot open the file for reading");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw geometry::InputError(path, "read error");
  return parse_dxf(buffer.str(), path, config);
}

}  // namespace fpx::floorplan
