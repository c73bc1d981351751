#pragma once
// Erosion of a free region by a robot radius (mitred polygon offset).

#include <vector>

#include "fpx/geometry/polygon.hpp"

namespace fpx::geometry {

/// The free region shrunk by `radius_m` [m]: every wall (outer ring and holes)
/// moves inwards into free space by the radius, computed with Clipper's
/// polygon offset (Vatti clipping on integer coordinates of 1e-7 m, Debian's
/// libpolyclipping), so vertices lie within 1e-7 m of the exact offset.
/// The result may split into several components or vanish (empty vector).
/// Corners are mitred, not rounded: at a reflex corner of the free region (a
/// convex obstacle corner) the offset keeps at least `radius_m` from the
/// corner (a miter reaching past 2 radius_m is squared off at radius_m), so the
/// result is a subset of the exact Minkowski erosion (safe for a disc robot);
/// elsewhere it is exact. Outer rings CCW, holes CW.
/// radius_m == 0 returns {region}. Throws std::invalid_argument on a negative
/// or non-finite radius or an invalid region.
std::vector<PolygonWithHoles> shrink(const PolygonWithHoles& region, double radius_m);

}  // namespace fpx::geometry
