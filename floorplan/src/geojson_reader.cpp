// GeoJSON reader: features -> free areas, walls, obstacles, start (metres).

#include "fpx/floorplan/geojson_reader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "fpx/floorplan/geojson_projection.hpp"
#include "fpx/geometry/input_error.hpp"
#include "geojson_crs.hpp"
#include "geojson_items.hpp"

namespace fpx::floorplan {
namespace {

using geometry::Point2;
using nlohmann::json;

using RawRing = geojson::RawRing;
using RawPolygon = geojson::RawPolygon;
using RawItem = geojson::RawItem;

std::string fmt(double x) {
  std::ostringstream s;
  s.precision(10);
  s << x;
  return s.str();
}

class Reader {
 public:
  Reader(const GeoJsonConfig& config, geojson::Frame frame) : config_(config), frame_(frame) {}

  void root(const json& j) {
    const std::string type = type_of(j, "(root)");
    if (type == "FeatureCollection") {
      const auto f = j.find("features");
      if (f == j.end() || !f->is_array())
        throw std::runtime_error("FeatureCollection without a \"features\" array");
      for (std::size_t i = 0; i < f->size(); ++i)
        feature((*f)[i], "features[" + std::to_string(i) + "]");
    } else if (type == "Feature") {
      feature(j, "(root)");
    } else {
      RawItem item;
      item.path = "(root)";
      item.role = indoor::classify(json(), "", has_polygons(j), config_.role_rules);
      geometry(j, "(root)", item);
      items_.push_back(std::move(item));
    }
  }

  std::vector<RawItem>& items() { return items_; }

 private:
  static std::string type_of(const json& j, const std::string& path) {
    if (!j.is_object()) throw std::runtime_error(path + ": expected a JSON object");
    const auto t = j.find("type");
    if (t == j.end() || !t->is_string())
      throw std::runtime_error(path + ": missing \"type\" string member");
    return t->get<std::string>();
  }

  void feature(const json& j, const std::string& path) {
    if (type_of(j, path) != "Feature")
      throw std::runtime_error(path + ": expected type \"Feature\", found \"" +
                               j["type"].get<std::string>() + "\"");
    RawItem item;
    item.path = path;
    static const json kNoProperties;
    const json* props = &kNoProperties;
    if (const auto p = j.find("properties"); p != j.end() && !p->is_null()) {
      if (!p->is_object()) throw std::runtime_error(path + ".properties: expected an object");
      properties(*p, path + ".properties", item);
      props = &*p;
    }
    const auto geom = j.find("geometry");
    if (geom == j.end()) throw std::runtime_error(path + ": Feature without a \"geometry\" member");
    if (geom->is_null()) return;  // an unlocated feature (RFC 7946 3.2)
    std::string feature_type;     // IMDF's Feature member
    if (const auto t = j.find("feature_type"); t != j.end() && t->is_string())
      feature_type = t->get<std::string>();
    static const json kNoId;
    const auto id = j.find("id");
    try {
      item.role = indoor::classify(*props, feature_type, has_polygons(*geom), config_.role_rules);
      item.level = indoor::level_tag(*props, id == j.end() ? kNoId : *id, feature_type);
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(path + ".properties." + e.what());
    }
    if (item.role.role != FeatureRole::kIgnore) geometry(*geom, path + ".geometry", item);
    items_.push_back(std::move(item));
  }

  // Whether a geometry holds polygons, read from its type members only.
  static bool has_polygons(const json& g) {
    if (!g.is_object()) return false;
    const auto t = g.find("type");
    if (t == g.end() || !t->is_string()) return false;
    const std::string type = t->get<std::string>();
    if (type == "Polygon" || type == "MultiPolygon") return true;
    const auto members = g.find("geometries");
    if (type != "GeometryCollection" || members == g.end() || !members->is_array()) return false;
    return std::any_of(members->begin(), members->end(), has_polygons);
  }

