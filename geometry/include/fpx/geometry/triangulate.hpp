#pragma once
// Triangulation of polygons with holes (constrained Delaunay).

#include <Eigen/Core>
#include <vector>

#include "fpx/geometry/polygon.hpp"

namespace fpx::geometry {

struct PlanarTriangulation {
  std::vector<Point2> vertices;
  std::vector<Eigen::Vector3i> triangles;  ///< counter-clockwise
};

/// Triangles covering exactly the polygon (outer minus holes).
PlanarTriangulation triangulate(const PolygonWithHoles& polygon);

}  // namespace fpx::geometry
