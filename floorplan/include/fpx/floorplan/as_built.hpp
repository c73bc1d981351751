#pragma once
// The building as built, not as drawn: seeded deviations of a plan. Walls
// move a few centimetres, the whole building is slightly rotated and scaled
// against its plan, furniture stands along the walls, and some interior
// partitions may be missing. The agent keeps the drawn plan; the simulator
// extrudes the as-built one.

#include <cstdint>
#include <numbers>
#include <random>
#include <string>

#include "fpx/floorplan/plan.hpp"

namespace fpx::floorplan {

struct AsBuiltConfig {
  /// Std dev of each boundary edge's shift along its normal [m].
  double wall_offset_sigma_m = 0.03;
  /// Std dev of the one rotation of the building about the start [rad] (YAML: degrees).
  double rotation_sigma_rad = 0.3 * std::numbers::pi / 180.0;
  /// Std dev s of the one scale factor 1 + N(0, s) about the start [-].
  double scale_sigma = 0.002;
  double clutter_density_per_m2 = 0.02;    ///< expected clutter boxes per free area [1/m^2]
  double clutter_size_min_m = 0.4;         ///< smallest box side [m]
  double clutter_size_max_m = 1.2;         ///< largest box side [m]
  double clutter_height_min_m = 0.5;       ///< lowest box top [m]
  double clutter_height_max_m = 1.8;       ///< highest box top [m]
  double clutter_start_clearance_m = 1.5;  ///< no box point nearer the start [m]
  /// Free gap kept between a box and every boundary (walls, obstacles, other
  /// boxes) in front of the wall it stands against [m].
  double clutter_passage_m = 1.0;
  /// Chance that a hole of the free region (a pillar, an interior wall block) is absent [-].
  double missing_partition_probability = 0.0;

  /// Throws InputError(file, ...) naming the first field out of range.
  void validate(const std::string& file) const;
};

/// A deviated copy of `plan` (free region, obstacles, other regions) drawn
/// from `rng`: partitions removed, edges offset, clutter added (as
/// ObstacleFootprints labelled "clutter"), then everything rotated and scaled
/// about `start`. What was drawn and any fallback are appended to
/// source.notes. Same rng state -> same plan, on any standard library.
Plan as_built(const Plan& plan, const geometry::Point2& start, const AsBuiltConfig& config,
              std::mt19937_64& rng);

/// The parts, exposed for tests and reuse.
namespace as_built_steps {

/// Moves every edge of `ring` by offsets[i] along its left normal (into the
/// free side for fpx's orientation) and returns the ring through the
/// intersections of adjacent offset lines.
geometry::Ring offset_edges(const geometry::Ring& ring, const std::vector<double>& offsets);

/// Up to round(density * area) boxes against the walls of `free`, inside it,
/// clear of `obstacles`, of `start` and of each other (see AsBuiltConfig).
std::vector<ObstacleFootprint> place_clutter(const geometry::PolygonWithHoles& free,
                                             const std::vector<ObstacleFootprint>& obstacles,
                                             const geometry::Point2& start,
                                             const AsBuiltConfig& config, std::mt19937_64& rng);

/// x' = c + scale R(angle) (x - c) for every point of the plan.
void transform(Plan& plan, const geometry::Point2& centre, double angle_rad, double scale);

}  // namespace as_built_steps

}  // namespace fpx::floorplan
