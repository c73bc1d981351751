#pragma once
// Private to vector_plan.cpp: walls whose ends miss each other by a rounding
// error (block transforms, arcs meeting lines, unit scaling) still meet.

#include <vector>

#include "fpx/geometry/polygon.hpp"

namespace fpx::floorplan::snap {

/// Wall pieces shorter than this carry no wall: rounding noise [m].
inline constexpr double kNoiseLength_m = 1e-9;

/// Every segment end within `tolerance` of an earlier end takes that end's
/// position; then a free end (one no other segment shares) within `tolerance`
/// of another segment splits that segment at the free end, so a wall drawn to
/// another one meets it exactly instead of stopping short or overshooting it by
/// a stub. Pieces shorter than kNoiseLength_m are dropped. tolerance 0 only drops.
std::vector<geometry::Segment2> snap_walls(std::vector<geometry::Segment2> walls, double tolerance);

}  // namespace fpx::floorplan::snap
