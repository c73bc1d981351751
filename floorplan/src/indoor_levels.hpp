#pragma once
// Levels (floors) of a multi-level indoor map, and which features are on the
// one the user picked.
//   IMDF  "level" features (Feature id, properties.ordinal, name, short_name);
//         every other feature names its level in properties.level_id.
//   OSM   properties.level / repeat_on: "0", "1;2", "-1", "0-2" (integer ranges).
// A file with one level (WRLD: one level per file) needs no choice.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace fpx::floorplan::indoor {

/// What one feature says about levels.
struct LevelTag {
  std::string level_id;                 ///< IMDF level feature: its own id
  std::optional<long long> ordinal;     ///< IMDF level feature: properties.ordinal
  std::vector<std::string> names;       ///< IMDF level feature: name / short_name texts
  std::string member_of;                ///< IMDF: properties.level_id
  std::vector<std::string> osm_levels;  ///< OSM: level and repeat_on values, ranges expanded
};

/// Reads the level tag of a feature (`id` is the Feature's "id" member, may be null).
LevelTag level_tag(const nlohmann::json& properties, const nlohmann::json& id,
                   const std::string& feature_type);

/// Which features are on the chosen level. Throws std::runtime_error listing the
/// levels when the file has several and `wanted` is empty, or when `wanted` matches
/// none of them (or the file has no levels).
std::vector<bool> select_level(const std::vector<LevelTag>& tags,
                               const std::optional<std::string>& wanted);

}  // namespace fpx::floorplan::indoor
