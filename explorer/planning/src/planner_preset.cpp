// Planner presets: YAML with the PlannerConfig keys (assets/planners/*.yaml).

#include "fpx/explorer/planning/planner_preset.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "fpx/explorer/planning/planner_validate.hpp"
#include "fpx/floorplan/assets.hpp"
#include "fpx/geometry/input_error.hpp"
#include "fpx/geometry/path_checks.hpp"
#include "fuel_preset.hpp"
#include "preset_fields.hpp"

namespace fpx::explorer {

namespace {

using geometry::InputError;

// A preset names its components: no silent default decides which planner it is.
// The reference pose decides whether a drift cost reads the truth, so a drift or
// tour cost must name it too.
void require_keys(const YAML::Node& doc, const std::string& path, CostKind cost) {
  std::vector<std::string> required = {"name", "tree", "value", "cost", "gain"};
  if (cost == CostKind::kDrift || cost == CostKind::kTourDistance) required.push_back("reference");
  for (const std::string& key : required)
    if (!doc[key])
      throw InputError(path, "missing key '" + key +
                                 "' (every preset names: name, tree, value, cost, gain; a drift "
                                 "or tour_distance cost also its reference)");
}

}  // namespace

PlannerConfig read_planner_preset(const std::string& path) {
  if (!geometry::is_file(path)) throw InputError(path, "not a readable preset file");
  YAML::Node doc;
  try {
    doc = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InputError(path, "cannot open");
  } catch (const YAML::Exception& e) {
    throw InputError(path, std::string("malformed YAML: ") + e.what());
  }
  if (!doc.IsMap()) throw InputError(path, "a planner preset is a YAML mapping");
  if (read_planner_kind(doc, path) == PlannerKind::kFuel) return read_fuel_preset(doc, path);
  PlannerConfig c;
  constexpr double kDeg = std::numbers::pi / 180.0;
  // Every key with its parser; unknown keys are listed with the valid ones.
  PresetFields table(path);
  const auto field = [&](const std::string& key, PresetFields::Parser parse) {
    table.custom(key, std::move(parse));
  };
  bool oracle = false;
  field("name", [&](const YAML::Node& n) { c.name = n.as<std::string>(); });
  field("oracle", [&](const YAML::Node& n) { oracle = n.as<bool>(); });
  field("planner", [](const YAML::Node&) {});  // tree (read_planner_kind)
  field("tree", [&](const YAML::Node& n) {
    c.tree.kind =
        parse_enum<TreeKind>(path, "tree", n.as<std::string>(),
                             {{"rrt", TreeKind::kRrtRebuild}, {"rrt_star", TreeKind::kRrtStar}});
  });
  field("value", [&](const YAML::Node& n) {
    c.value.kind =
        parse_enum<ValueKind>(path, "value", n.as<std::string>(),
                              {{"global_normalized", ValueKind::kGlobalNormalized},
                               {"linear", ValueKind::kLinear},
                               {"exponential_discount", ValueKind::kExponentialDiscount},
                               {"nearest_frontier", ValueKind::kNearestFrontier},
                               {"uncertainty_normalized", ValueKind::kUncertaintyNormalized}});
  });
  field("cost", [&](const YAML::Node& n) {
    c.cost.kind = parse_enum<CostKind>(path, "cost", n.as<std::string>(),
                                       {{"time", CostKind::kTime},
                                        {"drift", CostKind::kDrift},
                                        {"tour_distance", CostKind::kTourDistance},
                                        {"uncertainty", CostKind::kUncertainty},
                                        {"tour_uncertainty", CostKind::kTourUncertainty}});
  });
  field("reference", [&](const YAML::Node& n) {
    c.cost.reference = parse_enum<ReferenceKind>(
        path, "reference", n.as<std::string>(),
        {{"true_pose", ReferenceKind::kTruePose}, {"floor_plan", ReferenceKind::kFloorPlan}});
  });
  field("gain", [&](const YAML::Node& n) {
    c.gain.kind =
        parse_enum<GainKind>(path, "gain", n.as<std::string>(),
                             {{"naive", GainKind::kNaive}, {"frontier", GainKind::kFrontier}});
  });
  table.number("ray_spacing_deg", c.gain.ray_spacing_rad, kDeg);
  table.number("vertical_fov_deg", c.gain.vertical_fov_rad, kDeg);
  table.number("gain_range_m", c.gain.max_range_m);
  table.integer("yaw_sections", c.gain.yaw_sections);
  table.integer("sections_per_view", c.gain.sections_per_view);
  table.number("extension_range_m", c.tree.extension_range_m);
  table.number("max_segment_m", c.tree.max_segment_m);
  table.number("rewire_range_m", c.tree.rewire_range_m);
  table.integer("rewire_neighbours", c.tree.rewire_neighbours);
  table.number("sampling_radius_m", c.tree.sampling_radius_m);
  table.number("clearance_m", c.tree.clearance_m);
  table.number("max_slope_deg", c.tree.max_slope_rad, kDeg);
  table.number("min_height_m", c.tree.min_height_m);
  table.number("max_height_m", c.tree.max_height_m);
  table.integer("expansions_per_s", c.tree.expansions_per_s);
  table.integer("max_nodes", c.tree.max_nodes);
  table.number("update_radius_m", c.tree.update_radius_m);
  table.number("discount_lambda", c.value.discount_lambda);
  table.number("cost_weight", c.value.cost_weight);
  table.number("min_gain_m3", c.value.min_gain_m3);
  table.number("tree_min_gain_m3", c.value.tree_min_gain_m3);
  field("global_frontier",
        [&](const YAML::Node& n) { c.back_tracker.global_frontier = n.as<bool>(); });
  table.number("global_search_radius_m", c.back_tracker.global_search_radius_m);
  table.integer("back_track_turns", c.back_tracker.turns);
  table.number("drift_lambda", c.cost.drift_lambda);
  table.number("drift_beta", c.cost.drift_beta);
  UncertaintyConfig& u = c.uncertainty;
  table.number("uncertainty_yaw_lever_m", u.yaw_lever_m);
  table.number("uncertainty_landmark_range_m", u.landmark_range_m);
  table.number("uncertainty_cell_m", u.cell_m);
  table.number("uncertainty_seen_radius_m", u.seen_radius_m);
  table.number("uncertainty_reference_landmarks", u.reference_landmarks);
  table.number("uncertainty_loop_range_m", u.loop_range_m);
  table.number("uncertainty_loop_min_age_s", u.loop_min_age_s);
  table.number("uncertainty_revisit_min_sigma_m", u.revisit_min_sigma_m);
  table.number("uncertainty_loop_landmarks", u.loop_landmarks);
  table.number("uncertainty_loop_sigma_m", u.loop_sigma_m);
  table.number("uncertainty_loop_sigma_yaw_deg", u.loop_sigma_yaw_rad, kDeg);
  table.number("uncertainty_revisit_weight_m2", u.revisit_weight_m2);
  table.number("uncertainty_active_sigma_m", u.active_sigma_m);
  table.number("uncertainty_active_exploration_share", u.active_exploration_share);
  table.integer("uncertainty_refresh_keyframes", u.refresh_keyframes);
  table.number("uncertainty_tried_radius_m", u.tried_radius_m);
  table.apply(doc);
  require_keys(doc, path, c.cost.kind);
  if (doc["reference"] && !reads_reference(c))
    throw InputError(path, "'reference' applies to a drift or tour_distance cost only, not '" +
                               doc["cost"].as<std::string>() + "'");
  if (reads_reference(c) && c.cost.reference == ReferenceKind::kTruePose && !oracle)
    throw InputError(path, "cost '" + doc["cost"].as<std::string>() +
                               "' reads the true pose: the preset must say 'oracle: true'");
  try {
    validate(c);
  } catch (const std::invalid_argument& e) {
    throw InputError(path, e.what());
  }
  return c;
}

PlannerConfig load_planner_preset(const std::string& name_or_path) {
  // A file of that name first; a directory named like a built-in (a run's
  // output folder, say) is not a preset.
  if (geometry::is_file(name_or_path)) return read_planner_preset(name_or_path);
  const auto dir = floorplan::assets_dir() / "planners";
  const auto path = dir / (name_or_path + ".yaml");
  if (!geometry::is_file(path))
    throw InputError(name_or_path,
                     "no such preset file nor built-in planner (in " + dir.string() + ")");
  return read_planner_preset(path.string());
}

}  // namespace fpx::explorer
