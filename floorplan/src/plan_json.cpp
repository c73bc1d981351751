#include "fpx/floorplan/plan_json.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "fpx/geometry/atomic_write.hpp"
#include "fpx/geometry/input_error.hpp"
#include "fpx/geometry/validate.hpp"

namespace fpx::floorplan {

using geometry::InputError;
using nlohmann::json;

namespace {

json point_json(const geometry::Point2& p) { return json::array({p.x(), p.y()}); }

json ring_json(const geometry::Ring& ring) {
  json out = json::array();
  for (const auto& p : ring.points) out.push_back(point_json(p));
  return out;
}

json polygon_json(const geometry::PolygonWithHoles& polygon) {
  json holes = json::array();
  for (const auto& h : polygon.holes) holes.push_back(ring_json(h));
  return {{"outer", ring_json(polygon.outer)}, {"holes", holes}};
}

struct Reader {
  const std::string& file;

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw InputError(file, where + ": " + what);
  }
  const json& field(const json& object, const char* key, const std::string& where) const {
    if (!object.is_object()) fail(where, "expected an object");
    auto it = object.find(key);
    if (it == object.end()) fail(where, std::string("missing '") + key + "'");
    return *it;
  }
  double number(const json& value, const std::string& where) const {
    if (!value.is_number()) fail(where, "expected a number");
    const double v = value.get<double>();
    if (!std::isfinite(v)) fail(where, "not finite");
    return v;
  }
  geometry::Point2 point(const json& value, const std::string& where) const {
    if (!value.is_array() || value.size() != 2) fail(where, "expected [x, y]");
    return {number(value[0], where), number(value[1], where)};
  }
  geometry::Ring ring(const json& value, const std::string& where) const {
    if (!value.is_array()) fail(where, "expected an array of [x, y]");
    geometry::Ring r;
    for (std::size_t i = 0; i < value.size(); ++i) r.points.push_back(point(value[i], where));
    if (r.points.size() < 3) fail(where, "a ring needs at least 3 vertices");
    return r;
  }
  geometry::PolygonWithHoles polygon(const json& value, const std::string& where) const {
    geometry::PolygonWithHoles p;
    p.outer = ring(field(value, "outer", where), where + ".outer");
    const json& holes = field(value, "holes", where);
    if (!holes.is_array()) fail(where + ".holes", "expected an array");
    for (std::size_t i = 0; i < holes.size(); ++i)
      p.holes.push_back(ring(holes[i], where + ".holes[" + std::to_string(i) + "]"));
    if (auto problem = geometry::find_polygon_problem(p)) fail(where, *problem);
    return p;
  }
  std::string string(const json& value, const std::string& where) const {
    if (!value.is_string()) fail(where, "expected a string");
    return value.get<std::string>();
  }
};

}  // namespace

std::string plan_to_json(const Plan& plan, int indent) {
  json doc;
  doc["format"] = "fpx-plan";
  doc["version"] = Plan::kFormatVersion;
  doc["units"] = "m";
  doc["source"] = {{"format", plan.source.format},
                   {"path", plan.source.path},
                   {"resolution_m", plan.source.resolution_m},
                   {"notes", plan.source.notes}};
  doc["start"] = plan.start ? point_json(*plan.start) : json(nullptr);
  doc["free"] = polygon_json(plan.free);
  doc["other_regions"] = json::array();
  for (const auto& r : plan.other_regions) doc["other_regions"].push_back(polygon_json(r));
  doc["obstacles"] = json::array();
  for (const auto& o : plan.obstacles)
    doc["obstacles"].push_back(
        {{"footprint", ring_json(o.footprint)}, {"height_m", o.height_m}, {"label", o.label}});
  doc["rooms"] = json::array();
  for (const auto& r : plan.rooms) {
    json room = {{"label", r.label}, {"min", point_json(r.min)}, {"max", point_json(r.max)}};
    if (!r.outline.points.empty()) room["outline"] = ring_json(r.outline);
    doc["rooms"].push_back(std::move(room));
  }
  return doc.dump(indent) + "\n";
}

