#pragma once
// Usability checks of what the readers return; each throws UnusableResult.

#include "fpx/floorplan/occupancy_grid.hpp"
#include "fpx/floorplan/plan.hpp"
#include "fpx/floorplan/vector_input.hpp"
#include "fpx/geometry/trajectory.hpp"
#include "fpx/geometry/triangle_mesh.hpp"

namespace fpx::fuzz {

/// Finite coordinates everywhere, free areas with 3+ vertices, positive heights.
void check_usable(const floorplan::VectorInput& input);
/// width x height cells of valid values, positive resolution, finite origin.
void check_usable(const floorplan::OccupancyGrid& grid);
/// Finite polygons that pass geometry::find_polygon_problem, positive heights.
void check_usable(const floorplan::Plan& plan);
/// Finite vertices, in-range indices, one texture and surface per triangle.
void check_usable(const geometry::TriangleMesh& mesh);
/// Strictly increasing finite stamps, finite translations, unit quaternions.
void check_usable(const geometry::Trajectory& trajectory);

}  // namespace fpx::fuzz
