#pragma once
// As-built wall offsets of a whole free region (see as_built.hpp).

#include <optional>
#include <random>
#include <string>

#include "fpx/geometry/polygon.hpp"

namespace fpx::floorplan {

/// Offsets every boundary edge of `free` by sigma * N(0, 1) along its normal.
/// A ring that would self-intersect is retried with the offsets halved, then
/// quartered, then left as drawn in the plan; a polygon whose rings would
/// cross each other likewise. Returns a note when a fallback was taken.
std::optional<std::string> offset_walls(geometry::PolygonWithHoles& free, double sigma_m,
                                        std::mt19937_64& rng);

}  // namespace fpx::floorplan