namespace {

Plan plan_from_document(const json& doc, const std::string& file) {
  const Reader in{file};
  if (!doc.is_object() || doc.value("format", "") != "fpx-plan")
    throw InputError(file, "not an fpx plan (expected \"format\": \"fpx-plan\")");
  const json& version = in.field(doc, "version", "plan");
  if (!version.is_number_integer() || version.get<int>() != Plan::kFormatVersion)
    throw InputError(file, "unsupported plan version (this fpx reads version " +
                               std::to_string(Plan::kFormatVersion) + ")");
  Plan plan;
  if (auto it = doc.find("source"); it != doc.end() && it->is_object()) {
    plan.source.format = it->value("format", "");
    plan.source.path = it->value("path", "");
    plan.source.resolution_m = it->value("resolution_m", 0.0);
    if (auto notes = it->find("notes"); notes != it->end() && notes->is_array())
      for (const auto& n : *notes) plan.source.notes.push_back(in.string(n, "source.notes"));
  }
  if (auto it = doc.find("start"); it != doc.end() && !it->is_null())
    plan.start = in.point(*it, "start");
  plan.free = in.polygon(in.field(doc, "free", "plan"), "free");
  if (auto it = doc.find("other_regions"); it != doc.end()) {
    if (!it->is_array()) in.fail("other_regions", "expected an array");
    for (std::size_t i = 0; i < it->size(); ++i)
      plan.other_regions.push_back(
          in.polygon((*it)[i], "other_regions[" + std::to_string(i) + "]"));
  }
  if (auto it = doc.find("obstacles"); it != doc.end()) {
    if (!it->is_array()) in.fail("obstacles", "expected an array");
    for (std::size_t i = 0; i < it->size(); ++i) {
      const std::string where = "obstacles[" + std::to_string(i) + "]";
      ObstacleFootprint o;
      o.footprint = in.ring(in.field((*it)[i], "footprint", where), where + ".footprint");
      if (!geometry::is_simple(o.footprint)) in.fail(where, "footprint is self-intersecting");
      o.height_m = in.number(in.field((*it)[i], "height_m", where), where + ".height_m");
      if (o.height_m <= 0.0) in.fail(where, "height_m must be positive");
      if (auto label = (*it)[i].find("label"); label != (*it)[i].end())
        o.label = in.string(*label, where);
      plan.obstacles.push_back(std::move(o));
    }
  }
  if (auto it = doc.find("rooms"); it != doc.end() && it->is_array()) {
    for (std::size_t i = 0; i < it->size(); ++i) {
      const std::string where = "rooms[" + std::to_string(i) + "]";
      LabelledBox box;
      box.label = in.string(in.field((*it)[i], "label", where), where);
      box.min = in.point(in.field((*it)[i], "min", where), where);
      box.max = in.point(in.field((*it)[i], "max", where), where);
      if (auto outline = (*it)[i].find("outline"); outline != (*it)[i].end())
        box.outline = in.ring(*outline, where + ".outline");
      plan.rooms.push_back(box);
    }
  }
  return plan;
}

}  // namespace

Plan plan_from_json(const std::string& text, const std::string& file) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {  // parse_error, or out_of_range for 1e999
    throw InputError(file, std::string("malformed JSON: ") + e.what());
  }
  try {
    return plan_from_document(doc, file);
  } catch (const json::exception& e) {  // type_error: a member of the wrong type
    throw InputError(file, std::string("unexpected JSON content: ") + e.what());
  }
}

Plan read_plan_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return plan_from_json(buffer.str(), path);
}

void write_plan_file(const Plan& plan, const std::string& path) {
  geometry::write_file_atomically(path, plan_to_json(plan));
}

}  // namespace fpx::floorplan
