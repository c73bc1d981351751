#pragma once
// Planner presets: YAML files with the keys of PlannerConfig
// (assets/planners/*.yaml).

#include <string>

#include "fpx/explorer/planning/planner.hpp"

namespace fpx::explorer {

/// Reads a planner preset YAML (keys of PlannerConfig, enums by name, angles
/// in _deg); unknown keys are errors that list the valid ones (InputError).
PlannerConfig read_planner_preset(const std::string& path);
/// A built-in preset name (assets/planners/<name>.yaml) or a YAML path.
PlannerConfig load_planner_preset(const std::string& name_or_path);

}  // namespace fpx::explorer
