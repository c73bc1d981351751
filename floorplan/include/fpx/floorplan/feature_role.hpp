#pragma once
// What a feature of an indoor map is for the plan, and user rules that
// assign it (`--role KEY=VALUE:ROLE`).

#include <optional>
#include <string>
#include <string_view>

namespace fpx::floorplan {

enum class FeatureRole {
  kFree,      ///< walkable/flyable space (rooms, corridors, the floor outline)
  kWall,      ///< wall curves: lines, or a polygon's rings as closed lines
  kObstacle,  ///< a solid area cut from the free space (walls drawn as areas, columns, shafts)
  kOpening,   ///< a door: cuts walls and solids back open inside the free space
  kStart,     ///< a Point giving the start
  kIgnore,    ///< not part of the plan (labels, paths, outdoor features)
};

/// "free", "wall", "obstacle", "opening", "start", "ignore"; nullopt otherwise.
std::optional<FeatureRole> parse_feature_role(std::string_view name);
const char* to_string(FeatureRole role);

/// Features whose property `key` equals `value` (case-insensitive; "*" = any value)
/// get `role`. The key "feature_type" also matches IMDF's Feature member of that name.
struct RoleRule {
  std::string key;
  std::string value;
  FeatureRole role = FeatureRole::kIgnore;
};

/// Parses "KEY=VALUE:ROLE" (e.g. "type=glass_wall:obstacle"); throws
/// std::invalid_argument with a message naming what is wrong.
RoleRule parse_role_rule(std::string_view text);

}  // namespace fpx::floorplan