  static void properties(const json& p, const std::string& path, RawItem& item) {
    if (const auto h = p.find("height_m"); h != p.end() && !h->is_null()) {
      if (!h->is_number()) throw std::runtime_error(path + ".height_m: expected a number");
      const double height = h->get<double>();
      if (!std::isfinite(height) || height <= 0.0)
        throw std::runtime_error(path + ".height_m: must be a finite number > 0, found " +
                                 fmt(height));
      item.height_m = height;
    }
    for (const char* key : {"name", "label"}) {
      const auto n = p.find(key);
      if (n == p.end() || !item.label.empty()) continue;
      if (n->is_string()) item.label = n->get<std::string>();
      if (n->is_object())  // IMDF LABELS: {"en": "Lobby"}
        for (const auto& [language, text] : n->items())
          if (text.is_string() && item.label.empty()) item.label = text.get<std::string>();
    }
    if (const auto l = p.find("layer"); l != p.end() && l->is_string())
      item.layer = l->get<std::string>();
  }

  Point2 position(const json& j, const std::string& path) const {
    if (!j.is_array() || j.size() < 2)
      throw std::runtime_error(path + ": a position must be an array of at least 2 numbers");
    for (std::size_t k = 0; k < j.size(); ++k) {
      if (!j[k].is_number())
        throw std::runtime_error(path + "[" + std::to_string(k) + "]: expected a number");
      if (!std::isfinite(j[k].get<double>()))
        throw std::runtime_error(path + "[" + std::to_string(k) + "]: non-finite number");
    }
    const Point2 p(j[0].get<double>(), j[1].get<double>());
    if (frame_ == geojson::Frame::lonlat && (std::abs(p.x()) > 180.0 || std::abs(p.y()) > 90.0))
      throw std::runtime_error(path + ": lon/lat (" + fmt(p.x()) + ", " + fmt(p.y()) +
                               ") out of range [-180, 180] x [-90, 90]; if these are metres, "
                               "set coordinates: metric");
    return p;
  }

  static const json& array_member(const json& j, const char* key, const std::string& path) {
    const auto c = j.find(key);
    if (c == j.end() || !c->is_array())
      throw std::runtime_error(path + ": missing \"" + key + "\" array");
    return *c;
  }

  std::vector<Point2> line_string(const json& j, const std::string& path) const {
    if (!j.is_array()) throw std::runtime_error(path + ": expected an array of positions");
    if (j.size() < 2)
      throw std::runtime_error(path + ": a LineString needs at least 2 positions, found " +
                               std::to_string(j.size()));
    std::vector<Point2> pts;
    for (std::size_t i = 0; i < j.size(); ++i) {
      const Point2 p = position(j[i], path + "[" + std::to_string(i) + "]");
      if (pts.empty() || p != pts.back()) pts.push_back(p);
    }
    return pts;
  }

  RawRing ring(const json& j, const std::string& path) const {
    if (!j.is_array()) throw std::runtime_error(path + ": expected an array of positions");
    if (j.size() < 4)
      throw std::runtime_error(path + ": a linear ring needs at least 4 positions, found " +
                               std::to_string(j.size()));
    std::vector<Point2> pts;
    for (std::size_t i = 0; i < j.size(); ++i)
      pts.push_back(position(j[i], path + "[" + std::to_string(i) + "]"));
    if (pts.front() != pts.back())
      throw std::runtime_error(path + ": ring is not closed (first position (" +
                               fmt(pts.front().x()) + ", " + fmt(pts.front().y()) +
                               ") differs from the last (" + fmt(pts.back().x()) + ", " +
                               fmt(pts.back().y()) + "))");
    pts.pop_back();
    RawRing out;
    for (const Point2& p : pts)
      if (out.empty() || p != out.back()) out.push_back(p);
    while (out.size() > 1 && out.front() == out.back()) out.pop_back();
    if (out.size() < 3 || geometry::signed_area(geometry::Ring{out}) == 0.0)
      throw std::runtime_error(path + ": degenerate ring (zero area)");
    return out;
  }

  RawPolygon polygon(const json& j, const std::string& path) const {
    if (!j.is_array() || j.empty())
      throw std::runtime_error(path + ": a Polygon needs an array of at least one ring");
    RawPolygon poly;
    for (std::size_t i = 0; i < j.size(); ++i)
      poly.rings.push_back(ring(j[i], path + "[" + std::to_string(i) + "]"));
    return poly;
  }

