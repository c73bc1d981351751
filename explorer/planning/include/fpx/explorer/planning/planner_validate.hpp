#pragma once
// The one check of a planner's configuration, used by the Planner constructor
// and by the preset reader (which names the file); the gain component's own
// check is validate(ViewGainConfig) in mapping/view_gain.hpp.

#include "fpx/explorer/mapping/view_gain.hpp"
#include "fpx/explorer/planning/planner.hpp"

namespace fpx::explorer {

/// Throws std::invalid_argument naming the first field out of range, by its
/// preset key (e.g. "sampling_radius_m must be > 0").
void validate(const TreeConfig& config);
void validate(const ValueConfig& config);
void validate(const CostConfig& config);
void validate(const BackTrackerConfig& config);
/// Every component's.
void validate(const PlannerConfig& config);

}  // namespace fpx::explorer
