// Fuzzes floorplan::read_environment: an environment YAML (its plan is not loaded).
#include <cmath>
#include <variant>

#include "checks.hpp"
#include "fpx/floorplan/environment.hpp"
#include "targets.hpp"

namespace fpx::fuzz {

namespace {

void check_usable(const floorplan::Environment& env) {
  check(!env.plan_path.empty(), "no plan path");
  check(std::isfinite(env.world.wall_height_m) && env.world.wall_height_m > 0.0,
        "wall height not finite and positive");
  for (const auto& zone : env.world.texture_zones)
    check(zone.box.min().allFinite() && zone.box.max().allFinite(), "non-finite texture zone");
  for (const auto& o : env.obstacles) {
    check_finite(o.footprint, "obstacle");
    check(std::isfinite(o.height_m) && o.height_m > 0.0, "obstacle height not positive");
  }
  if (env.start)
    check(env.start->position.allFinite() && std::isfinite(env.start->yaw_rad),
          "non-finite start pose");
  if (env.flight_bounds)
    check(env.flight_bounds->min().allFinite() && env.flight_bounds->max().allFinite() &&
              !env.flight_bounds->isEmpty(),
          "bad flight bounds");
  if (!env.true_world) return;
  if (const auto* plan = std::get_if<floorplan::WorldPlanSource>(&*env.true_world)) {
    check(std::isfinite(plan->obstacle_height_m) && plan->obstacle_height_m > 0.0,
          "world obstacle height not positive");
    check(!plan->resolution_m || (std::isfinite(*plan->resolution_m) && *plan->resolution_m > 0.0),
          "world resolution not positive");
  } else if (const auto* as_built = std::get_if<floorplan::AsBuiltConfig>(&*env.true_world)) {
    try {
      as_built->validate("as_built");
    } catch (const geometry::InputError& e) {
      check(false, std::string("as_built accepted out of range: ") + e.what());
    }
  }
}

}  // namespace

void run_environment(std::string_view input) {
  const std::string path = scratch().write("environment.yaml", input);
  expect_success_or_input_error([&] { check_usable(floorplan::read_environment(path)); });
}

}  // namespace fpx::fuzz
