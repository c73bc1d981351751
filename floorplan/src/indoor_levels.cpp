#include "indoor_levels.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <set>
#include <stdexcept>

namespace fpx::floorplan::indoor {
namespace {

using nlohmann::json;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

std::optional<long long> integer(const std::string& s) {
  long long v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

// "0;1", "-2--1", "0-3": OSM level lists; integer ranges expanded (at most 200 levels).
void add_osm_levels(const std::string& text, std::vector<std::string>& out) {
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(';', start), text.size());
    const std::string part = trim(text.substr(start, end - start));
    start = end + 1;
    if (part.empty()) continue;
    const std::size_t dash = part.find('-', 1);  // a leading '-' is a sign
    const auto lo = dash == std::string::npos ? std::nullopt : integer(part.substr(0, dash));
    const auto hi = dash == std::string::npos ? std::nullopt : integer(part.substr(dash + 1));
    if (lo && hi && *lo <= *hi && *hi - *lo < 200)
      for (long long l = *lo; l <= *hi; ++l) out.push_back(std::to_string(l));
    else
      out.push_back(part);
  }
}

std::string text(const json& j) {
  if (j.is_string()) return j.get<std::string>();
  if (j.is_number() || j.is_boolean()) return j.dump();
  return "";
}

// IMDF names are LABELS objects ({"en": "Ground Floor"}); plain strings are accepted too.
void add_names(const json& j, std::vector<std::string>& out) {
  if (j.is_string()) out.push_back(j.get<std::string>());
  if (j.is_object())
    for (const auto& [language, value] : j.items())
      if (value.is_string()) out.push_back(value.get<std::string>());
}

struct Level {
  std::string key;          // what features are matched by
  std::string description;  // for the list
  std::vector<std::string> aliases;
};

std::vector<Level> imdf_levels(const std::vector<LevelTag>& tags) {
  std::vector<Level> levels;
  for (const LevelTag& t : tags) {
    if (t.level_id.empty()) continue;
    Level l{t.level_id, "", t.names};
    if (t.ordinal) l.aliases.push_back(std::to_string(*t.ordinal));
    l.aliases.push_back(t.level_id);
    l.description = t.ordinal ? "ordinal " + std::to_string(*t.ordinal) : "id " + t.level_id;
    if (!t.names.empty()) l.description += " '" + t.names.front() + "'";
    levels.push_back(std::move(l));
  }
  return levels;
}

std::vector<Level> osm_levels(const std::vector<LevelTag>& tags) {
  std::set<std::string> values;
  for (const LevelTag& t : tags) values.insert(t.osm_levels.begin(), t.osm_levels.end());
  std::vector<std::string> sorted(values.begin(), values.end());
  std::stable_sort(sorted.begin(), sorted.end(), [](const std::string& a, const std::string& b) {
    const auto ia = integer(a), ib = integer(b);
    if (ia && ib) return *ia < *ib;
    return ia.has_value() && !ib.has_value();
  });
  std::vector<Level> levels;
  for (const std::string& v : sorted) levels.push_back({v, "level " + v, {v}});
  return levels;
}

std::string listing(const std::vector<Level>& levels) {
  std::string s;
  for (const Level& l : levels) s += (s.empty() ? "" : ", ") + l.description;
  return s;
}

}  // namespace

LevelTag level_tag(const json& properties, const json& id, const std::string& feature_type) {
  LevelTag tag;
  if (!properties.is_object()) return tag;
  if (lower(feature_type) == "level") {
    tag.level_id = text(id);
    if (tag.level_id.empty()) tag.level_id = "(level without id)";
    if (const auto o = properties.find("ordinal"); o != properties.end() && o->is_number_integer())
      tag.ordinal = o->get<long long>();
    for (const char* key : {"name", "short_name"})
      if (const auto n = properties.find(key); n != properties.end()) add_names(*n, tag.names);
    return tag;
  }
  if (const auto l = properties.find("level_id"); l != properties.end()) tag.member_of = text(*l);
  if (!feature_type.empty()) return tag;  // IMDF features carry no OSM tags
  for (const char* key : {"level", "repeat_on"})
    if (const auto l = properties.find(key); l != properties.end())
      add_osm_levels(text(*l), tag.osm_levels);
  return tag;
}

std::vector<bool> select_level(const std::vector<LevelTag>& tags,
                               const std::optional<std::string>& wanted) {
  std::vector<Level> levels = imdf_levels(tags);
  const bool imdf = !levels.empty();
  if (!imdf) levels = osm_levels(tags);
  std::vector<bool> keep(tags.size(), true);
  if (levels.empty()) {
    if (wanted) throw std::runtime_error("--level " + *wanted + ": the file has no levels");
    return keep;
  }
  if (!wanted && levels.size() == 1) return keep;
  if (!wanted)
    throw std::runtime_error(std::to_string(levels.size()) +
                             " levels; choose one with --level NAME|ORDINAL: " + listing(levels));
  const auto match = std::find_if(levels.begin(), levels.end(), [&](const Level& l) {
    return std::any_of(l.aliases.begin(), l.aliases.end(),
                       [&](const std::string& a) { return lower(a) == lower(*wanted); });
  });
  if (match == levels.end())
    throw std::runtime_error("--level " + *wanted + ": no such level (levels: " + listing(levels) +
                             ")");
  for (std::size_t i = 0; i < tags.size(); ++i) {
    const LevelTag& t = tags[i];
    if (imdf) {
      if (!t.level_id.empty())
        keep[i] = t.level_id == match->key;
      else if (!t.member_of.empty())
        keep[i] = t.member_of == match->key;
    } else if (!t.osm_levels.empty()) {
      keep[i] =
          std::find(t.osm_levels.begin(), t.osm_levels.end(), match->key) != t.osm_levels.end();
    }
  }
  return keep;
}

}  // namespace fpx::floorplan::indoor
