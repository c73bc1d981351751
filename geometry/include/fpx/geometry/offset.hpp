#pragma once
// Erosion of a free region by a robot radius (straight-skeleton interior offset).

#include <vector>

#include "fpx/geometry/polygon.hpp"

namespace fpx::geometry {

/// The free region shrunk by `radius_m` [m]: every wall (outer ring and holes)
/// moves inwards into free space by the radius, computed with CGAL's straight
/// skeleton (create_interior_skeleton_and_offset_polygons_with_holes_2, Epick).
/// The result may split into several components or vanish (empty vector).
/// Corners are mitred, not rounded: at a reflex corner of the free region (a
/// convex obstacle corner) the offset stays farther than `radius_m` from the
/// corner, so the result is a subset of the exact Minkowski erosion (safe for a
/// disc robot); elsewhere it is exact. Outer rings CCW, holes CW.
/// radius_m == 0 returns {region}. Throws std::invalid_argument on a negative
/// or non-finite radius or an invalid region.
std::vector<PolygonWithHoles> shrink(const PolygonWithHoles& region, double radius_m);

}  // namespace fpx::geometry
