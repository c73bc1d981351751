#include <Eigen/Geometry>
#include <cmath>

#include "fpx/floorplan/true_world.hpp"

namespace fpx::floorplan {

namespace {

// Moeller-Trumbore: does the ray p + t d (t > 0) hit triangle (a, b, c)?
bool ray_hits(const Eigen::Vector3d& p, const Eigen::Vector3d& d, const Eigen::Vector3d& a,
              const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d e1 = b - a, e2 = c - a, h = d.cross(e2);
  const double det = e1.dot(h);
  if (std::abs(det) < 1e-12) return false;  // parallel to the triangle
  const Eigen::Vector3d s = p - a;
  const double u = s.dot(h) / det;
  if (u < 0.0 || u > 1.0) return false;
  const Eigen::Vector3d q = s.cross(e1);
  const double v = d.dot(q) / det;
  if (v < 0.0 || u + v > 1.0) return false;
  return e2.dot(q) / det > 0.0;
}

bool any_hit(const geometry::TriangleMesh& mesh, const Eigen::Vector3d& p,
             const Eigen::Vector3d& d) {
  for (const Eigen::Vector3i& t : mesh.triangles)
    if (ray_hits(p, d, mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]])) return true;
  return false;
}

}  // namespace

bool mesh_contains(const geometry::TriangleMesh& mesh, const Eigen::Vector3d& p) {
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& v : mesh.vertices) box.extend(v);
  if (!box.contains(p)) return false;
  return any_hit(mesh, p, Eigen::Vector3d::UnitZ()) && any_hit(mesh, p, -Eigen::Vector3d::UnitZ());
}

}  // namespace fpx::floorplan
