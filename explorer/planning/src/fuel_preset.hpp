#pragma once
// The FUEL branch of the planner presets (planner_preset.cpp): `planner: fuel`
// selects it; its keys are FuelConfig's (angles in _deg).

#include <yaml-cpp/yaml.h>

#include <string>

#include "fpx/explorer/planning/planner.hpp"

namespace fpx::explorer {

/// The preset's `planner` key: tree (also when absent) or fuel; else InputError.
PlannerKind read_planner_kind(const YAML::Node& doc, const std::string& path);
/// A fuel preset: `name`, `planner` and FuelConfig keys. The tree planners'
/// component keys (tree, value, cost, gain) and unknown keys are InputErrors.
PlannerConfig read_fuel_preset(const YAML::Node& doc, const std::string& path);

}  // namespace fpx::explorer
