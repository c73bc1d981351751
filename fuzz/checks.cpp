#include "checks.hpp"

#include <cmath>

#include "fpx/geometry/validate.hpp"
#include "fuzz_target.hpp"

namespace fpx::fuzz {

namespace {

void check_height(double height_m, const std::string& what) {
  check(std::isfinite(height_m) && height_m > 0.0, what + ": height not finite and positive");
}

}  // namespace

namespace {

// Obstacles, room labels and the start, as a reader or a plan carries them.
void check_extras(const std::vector<floorplan::ObstacleFootprint>& obstacles,
                  const std::vector<floorplan::LabelledBox>& rooms,
                  const std::optional<geometry::Point2>& start, bool footprints_are_polygons) {
  for (const auto& o : obstacles) {
    if (footprints_are_polygons)
      check(o.footprint.points.size() >= 3, "obstacle with fewer than 3 vertices");
    check_finite(o.footprint, "obstacle");
    check_height(o.height_m, "obstacle");
  }
  for (const auto& room : rooms) {
    check_finite(room.min, "room");
    check_finite(room.max, "room");
  }
  if (start) check_finite(*start, "start");
}

}  // namespace

void check_usable(const floorplan::VectorInput& input) {
  for (const auto& wall : input.walls) check_finite(geometry::Ring{wall.points}, "wall");
  for (const auto& area : input.free_areas) {
    check(area.points.size() >= 3, "free area with fewer than 3 vertices");
    check_finite(area, "free area");
  }
  for (const auto& polygon : input.free_polygons) {
    check(polygon.outer.points.size() >= 3, "free polygon with fewer than 3 vertices");
    check_finite(polygon, "free polygon");
  }
  check_extras(input.obstacles, input.rooms, input.start, false);
}

void check_usable(const floorplan::OccupancyGrid& grid) {
  check(grid.width > 0 && grid.height > 0, "empty grid");
  check(grid.data.size() == std::size_t(grid.width) * std::size_t(grid.height),
        "grid data is not width x height");
  check(std::isfinite(grid.resolution_m) && grid.resolution_m > 0.0, "bad resolution");
  check(grid.origin.allFinite(), "non-finite origin");
  for (const std::int8_t v : grid.data)
    check(v == floorplan::OccupancyGrid::kUnknown || (v >= 0 && v <= 100), "bad cell value");
}

void check_usable(const floorplan::Plan& plan) {
  const auto valid = [](const geometry::PolygonWithHoles& p, const std::string& what) {
    check_finite(p, what);
    const auto problem = geometry::find_polygon_problem(p);
    check(!problem, what + ": " + problem.value_or(""));
  };
  valid(plan.free, "free");
  for (const auto& r : plan.other_regions) valid(r, "other region");
  check_extras(plan.obstacles, plan.rooms, plan.start, true);
}

void check_usable(const geometry::TriangleMesh& mesh) {
  for (const auto& v : mesh.vertices) check(v.allFinite(), "non-finite vertex");
  check(
      mesh.texture.size() == mesh.triangles.size() && mesh.surface.size() == mesh.triangles.size(),
      "texture / surface not one per triangle");
  const int n = static_cast<int>(mesh.vertices.size());
  for (const auto& t : mesh.triangles)
    check((t.array() >= 0).all() && (t.array() < n).all(), "vertex index out of range");
  for (const auto t : mesh.texture) check(int(t) <= 2, "bad texture class");
  for (const auto s : mesh.surface) check(s <= 3, "bad surface kind");
}

void check_usable(const geometry::Trajectory& trajectory) {
  check(trajectory.stamps.size() == trajectory.poses.size(), "stamps and poses differ in number");
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    check(std::isfinite(trajectory.stamps[i]), "non-finite stamp");
    check(i == 0 || trajectory.stamps[i] > trajectory.stamps[i - 1], "stamps not increasing");
    const auto& pose = trajectory.poses[i];
    check(pose.translation.allFinite(), "non-finite translation");
    check(pose.rotation.coeffs().allFinite() && std::abs(pose.rotation.norm() - 1.0) < 1e-6,
          "rotation is not a unit quaternion");
  }
}

}  // namespace fpx::fuzz
