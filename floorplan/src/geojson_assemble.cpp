// GeoJSON items by role -> free areas, walls, solids, openings, obstacles, rooms, start.

#include <algorithm>
#include <map>
#include <stdexcept>

#include "geojson_items.hpp"

namespace fpx::floorplan::geojson {
namespace {

using geometry::Point2;

geometry::Ring ring_m(const RawRing& r, const ToMetres& to_m) {
  geometry::Ring ring;
  for (const Point2& p : r) ring.points.push_back(to_m(p));
  return ring;
}

geometry::PolygonWithHoles polygon_m(const RawPolygon& poly, const ToMetres& to_m) {
  geometry::PolygonWithHoles shape{ring_m(poly.rings[0], to_m), {}};
  for (std::size_t h = 1; h < poly.rings.size(); ++h)
    shape.holes.push_back(ring_m(poly.rings[h], to_m));
  geometry::normalize_orientation(shape);
  return shape;
}

// A rectangle of the given depth centred on segment ab (a door along a wall line).
geometry::PolygonWithHoles widened(const Point2& a, const Point2& b, double depth) {
  const Point2 n = Point2(a.y() - b.y(), b.x() - a.x()).normalized() * (0.5 * depth);
  geometry::PolygonWithHoles r{geometry::Ring{{a - n, b - n, b + n, a + n}}, {}};
  geometry::normalize_orientation(r);
  return r;
}

geometry::PolygonWithHoles square(const Point2& c, double side) {
  const double h = 0.5 * side;
  return {
      geometry::Ring{{c + Point2(-h, -h), c + Point2(h, -h), c + Point2(h, h), c + Point2(-h, h)}},
      {}};
}

LabelledBox room_of(const geometry::PolygonWithHoles& shape, const std::string& label) {
  Eigen::AlignedBox2d box;
  for (const Point2& p : shape.outer.points) box.extend(p);
  return LabelledBox{label, box.min(), box.max(), shape.outer};
}

// The role's label for a room: its name, else what made it free ("room", "hallway").
std::string room_label(const RawItem& item) {
  if (!item.label.empty()) return item.label;
  const std::string& b = item.role.because;
  const auto eq = b.find('='), space = b.find(' ');
  return eq == std::string::npos ? "" : b.substr(eq + 1, space - eq - 1);
}

class Assembler {
 public:
  Assembler(const ToMetres& to_m, const GeoJsonConfig& config, bool has_envelope)
      : to_m_(to_m), config_(config), has_envelope_(has_envelope) {}

  void add(const RawItem& item) {
    switch (item.role.role) {
      case FeatureRole::kStart:
        return start(item);
      case FeatureRole::kFree:
        return free(item);
      case FeatureRole::kWall:
        return wall(item);
      case FeatureRole::kObstacle:
        return obstacle(item);
      case FeatureRole::kOpening:
        return opening(item);
      case FeatureRole::kIgnore:
        return;
    }
  }

  VectorInput finish() {
    if (unused_points_ > 0)
      out_.warnings.push_back(std::to_string(unused_points_) +
                              " Point positions without a role that uses points ignored");
    if (unused_lines_ > 0)
      out_.warnings.push_back(std::to_string(unused_lines_) +
                              " lines of free features ignored (free space needs polygons)");
    return std::move(out_);
  }

 private:
  void start(const RawItem& item) {
    if (item.points.size() != 1 || !item.polygons.empty() || !item.lines.empty())
      throw std::runtime_error(item.path + ": a \"start\" feature must be a single Point");
    if (out_.start) throw std::runtime_error(item.path + ": more than one \"start\" feature");
    out_.start = to_m_(item.points.front());
  }

  void lines_as_walls(const RawItem& item) {
    for (const auto& line : item.lines) {
      Polyline pl;
      for (const Point2& p : line) pl.points.push_back(to_m_(p));
      pl.layer = item.layer;
      if (pl.points.size() >= 2) out_.walls.push_back(std::move(pl));
    }
  }

  void free(const RawItem& item) {
    unused_points_ += static_cast<int>(item.points.size());
    if (item.role.plain)
      lines_as_walls(item);
    else
      unused_lines_ += static_cast<int>(item.lines.size());
    for (const RawPolygon& poly : item.polygons) {
      geometry::PolygonWithHoles shape = polygon_m(poly, to_m_);
      if (!item.role.plain || !item.label.empty())
        if (!item.role.envelope) out_.rooms.push_back(room_of(shape, room_label(item)));
      if (has_envelope_ && !item.role.envelope) continue;  // the envelope bounds the rooms
      if (shape.holes.empty())
        out_.free_areas.push_back(std::move(shape.outer));
      else
        out_.free_polygons.push_back(std::move(shape));
    }
  }

  void wall(const RawItem& item) {
    unused_points_ += static_cast<int>(item.points.size());
    lines_as_walls(item);
    for (const RawPolygon& poly : item.polygons)
      for (const RawRing& r : poly.rings)
        out_.walls.push_back(Polyline{ring_m(r, to_m_).points, true, item.layer});
  }

  void obstacle(const RawItem& item) {
    unused_points_ += static_cast<int>(item.points.size());
    lines_as_walls(item);
    for (const RawPolygon& poly : item.polygons) {
      geometry::PolygonWithHoles shape = polygon_m(poly, to_m_);
      if (!item.height_m) {
        out_.solids.push_back(std::move(shape));
        continue;
      }
      out_.obstacles.push_back(ObstacleFootprint{shape.outer, *item.height_m, item.label});
      if (!shape.holes.empty())
        out_.warnings.push_back(item.path + ": obstacle holes ignored (footprint filled)");
    }
  }

  void opening(const RawItem& item) {
    for (const RawPolygon& poly : item.polygons) out_.openings.push_back(polygon_m(poly, to_m_));
    for (const auto& line : item.lines)
      for (std::size_t i = 0; i + 1 < line.size(); ++i)
        out_.openings.push_back(
            widened(to_m_(line[i]), to_m_(line[i + 1]), config_.opening_line_depth_m));
    for (const Point2& p : item.points)
      out_.openings.push_back(square(to_m_(p), config_.door_width_m));
  }

  const ToMetres& to_m_;
  const GeoJsonConfig& config_;
  bool has_envelope_;
  VectorInput out_;
  int unused_points_ = 0;
  int unused_lines_ = 0;
};

}  // namespace

VectorInput assemble(const std::vector<RawItem>& items, const ToMetres& to_m,
                     const GeoJsonConfig& config) {
  const bool has_envelope = std::any_of(items.begin(), items.end(), [](const RawItem& i) {
    return i.role.envelope && i.role.role == FeatureRole::kFree && !i.polygons.empty();
  });
  Assembler assembler(to_m, config, has_envelope);
  for (const RawItem& item : items) assembler.add(item);
  return assembler.finish();
}

std::string roles_note(const std::vector<RawItem>& items) {
  std::vector<std::string> order;
  std::map<std::string, int> counts;
  for (const RawItem& item : items) {
    const std::string key = item.role.because + " -> " + to_string(item.role.role);
    if (counts[key]++ == 0) order.push_back(key);
  }
  std::string note = "roles:";
  for (std::size_t i = 0; i < order.size(); ++i)
    note += (i ? ", " : " ") + order[i] + " " + std::to_string(counts[order[i]]);
  return note;
}

}  // namespace fpx::floorplan::geojson
