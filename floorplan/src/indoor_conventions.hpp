#pragma once
// Roles of indoor-map features by the conventions in use:
//   WRLD indoor maps    properties.type (building_outline, room, wall, door, ...)
//   Apple IMDF          the Feature's "feature_type" (level, unit, opening, fixture, ...)
//                       and a unit's properties.category (room, walkway, column, ...)
//   OSM Simple Indoor   properties.indoor (room, corridor, area, wall, ...), door=*
//   fpx                 properties["fpx:role"]
// User rules come first, then fpx:role, then the first convention that knows
// the feature; a feature none of them knows is "plain" (polygons free, lines walls).

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fpx/floorplan/feature_role.hpp"

namespace fpx::floorplan::indoor {

struct Classification {
  FeatureRole role = FeatureRole::kFree;
  /// The floor's outline (WRLD building_outline, IMDF level, OSM indoor=level): free
  /// space that also bounds every other free feature, which then only labels rooms.
  bool envelope = false;
  bool plain = false;   ///< no convention applied (a bare polygon or line)
  std::string because;  ///< e.g. "type=wall (WRLD)", for the report of roles found
};

/// `properties` may be null; `feature_type` is IMDF's Feature member or empty;
/// `polygonal`: the geometry holds polygons (WRLD's LineStrings are paths, ignored).
Classification classify(const nlohmann::json& properties, const std::string& feature_type,
                        bool polygonal, const std::vector<RoleRule>& rules);

}  // namespace fpx::floorplan::indoor
