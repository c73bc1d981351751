#include "fpx/explorer/planning/planner_validate.hpp"

#include <numbers>
#include <stdexcept>
#include <string>

namespace fpx::explorer {

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

}  // namespace

void validate(const TreeConfig& c) {
  require(c.extension_range_m > 0.0, "extension_range_m must be > 0");
  require(c.max_segment_m > 0.0, "max_segment_m must be > 0");
  require(c.rewire_range_m >= 0.0, "rewire_range_m must be >= 0");
  require(c.rewire_neighbours >= 0, "rewire_neighbours must be >= 0");
  require(c.sampling_radius_m > 0.0, "sampling_radius_m must be > 0");
  require(c.clearance_m >= 0.0, "clearance_m must be >= 0");
  require(c.max_slope_rad > 0.0 && c.max_slope_rad <= std::numbers::pi / 2.0,
          "max_slope_deg must lie in (0, 90]");
  require(c.min_height_m < c.max_height_m, "min_height_m must be below max_height_m");
  require(c.expansions_per_s >= 0, "expansions_per_s must be >= 0");
  require(c.max_nodes >= 2, "max_nodes must be >= 2");
  require(c.update_radius_m >= 0.0, "update_radius_m must be >= 0");
}

void validate(const ValueConfig& c) {
  require(c.discount_lambda >= 0.0, "discount_lambda must be >= 0");
  require(c.cost_weight >= 0.0, "cost_weight must be >= 0");
  require(c.min_gain_m3 >= 0.0, "min_gain_m3 must be >= 0");
  require(c.tree_min_gain_m3 >= 0.0, "tree_min_gain_m3 must be >= 0");
}

void validate(const CostConfig& c) {
  require(c.drift_lambda >= 0.0 && c.drift_lambda <= 1.0, "drift_lambda must lie in [0, 1]");
  require(c.drift_beta >= 0.0, "drift_beta must be >= 0");
  require(c.v_max > 0.0, "v_max must be > 0");
  require(c.yaw_rate_max > 0.0, "yaw_rate_max must be > 0");
}

void validate(const BackTrackerConfig& c) {
  require(c.turns >= 0, "back_track_turns must be >= 0");
  require(c.global_search_radius_m > 0.0, "global_search_radius_m must be > 0");
}

void validate(const PlannerConfig& c) {
  if (c.kind == PlannerKind::kFuel) return c.fuel.validate();
  validate(c.tree);
  validate(c.gain);
  validate(c.value);
  validate(c.cost);
  validate(c.back_tracker);
  validate(c.uncertainty);
  require(c.executor_model.turn_free_half_angle_rad >= 0.0,
          "turn_free_half_angle_rad must be >= 0");
  require(c.executor_model.straight_move_max_m >= 0.0, "straight_move_max_m must be >= 0");
}

}  // namespace fpx::explorer
