#include "fpx/floorplan/feature_role.hpp"

#include <array>
#include <stdexcept>
#include <utility>

namespace fpx::floorplan {
namespace {

constexpr std::array<std::pair<FeatureRole, const char*>, 6> kNames{{
    {FeatureRole::kFree, "free"},
    {FeatureRole::kWall, "wall"},
    {FeatureRole::kObstacle, "obstacle"},
    {FeatureRole::kOpening, "opening"},
    {FeatureRole::kStart, "start"},
    {FeatureRole::kIgnore, "ignore"},
}};

}  // namespace

std::optional<FeatureRole> parse_feature_role(std::string_view name) {
  for (const auto& [role, text] : kNames)
    if (name == text) return role;
  return std::nullopt;
}

const char* to_string(FeatureRole role) {
  for (const auto& [r, text] : kNames)
    if (r == role) return text;
  return "?";
}

RoleRule parse_role_rule(std::string_view text) {
  const auto eq = text.find('=');
  const auto colon = text.rfind(':');
  if (eq == std::string_view::npos || colon == std::string_view::npos || colon < eq)
    throw std::invalid_argument("'" + std::string(text) +
                                "': expected KEY=VALUE:ROLE, e.g. type=wall:obstacle");
  RoleRule rule;
  rule.key = std::string(text.substr(0, eq));
  rule.value = std::string(text.substr(eq + 1, colon - eq - 1));
  const std::string role(text.substr(colon + 1));
  if (rule.key.empty() || rule.value.empty())
    throw std::invalid_argument("'" + std::string(text) + "': empty key or value");
  const auto parsed = parse_feature_role(role);
  if (!parsed)
    throw std::invalid_argument("'" + std::string(text) + "': unknown role '" + role +
                                "' (expected free, wall, obstacle, opening, start or ignore)");
  rule.role = *parsed;
  return rule;
}

}  // namespace fpx::floorplan