  void geometry(const json& g, const std::string& path, RawItem& item) {
    const std::string type = type_of(g, path);
    const std::string cpath = path + ".coordinates";
    if (type == "GeometryCollection") {
      const json& members = array_member(g, "geometries", path);
      for (std::size_t i = 0; i < members.size(); ++i)
        geometry(members[i], path + ".geometries[" + std::to_string(i) + "]", item);
      return;
    }
    const json& c = array_member(g, "coordinates", path);
    if (type == "Point") {
      item.points.push_back(position(c, cpath));
    } else if (type == "MultiPoint") {
      for (std::size_t i = 0; i < c.size(); ++i)
        item.points.push_back(position(c[i], cpath + "[" + std::to_string(i) + "]"));
    } else if (type == "LineString") {
      item.lines.push_back(line_string(c, cpath));
    } else if (type == "MultiLineString") {
      for (std::size_t i = 0; i < c.size(); ++i)
        item.lines.push_back(line_string(c[i], cpath + "[" + std::to_string(i) + "]"));
    } else if (type == "Polygon") {
      item.polygons.push_back(polygon(c, cpath));
    } else if (type == "MultiPolygon") {
      for (std::size_t i = 0; i < c.size(); ++i)
        item.polygons.push_back(polygon(c[i], cpath + "[" + std::to_string(i) + "]"));
    } else {
      throw std::runtime_error(path + ": unknown geometry type \"" + type + "\"");
    }
  }

