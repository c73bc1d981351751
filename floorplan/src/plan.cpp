#include "fpx/floorplan/plan.hpp"

#include <algorithm>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "fpx/geometry/input_error.hpp"
#include "fpx/geometry/offset.hpp"
#include "fpx/geometry/validate.hpp"

namespace fpx::floorplan {

PlanSummary summarize(const Plan& plan) {
  PlanSummary s;
  s.reachable_area_m2 = geometry::area(plan.free);
  for (const auto& r : plan.other_regions) s.other_regions_area_m2 += geometry::area(r);
  s.free_area_m2 = s.reachable_area_m2 + s.other_regions_area_m2;
  s.wall_length_m = geometry::boundary_length(plan.free);
  s.bbox = geometry::bounding_box(plan.free);
  s.polygons = 1 + plan.other_regions.size();
  s.holes = plan.free.holes.size();
  s.vertices = geometry::vertex_count(plan.free);
  s.obstacles = plan.obstacles.size();
  return s;
}

namespace {

// geometry::shrink with its failure on a nearly degenerate region reported
// against the file.
std::vector<geometry::PolygonWithHoles> shrink_region(const geometry::PolygonWithHoles& region,
                                                      double radius_m, std::size_t index,
                                                      const std::string& file) {
  try {
    return geometry::shrink(region, radius_m);
  } catch (const std::invalid_argument& e) {
    throw geometry::InputError(file, "free region " + std::to_string(index) + ": " + e.what());
  }
}

}  // namespace

Plan assemble_plan(std::vector<geometry::PolygonWithHoles> regions,
                   const RegionSelection& selection, const std::string& file) {
  const std::optional<geometry::Point2>& start = selection.start;
  if (regions.empty()) throw geometry::InputError(file, "no free region found");
  // Later stages (offsets, visibility graphs) need valid polygons; say so here, with the file.
  for (std::size_t i = 0; i < regions.size(); ++i)
    if (auto problem = geometry::find_polygon_problem(regions[i]))
      throw geometry::InputError(
          file, "free region " + std::to_string(i) + " is not a valid polygon: " + *problem);
  std::size_t chosen = 0;
  if (start) {
    auto it = std::find_if(regions.begin(), regions.end(),
                           [&](const auto& r) { return geometry::contains(r, *start); });
    if (it == regions.end()) {
      std::ostringstream msg;
      msg << "start point (" << start->x() << ", " << start->y() << ") is not in free space";
      throw geometry::InputError(file, msg.str());
    }
    chosen = std::size_t(it - regions.begin());
  } else {
    for (std::size_t i = 1; i < regions.size(); ++i)
      if (geometry::area(regions[i]) > geometry::area(regions[chosen])) chosen = i;
  }
  Plan plan;
  plan.start = start;
  plan.free = std::move(regions[chosen]);
  std::size_t narrow = 0;
  double narrow_area = 0.0;
  for (std::size_t i = 0; i < regions.size(); ++i) {
    if (i == chosen) continue;
    // Too narrow: smaller than the disc (area < pi w^2 / 4), or shrinking by half the
    // width leaves nothing.
    const double w = selection.min_other_region_width_m;
    if (w > 0.0 && (geometry::area(regions[i]) < 0.25 * std::numbers::pi * w * w ||
                    shrink_region(regions[i], 0.5 * w, i, file).empty())) {
      ++narrow;
      narrow_area += geometry::area(regions[i]);
      continue;
    }
    plan.other_regions.push_back(std::move(regions[i]));
  }
  if (narrow > 0) {
    std::ostringstream note;
    note << narrow << " regions narrower than " << selection.min_other_region_width_m
         << " m dropped (" << narrow_area << " m^2)";
    plan.source.notes.push_back(note.str());
  }
  return plan;
}

}  // namespace fpx::floorplan
