#pragma once
// The summary of a plan as JSON (fpx info --json, summary.json of fpx import).

#include <nlohmann/json.hpp>

#include "fpx/floorplan/plan.hpp"

namespace fpx::cli {

inline nlohmann::json plan_summary_json(const floorplan::Plan& plan) {
  const floorplan::PlanSummary s = floorplan::summarize(plan);
  return {{"source",
           {{"format", plan.source.format},
            {"path", plan.source.path},
            {"resolution_m", plan.source.resolution_m},
            {"notes", plan.source.notes}}},
          {"free_area_m2", s.free_area_m2},
          {"reachable_area_m2", s.reachable_area_m2},
          {"wall_length_m", s.wall_length_m},
          {"bbox",
           {{"min", {s.bbox.min().x(), s.bbox.min().y()}},
            {"max", {s.bbox.max().x(), s.bbox.max().y()}}}},
          {"polygons", s.polygons},
          {"holes", s.holes},
          {"vertices", s.vertices},
          {"other_regions", plan.other_regions.size()},
          {"other_regions_area_m2", s.other_regions_area_m2},
          {"obstacles", s.obstacles},
          {"rooms", plan.rooms.size()}};
}

}  // namespace fpx::cli
