#include "fpx/geometry/triangle_mesh.hpp"

#include <Eigen/Geometry>

namespace fpx::geometry {

double TriangleMesh::area() const {
  double total = 0.0;
  for (const Eigen::Vector3i& t : triangles)
    total += 0.5 * (vertices[t[1]] - vertices[t[0]]).cross(vertices[t[2]] - vertices[t[0]]).norm();
  return total;
}

}  // namespace fpx::geometry
