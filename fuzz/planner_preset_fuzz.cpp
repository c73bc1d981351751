// Fuzzes explorer::read_planner_preset: a planner preset YAML.
#include <cmath>
#include <numbers>

#include "fpx/explorer/explore.hpp"
#include "fpx/explorer/mapping/view_gain.hpp"
#include "targets.hpp"

namespace fpx::fuzz {

namespace {

// What the planner and its gain evaluator require of their configuration
// (explorer::Planner, explorer::ViewGainEvaluator throw std::invalid_argument otherwise).
void check_usable(const explorer::PlannerConfig& c) {
  const explorer::ViewGainConfig& g = c.gain;
  check(g.yaw_sections >= 1 && g.sections_per_view >= 1 && g.sections_per_view <= g.yaw_sections,
        "sections_per_view outside [1, yaw_sections]");
  check(g.ray_spacing_rad > 0.0 && g.max_range_m > 0.0 && g.vertical_fov_rad > 0.0,
        "gain ray spacing, range or fov not positive");
  check(c.tree.extension_range_m > 0.0 && c.tree.sampling_radius_m > 0.0 &&
            c.tree.expansions_per_s >= 0 && c.tree.max_nodes >= 2,
        "planner ranges or budget not positive");
  check(c.tree.max_slope_rad > 0.0 && c.tree.max_slope_rad <= std::numbers::pi / 2.0, "bad slope");
}

}  // namespace

void run_planner_preset(std::string_view input) {
  const std::string path = scratch().write("preset.yaml", input);
  expect_success_or_input_error([&] { check_usable(explorer::read_planner_preset(path)); });
}

}  // namespace fpx::fuzz
