#include "fpx/floorplan/as_built.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "as_built_offset.hpp"
#include "fpx/geometry/input_error.hpp"
#include "fpx/geometry/portable_random.hpp"

namespace fpx::floorplan {

namespace {

void require(bool ok, const std::string& file, const std::string& field, const std::string& what) {
  if (!ok) throw geometry::InputError(file, "as_built: '" + field + "' " + what);
}

bool finite_nonnegative(double v) { return std::isfinite(v) && v >= 0.0; }

// Holes drawn missing are dropped: the partition was never built.
std::size_t remove_partitions(geometry::PolygonWithHoles& free, double probability,
                              std::mt19937_64& rng) {
  std::vector<geometry::Ring> kept;
  for (geometry::Ring& hole : free.holes)
    if (!(geometry::uniform01(rng) < probability)) kept.push_back(std::move(hole));
  const std::size_t removed = free.holes.size() - kept.size();
  free.holes = std::move(kept);
  return removed;
}

std::string describe(double angle_rad, double scale, std::size_t boxes, std::size_t missing) {
  std::ostringstream s;
  s.precision(4);
  s << "as built: rotated " << angle_rad * 180.0 / std::numbers::pi << " deg and scaled "
    << std::fixed << std::setprecision(5) << scale << " about the start, " << boxes
    << " clutter boxes, " << missing << " partitions missing";
  return s.str();
}

}  // namespace

void AsBuiltConfig::validate(const std::string& file) const {
  require(finite_nonnegative(wall_offset_sigma_m) && wall_offset_sigma_m <= 0.5, file,
          "wall_offset_sigma_m", "must be in [0, 0.5] m");
  require(finite_nonnegative(rotation_sigma_rad) && rotation_sigma_rad <= std::numbers::pi / 18.0,
          file, "rotation_sigma_deg", "must be in [0, 10] deg");
  require(finite_nonnegative(scale_sigma) && scale_sigma <= 0.1, file, "scale_sigma",
          "must be in [0, 0.1]");
  require(finite_nonnegative(clutter_density_per_m2) && clutter_density_per_m2 <= 1.0, file,
          "clutter_density_per_m2", "must be in [0, 1] per m^2");
  require(std::isfinite(clutter_size_min_m) && clutter_size_min_m > 0.0 &&
              std::isfinite(clutter_size_max_m) && clutter_size_max_m >= clutter_size_min_m,
          file, "clutter_size_m", "must be [min, max] with 0 < min <= max");
  require(std::isfinite(clutter_height_min_m) && clutter_height_min_m > 0.0 &&
              std::isfinite(clutter_height_max_m) && clutter_height_max_m >= clutter_height_min_m,
          file, "clutter_height_m", "must be [min, max] with 0 < min <= max");
  require(finite_nonnegative(clutter_start_clearance_m), file, "clutter_start_clearance_m",
          "must be >= 0 m");
  require(finite_nonnegative(clutter_passage_m), file, "clutter_passage_m", "must be >= 0 m");
  require(finite_nonnegative(missing_partition_probability) && missing_partition_probability <= 1.0,
          file, "missing_partition_probability", "must be in [0, 1]");
}

Plan as_built(const Plan& plan, const geometry::Point2& start, const AsBuiltConfig& config,
              std::mt19937_64& rng) {
  // One sub-stream per step, so that changing one step's parameters does not
  // reshuffle the draws of the others.
  std::uint64_t state = rng();
  std::mt19937_64 transform_rng(geometry::splitmix64(state));
  std::mt19937_64 partition_rng(geometry::splitmix64(state));
  std::mt19937_64 offset_rng(geometry::splitmix64(state));
  std::mt19937_64 clutter_rng(geometry::splitmix64(state));

  Plan out = plan;
  const double angle = config.rotation_sigma_rad * geometry::normal01(transform_rng);
  const double scale = 1.0 + config.scale_sigma * geometry::normal01(transform_rng);
  const std::size_t missing =
      remove_partitions(out.free, config.missing_partition_probability, partition_rng);
  if (auto note = offset_walls(out.free, config.wall_offset_sigma_m, offset_rng))
    out.source.notes.push_back(*note);
  const auto clutter =
      as_built_steps::place_clutter(out.free, out.obstacles, start, config, clutter_rng);
  out.obstacles.insert(out.obstacles.end(), clutter.begin(), clutter.end());
  as_built_steps::transform(out, start, angle, scale);
  out.source.notes.push_back(describe(angle, scale, clutter.size(), missing));
  return out;
}

namespace as_built_steps {

void transform(Plan& plan, const geometry::Point2& centre, double angle_rad, double scale) {
  const Eigen::Matrix2d A = scale * Eigen::Rotation2Dd(angle_rad).toRotationMatrix();
  const auto map_ring = [&](geometry::Ring& ring) {
    for (geometry::Point2& p : ring.points) p = centre + A * (p - centre);
  };
  const auto map_polygon = [&](geometry::PolygonWithHoles& polygon) {
    map_ring(polygon.outer);
    for (geometry::Ring& hole : polygon.holes) map_ring(hole);
  };
  map_polygon(plan.free);
  for (geometry::PolygonWithHoles& region : plan.other_regions) map_polygon(region);
  for (ObstacleFootprint& obstacle : plan.obstacles) map_ring(obstacle.footprint);
}

}  // namespace as_built_steps

}  // namespace fpx::floorplan
