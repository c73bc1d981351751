#pragma once
// The versioned fpx plan JSON ("format": "fpx-plan", "version": 1).
// Coordinates in metres, rings as [[x, y], ...], outer CCW, holes CW.
// Doubles are written in shortest round-trip form, so write -> read is exact.

#include <string>

#include "fpx/floorplan/plan.hpp"

namespace fpx::floorplan {

std::string plan_to_json(const Plan& plan, int indent = 1);
/// Parses and validates a plan JSON text; errors name `file`.
Plan plan_from_json(const std::string& text, const std::string& file);

Plan read_plan_file(const std::string& path);
void write_plan_file(const Plan& plan, const std::string& path);

}  // namespace fpx::floorplan