  const GeoJsonConfig& config_;
  geojson::Frame frame_;
  std::vector<RawItem> items_;
};

// Longitude/latitude bounding-box centre, longitudes unwrapped around the first one
// so data straddling the antimeridian gets a sensible centre.
Point2 lonlat_centre(const std::vector<RawItem>& items) {
  std::optional<double> ref;
  Eigen::AlignedBox2d box;
  const auto add = [&](const Point2& p) {
    if (!ref) ref = p.x();
    box.extend(Point2(*ref + std::remainder(p.x() - *ref, 360.0), p.y()));
  };
  for (const RawItem& item : items) {
    for (const RawPolygon& poly : item.polygons)
      for (const RawRing& r : poly.rings)
        for (const Point2& p : r) add(p);
    for (const auto& l : item.lines)
      for (const Point2& p : l) add(p);
    for (const Point2& p : item.points) add(p);
  }
  if (box.isEmpty()) return {0.0, 0.0};
  const Point2 c = box.center();
  return {std::remainder(c.x(), 360.0), c.y()};
}

}  // namespace

VectorInput parse_geojson(std::string_view text, const std::string& source,
                          const GeoJsonConfig& config) {
  json root;
  try {
    root = json::parse(text.begin(), text.end());
  } catch (const json::exception& e) {  // parse_error, or out_of_range for 1e999
    throw geometry::InputError(source, std::string("malformed JSON: ") + e.what());
  }
  try {
    if (!(config.metric_scale > 0.0) || !std::isfinite(config.metric_scale))
      throw std::runtime_error("config: metric_scale must be a finite number > 0");
    if (!(config.door_width_m > 0.0) || !(config.opening_line_depth_m > 0.0))
      throw std::runtime_error("config: door_width_m and opening_line_depth_m must be > 0");
    if (!root.is_object()) throw std::runtime_error("expected a GeoJSON object at the top level");
    geojson::CrsInfo crs = geojson::interpret_crs(root);
    if (config.coordinates == GeoJsonCoordinates::lonlat) crs.frame = geojson::Frame::lonlat;
    if (config.coordinates == GeoJsonCoordinates::metric) crs.frame = geojson::Frame::metric;
    const std::string crs_text = crs.name.empty() ? "no crs member" : "crs " + crs.name;

    Reader reader(config, crs.frame);
    reader.root(root);
    std::vector<RawItem>& items = reader.items();
    std::vector<indoor::LevelTag> levels;
    for (const RawItem& item : items) levels.push_back(item.level);
    const std::vector<bool> on_level = indoor::select_level(levels, config.level);
    std::size_t kept = 0;
    for (std::size_t i = 0; i < items.size(); ++i)
      if (on_level[i]) {
        if (kept != i) items[kept] = std::move(items[i]);
        ++kept;
      }
    items.resize(kept);

    VectorInput out;
    std::string note;
    if (crs.frame == geojson::Frame::metric) {
      const double s = config.metric_scale;
      note = "GeoJSON coordinates used as metric (" + crs_text + "), " + fmt(s) + " m per unit";
      out = geojson::assemble(
          items, [s](Point2 p) -> Point2 { return s * p; }, config);
    } else {
      const bool mercator = crs.frame == geojson::Frame::web_mercator;
      const auto lonlat = [mercator](Point2 p) -> Point2 {
        return mercator ? web_mercator_to_lonlat(p.x(), p.y()) : p;
      };
      if (mercator)
        for (RawItem& item : items) {  // unproject once so the centre is in lon/lat
          for (RawPolygon& poly : item.polygons)
            for (RawRing& r : poly.rings)
              for (Point2& p : r) p = lonlat(p);
          for (auto& l : item.lines)
            for (Point2& p : l) p = lonlat(p);
          for (Point2& p : item.points) p = lonlat(p);
        }
      const Point2 origin =
          config.origin_lonlat_deg ? *config.origin_lonlat_deg : lonlat_centre(items);
      if (!(std::abs(origin.x()) <= 180.0 && std::abs(origin.y()) < 90.0))
        throw std::runtime_error("config: projection origin (" + fmt(origin.x()) + ", " +
                                 fmt(origin.y()) + ") is not a valid lon/lat");
      const LocalTangentPlane plane = LocalTangentPlane::at(origin.x(), origin.y());
      note = std::string(mercator ? "GeoJSON Web Mercator (" : "GeoJSON lon/lat (") + crs_text +
             ") projected to a local tangent plane at lon " + fmt(origin.x()) + ", lat " +
             fmt(origin.y()) + " deg (WGS84 radii: meridian " + fmt(plane.meridian_radius_m) +
             " m, parallel " + fmt(plane.parallel_radius_m) + " m)";
      out = geojson::assemble(
          items, [&plane](Point2 p) { return plane.project(p.x(), p.y()); }, config);
      // A building-sized plan should be small; far-flung data suggests metres read as degrees.
      Eigen::AlignedBox2d box;
      for (const Polyline& w : out.walls)
        for (const Point2& p : w.points) box.extend(p);
      for (const geometry::Ring& r : out.free_areas)
        for (const Point2& p : r.points) box.extend(p);
      for (const auto& poly : out.free_polygons)
        for (const Point2& p : poly.outer.points) box.extend(p);
      if (!box.isEmpty() && box.diagonal().maxCoeff() > config.max_plausible_extent_m)
        out.warnings.push_back("the data spans " + fmt(box.diagonal().maxCoeff() / 1000.0) +
                               " km; projection errors grow as extent * tan(lat) / R; if the "
                               "coordinates are metres, set coordinates: metric");
    }
    out.units_note = note;
    out.warnings.insert(out.warnings.begin(), geojson::roles_note(items));
    if (out.free_areas.empty() && out.free_polygons.empty() && out.walls.empty())
      throw std::runtime_error(
          "nothing usable: no Polygon free area and no LineString wall (found " +
          std::to_string(out.obstacles.size() + out.solids.size()) + " obstacles" +
          (out.start ? ", a start" : "") + "; " + geojson::roles_note(items) + ")");
    return out;
  } catch (const json::exception& e) {
    throw geometry::InputError(source, std::string("unexpected JSON content: ") + e.what());
  } catch (const std::runtime_error& e) {
    throw geometry::InputError(source, e.what());
  }
}

VectorInput read_geojson(const std::string& path, const GeoJsonConfig& config) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw geometry::InputError(path, "cannot open the file for reading");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw geometry::InputError(path, "read error");
  return parse_geojson(buffer.str(), path, config);
}

}  // namespace fpx::floorplan
