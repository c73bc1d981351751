#pragma once
// Internal: simplification of a traced free region that only ever gives free
// space up, so every occupied cell stays inside the obstacles.

#include "fpx/geometry/polygon.hpp"

namespace fpx::floorplan::detail {

/// Replaces runs of boundary vertices by chords that lie on the free side of
/// them (every removed vertex is on the obstacle side of, or on, its chord) and
/// within `tolerance_m` of it. The area cut off by a chord holds no other vertex
/// of any ring, so rings stay simple and never cross; vertices that are obstacle
/// corners seen from the free space are never removed, so a ring never shrinks
/// an obstacle. The result is a subset of the input region with every input
/// boundary point within `tolerance_m` of the output boundary. `region` must be
/// valid (outer ring CCW, holes CW).
geometry::PolygonWithHoles simplify_free_inward(const geometry::PolygonWithHoles& region,
                                                double tolerance_m);

}  // namespace fpx::floorplan::detail
