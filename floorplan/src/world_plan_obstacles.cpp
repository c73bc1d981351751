#include <string>

#include "fpx/floorplan/true_world.hpp"
#include "fpx/geometry/boolean.hpp"
#include "fpx/geometry/input_error.hpp"

namespace fpx::floorplan {

namespace {

// Pieces of the difference smaller than this, or thinner (2 A / P, the width
// of a long strip) than kMinWidth, are raster or drawing misalignment between
// the two plans, not furniture.
constexpr double kMinArea = 0.02;   // [m^2]
constexpr double kMinWidth = 0.06;  // [m]
// Below this share of the plan's area covered by the world plan's free space
// the two plans are in different frames (or of different buildings).
constexpr double kMinOverlap = 0.5;

double total_area(const std::vector<geometry::PolygonWithHoles>& pieces) {
  double a = 0.0;
  for (const auto& p : pieces) a += geometry::area(p);
  return a;
}

}  // namespace

Plan add_world_plan_obstacles(const Plan& plan, const Plan& world_plan, double height_m,
                              const std::string& file) {
  std::vector<geometry::PolygonWithHoles> world_free{world_plan.free};
  world_free.insert(world_free.end(), world_plan.other_regions.begin(),
                    world_plan.other_regions.end());
  double overlap = 0.0;
  for (const auto& region : world_free)
    overlap += total_area(geometry::intersection(plan.free, region));
  if (overlap < kMinOverlap * geometry::area(plan.free))
    throw geometry::InputError(file, "world plan does not overlap the plan (another frame?)");
  Plan out = plan;
  std::size_t slivers = 0, pieces = 0;
  for (const auto& piece : geometry::difference(plan.free, world_free)) {
    const double a = geometry::area(piece);
    if (a < kMinArea || 2.0 * a / geometry::boundary_length(piece) < kMinWidth) {
      ++slivers;
      continue;
    }
    ++pieces;
    for (geometry::Ring& ring : geometry::split_holes(piece))
      out.obstacles.push_back({std::move(ring), height_m, "world-plan"});
  }
  out.source.notes.push_back("world plan " + file + ": " + std::to_string(pieces) + " obstacles, " +
                             std::to_string(slivers) + " slivers dropped");
  return out;
}

}  // namespace fpx::floorplan
