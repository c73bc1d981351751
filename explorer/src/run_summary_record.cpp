#include "fpx/explorer/run_summary_record.hpp"

#include <nlohmann/json.hpp>

#include "fpx/geometry/input_error.hpp"
#include "fpx/geometry/json_fields.hpp"

namespace fpx::explorer {

namespace {

using geometry::InputError;
using geometry::json_count;
using geometry::json_member;
using geometry::json_number;
using geometry::json_text;
using nlohmann::json;

TranslationError translation_error(const json& j, const std::string& file,
                                   const std::string& where) {
  const json& t = json_member(j, "translation", file, where);
  return {json_number(t, "rmse_m", file, where + "translation."),
          json_number(t, "median_m", file, where + "translation.")};
}

RunFormat run_format(const json& j, const std::string& file) {
  const std::string format = json_text(j, "format", file);
  if (format == "fpx-exploration") return RunFormat::kExploration;
  if (format == "fpx-simulation") return RunFormat::kSimulation;
  throw InputError(file, "format '" + format + "' is not fpx-exploration or fpx-simulation");
}

std::uint64_t seed_of(const json& j, const std::string& key, const std::string& file) {
  return static_cast<std::uint64_t>(json_count(j, key, file));
}

}  // namespace

RunSummary parse_run_summary(const std::string& content, const std::string& file) {
  const json j = geometry::parse_json_object(content, file);
  RunSummary s;
  s.format = run_format(j, file);
  s.environment = json_text(j, "environment", file);
  s.seed = seed_of(j, "seed", file);
  s.world_seed = seed_of(j, "world_seed", file);
  s.diverged = geometry::json_bool(j, "diverged", file);
  s.simulated_s = json_number(j, "simulated_s", file);
  if (j.contains("loop_closures_accepted"))
    s.loop_closures_accepted = json_count(j, "loop_closures_accepted", file);
  if (j.contains("false_loop_closures_accepted"))
    s.false_loop_closures_accepted = json_count(j, "false_loop_closures_accepted", file);
  if (s.format == RunFormat::kSimulation) return s;
  s.planner = json_text(j, "planner", file);
  s.free_area_fraction = json_number(j, "free_area_fraction", file);
  if (j.contains("localization")) {
    const json& l = j.at("localization");
    FloorPlanLocalization loc;
    loc.samples = json_count(l, "samples", file, "localization.");
    loc.floorplan = translation_error(json_member(l, "floorplan", file, "localization."), file,
                                      "localization.floorplan.");
    loc.odometry = translation_error(json_member(l, "odometry", file, "localization."), file,
                                     "localization.odometry.");
    s.localization = loc;
  }
  return s;
}

RunSummary read_run_summary(const std::string& path) {
  return parse_run_summary(geometry::read_text_file(path), path);
}

}  // namespace fpx::explorer
