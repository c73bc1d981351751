#include "fpx/floorplan/houseexpo_reader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "fpx/geometry/input_error.hpp"

namespace fpx::floorplan {
namespace {

using geometry::Point2;
using nlohmann::json;

double number(const json& j, const std::string& path) {
  if (!j.is_number()) throw std::runtime_error(path + ": expected a number, found " + j.dump());
  const double x = j.get<double>();
  if (!std::isfinite(x)) throw std::runtime_error(path + ": non-finite number");
  return x;
}

Point2 point(const json& j, const std::string& path) {
  if (!j.is_array() || j.size() != 2)
    throw std::runtime_error(path + ": expected [x, y], found " + j.dump().substr(0, 60));
  return {number(j[0], path + "[0]"), number(j[1], path + "[1]")};
}

geometry::Ring verts(const json& root) {
  const auto v = root.find("verts");
  if (v == root.end()) throw std::runtime_error("missing \"verts\"");
  if (!v->is_array()) throw std::runtime_error("\"verts\": expected an array of [x, y]");
  geometry::Ring ring;
  for (std::size_t i = 0; i < v->size(); ++i) {
    const Point2 p = point((*v)[i], "verts[" + std::to_string(i) + "]");
    if (ring.points.empty() || p != ring.points.back()) ring.points.push_back(p);
  }
  while (ring.points.size() > 1 && ring.points.front() == ring.points.back())
    ring.points.pop_back();  // an explicitly closed polygon
  if (ring.points.size() < 3)
    throw std::runtime_error("\"verts\": a polygon needs at least 3 distinct vertices, found " +
                             std::to_string(ring.points.size()));
  const double a = geometry::signed_area(ring);
  if (a == 0.0) throw std::runtime_error("\"verts\": polygon has zero area");
  if (a < 0.0) std::reverse(ring.points.begin(), ring.points.end());  // dataset is clockwise
  return ring;
}

std::vector<LabelledBox> rooms(const json& root) {
  std::vector<LabelledBox> out;
  const auto rc = root.find("room_category");
  if (rc == root.end() || rc->is_null()) return out;
  if (!rc->is_object())
    throw std::runtime_error(
        "\"room_category\": expected an object {label: [[xmin, ymin, xmax, "
        "ymax], ...]}");
  for (const auto& [label, boxes] : rc->items()) {
    const std::string path = "room_category." + label;
    if (!boxes.is_array()) throw std::runtime_error(path + ": expected an array of boxes");
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      const std::string bpath = path + "[" + std::to_string(i) + "]";
      const json& b = boxes[i];
      if (!b.is_array() || b.size() != 4)
        throw std::runtime_error(bpath + ": expected [xmin, ymin, xmax, ymax]");
      LabelledBox box{label,
                      {number(b[0], bpath + "[0]"), number(b[1], bpath + "[1]")},
                      {number(b[2], bpath + "[2]"), number(b[3], bpath + "[3]")},
                      {}};
      if (box.min.x() > box.max.x() || box.min.y() > box.max.y())
        throw std::runtime_error(bpath + ": min exceeds max");
      out.push_back(std::move(box));
    }
  }
  return out;
}

void check_bbox(const json& root) {
  const auto bb = root.find("bbox");
  if (bb == root.end() || bb->is_null()) return;
  if (!bb->is_object() || !bb->contains("min") || !bb->contains("max"))
    throw std::runtime_error("\"bbox\": expected {\"min\": [x, y], \"max\": [x, y]}");
  point((*bb)["min"], "bbox.min");
  point((*bb)["max"], "bbox.max");
}

}  // namespace

VectorInput parse_houseexpo(std::string_view text, const std::string& source) {
  json root;
  try {
    root = json::parse(text.begin(), text.end());
  } catch (const json::exception& e) {  // parse_error, or out_of_range for 1e999
    throw geometry::InputError(source, std::string("malformed JSON: ") + e.what());
  }
  try {
    if (!root.is_object()) throw std::runtime_error("expected a JSON object with \"verts\"");
    VectorInput out;
    out.free_areas.push_back(verts(root));
    out.rooms = rooms(root);
    check_bbox(root);
    out.units_note = "HouseExpo: metres";
    if (const auto id = root.find("id"); id != root.end() && id->is_string())
      out.units_note += ", id " + id->get<std::string>();
    if (const auto n = root.find("room_num"); n != root.end() && !n->is_null()) {
      if (!n->is_number_integer()) throw std::runtime_error("\"room_num\": expected an integer");
      out.units_note += ", room_num " + std::to_string(n->get<long>());
    }
    return out;
  } catch (const json::exception& e) {
    throw geometry::InputError(source, std::string("unexpected JSON content: ") + e.what());
  } catch (const std::runtime_error& e) {
    throw geometry::InputError(source, e.what());
  }
}

VectorInput read_houseexpo(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw geometry::InputError(path, "cannot open the file for reading");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw geometry::InputError(path, "read error");
  return parse_houseexpo(buffer.str(), path);
}

}  // namespace fpx::floorplan
