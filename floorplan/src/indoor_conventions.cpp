#include "indoor_conventions.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>
#include <string_view>

namespace fpx::floorplan::indoor {
namespace {

using nlohmann::json;

struct Entry {
  std::string_view value;
  FeatureRole role;
  bool envelope = false;
};

constexpr FeatureRole kFree = FeatureRole::kFree;
constexpr FeatureRole kObstacle = FeatureRole::kObstacle;
constexpr FeatureRole kOpening = FeatureRole::kOpening;
constexpr FeatureRole kIgnore = FeatureRole::kIgnore;

// WRLD Indoor Map Format v1.0.0, "Feature Types" (all Polygons), plus column.
constexpr Entry kWrld[] = {
    {"building_outline", kFree, true},
    {"room", kFree},
    {"hallway", kFree},
    {"bathroom", kFree},
    {"unit", kFree},
    {"garden", kFree},
    {"wall", kObstacle},
    {"window", kObstacle},
    {"column", kObstacle},
    {"inaccessible_space", kObstacle},
    {"elevator", kObstacle},
    {"stairs", kObstacle},
    {"escalator", kObstacle},
    {"floor_opening", kObstacle},
    {"door", kOpening},
    {"no_geometry", kIgnore},
    {"placeholder", kIgnore},
    {"highlight", kIgnore},
    {"pathway", kIgnore},
    {"entrance", kIgnore},
};

// IMDF feature types (Apple Indoor Mapping Data Format 1.0).
constexpr Entry kImdfFeatures[] = {
    {"level", kFree, true},    {"unit", kFree},       {"opening", kOpening},
    {"fixture", kObstacle},    {"kiosk", kObstacle},  {"venue", kIgnore},
    {"footprint", kIgnore},    {"building", kIgnore}, {"section", kIgnore},
    {"geofence", kIgnore},     {"amenity", kIgnore},  {"anchor", kIgnore},
    {"occupant", kIgnore},     {"address", kIgnore},  {"detail", kIgnore},
    {"relationship", kIgnore},
};

// IMDF unit categories that are structure or shafts, not space; every other unit
// category (room, walkway, office, restroom, nonpublic, ...) is free.
constexpr std::string_view kImdfSolidUnits[] = {
    "brick",    "column",    "concrete", "drywall", "glass",       "wood",          "structure",
    "elevator", "escalator", "stairs",   "steps",   "opentobelow", "movingwalkway",
};

// OSM Simple Indoor Tagging, indoor=*.
constexpr Entry kOsmIndoor[] = {
    {"level", kFree, true}, {"room", kFree},       {"corridor", kFree}, {"area", kFree},
    {"wall", kObstacle},    {"column", kObstacle}, {"door", kOpening},
};

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

// A property's value as text (strings as they are, numbers and booleans printed).
std::optional<std::string> text_of(const json& properties, const std::string& key) {
  if (!properties.is_object()) return std::nullopt;
  const auto it = properties.find(key);
  if (it == properties.end() || it->is_null()) return std::nullopt;
  if (it->is_string()) return it->get<std::string>();
  if (it->is_number() || it->is_boolean()) return it->dump();
  return std::nullopt;
}

template <std::size_t N>
const Entry* find(const Entry (&table)[N], const std::string& value) {
  const std::string v = lower(value);
  for (const Entry& e : table)
    if (e.value == v) return &e;
  return nullptr;
}

Classification make(FeatureRole role, bool envelope, std::string because) {
  return Classification{role, envelope, false, std::move(because)};
}

std::optional<Classification> by_rules(const json& properties, const std::string& feature_type,
                                       const std::vector<RoleRule>& rules) {
  for (const RoleRule& rule : rules) {
    std::optional<std::string> value = text_of(properties, rule.key);
    if (!value && rule.key == "feature_type" && !feature_type.empty()) value = feature_type;
    if (value && (rule.value == "*" || lower(*value) == lower(rule.value)))
      return make(rule.role, false, rule.key + "=" + *value + " (--role)");
  }
  return std::nullopt;
}

std::optional<Classification> by_fpx_role(const json& properties) {
  if (!properties.is_object()) return std::nullopt;
  const auto it = properties.find("fpx:role");
  if (it == properties.end()) return std::nullopt;
  if (!it->is_string()) throw std::runtime_error("fpx:role: expected a string");
  const std::string name = it->get<std::string>();
  const auto role = parse_feature_role(name);
  if (!role)
    throw std::runtime_error("fpx:role: unknown role '" + name +
                             "' (expected free, wall, obstacle, opening, start or ignore)");
  return make(*role, false, "fpx:role=" + name);
}

std::optional<Classification> by_imdf(const json& properties, const std::string& feature_type) {
  if (feature_type.empty()) return std::nullopt;
  const Entry* e = find(kImdfFeatures, feature_type);
  if (!e) return make(kIgnore, false, "feature_type=" + feature_type + " (IMDF, unknown)");
  if (lower(feature_type) != "unit")
    return make(e->role, e->envelope, "feature_type=" + feature_type + " (IMDF)");
  const std::string category = text_of(properties, "category").value_or("unspecified");
  const bool solid = std::find(std::begin(kImdfSolidUnits), std::end(kImdfSolidUnits),
                               lower(category)) != std::end(kImdfSolidUnits);
  return make(solid ? kObstacle : kFree, false, "unit category=" + category + " (IMDF)");
}

std::optional<Classification> by_wrld(const json& properties, bool polygonal) {
  const auto type = text_of(properties, "type");
  if (!type) return std::nullopt;
  const Entry* e = find(kWrld, *type);
  if (!e) return std::nullopt;
  // WRLD's LineString features are routing paths (pathway, stairs, elevator, ...).
  if (!polygonal) return make(kIgnore, false, "type=" + *type + " path (WRLD)");
  return make(e->role, e->envelope, "type=" + *type + " (WRLD)");
}

std::optional<Classification> by_osm(const json& properties) {
  if (const auto door = text_of(properties, "door"); door && lower(*door) != "no")
    return make(kOpening, false, "door=" + *door + " (OSM)");
  const auto indoor = text_of(properties, "indoor");
  if (!indoor) return std::nullopt;
  const Entry* e = find(kOsmIndoor, *indoor);
  if (!e) return make(kIgnore, false, "indoor=" + *indoor + " (OSM, unknown)");
  return make(e->role, e->envelope, "indoor=" + *indoor + " (OSM)");
}

}  // namespace

Classification classify(const json& properties, const std::string& feature_type, bool polygonal,
                        const std::vector<RoleRule>& rules) {
  if (auto c = by_rules(properties, feature_type, rules)) return *c;
  if (auto c = by_fpx_role(properties)) return *c;
  if (auto c = by_imdf(properties, feature_type)) return *c;
  if (auto c = by_wrld(properties, polygonal)) return *c;
  if (auto c = by_osm(properties)) return *c;
  Classification plain = make(polygonal ? kFree : FeatureRole::kWall, false,
                              polygonal ? "plain polygon" : "plain line");
  plain.plain = true;
  return plain;
}

}  // namespace fpx::floorplan::indoor
