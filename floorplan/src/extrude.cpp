#include "fpx/floorplan/extrude.hpp"

#include <filesystem>
#include <iomanip>

#include "fpx/geometry/atomic_write.hpp"
#include "fpx/geometry/input_error.hpp"
#include "fpx/geometry/triangulate.hpp"

namespace fpx::floorplan {

using geometry::TextureClass;
using geometry::TriangleMesh;

const char* to_string(TextureClass texture) {
  switch (texture) {
    case TextureClass::kTextured:
      return "textured";
    case TextureClass::kSparse:
      return "sparse";
    case TextureClass::kUntextured:
      return "untextured";
  }
  return "?";
}

namespace {

const char* surface_name(std::uint8_t surface) {
  switch (surface) {
    case TriangleMesh::kFloor:
      return "floor";
    case TriangleMesh::kCeiling:
      return "ceiling";
    case TriangleMesh::kWall:
      return "wall";
    case TriangleMesh::kObstacle:
      return "obstacle";
  }
  return "surface";
}

TextureClass wall_texture(const ExtrudeConfig& config, const geometry::Point2& midpoint) {
  for (const TextureZone& zone : config.texture_zones)
    if (zone.box.contains(midpoint)) return zone.texture;
  return config.wall_texture;
}

// A horizontal cap at height z; `up` chooses the normal direction.
void add_cap(TriangleMesh& mesh, const geometry::PolygonWithHoles& polygon, double z, bool up,
             TextureClass texture, TriangleMesh::SurfaceKind surface) {
  const geometry::PlanarTriangulation t = geometry::triangulate(polygon);
  const std::size_t base = mesh.vertices.size();
  for (const auto& v : t.vertices) mesh.add_vertex({v.x(), v.y(), z});
  for (const auto& tri : t.triangles) {
    if (up)
      mesh.add_triangle(base + tri[0], base + tri[1], base + tri[2], texture, surface);
    else
      mesh.add_triangle(base + tri[0], base + tri[2], base + tri[1], texture, surface);
  }
}

// Vertical quad over edge p->q from z0 to z1, facing left of p->q when
// `face_left`, else right.
void add_wall(TriangleMesh& mesh, const geometry::Point2& p, const geometry::Point2& q, double z0,
              double z1, bool face_left, TextureClass texture, TriangleMesh::SurfaceKind surface) {
  const std::size_t a = mesh.add_vertex({p.x(), p.y(), z0});
  const std::size_t b = mesh.add_vertex({q.x(), q.y(), z0});
  const std::size_t c = mesh.add_vertex({q.x(), q.y(), z1});
  const std::size_t d = mesh.add_vertex({p.x(), p.y(), z1});
  // (a, b, c) has the normal to the right of p->q (cross product of (q-p, 0) and (q-p, h)).
  if (face_left) {
    mesh.add_triangle(a, c, b, texture, surface);
    mesh.add_triangle(a, d, c, texture, surface);
  } else {
    mesh.add_triangle(a, b, c, texture, surface);
    mesh.add_triangle(a, c, d, texture, surface);
  }
}

}  // namespace

TriangleMesh extrude(const Plan& plan, const ExtrudeConfig& config) {
  TriangleMesh mesh;
  if (config.floor) add_cap(mesh, plan.free, 0.0, true, config.floor_texture, TriangleMesh::kFloor);
  if (config.ceiling)
    add_cap(mesh, plan.free, config.wall_height_m, false, config.ceiling_texture,
            TriangleMesh::kCeiling);
  // Outer CCW and holes CW both have the free space on their left.
  for (const geometry::Segment2& s : geometry::boundary_segments(plan.free))
    add_wall(mesh, s.a, s.b, 0.0, config.wall_height_m, true,
             wall_texture(config, 0.5 * (s.a + s.b)), TriangleMesh::kWall);
  for (const ObstacleFootprint& obstacle : plan.obstacles) {
    geometry::PolygonWithHoles footprint{obstacle.footprint, {}};
    geometry::normalize_orientation(footprint);  // CCW: the outside is on the right
    const double top = std::min(obstacle.height_m, config.wall_height_m);
    for (const geometry::Segment2& s : geometry::boundary_segments(footprint))
      add_wall(mesh, s.a, s.b, 0.0, top, false, config.obstacle_texture, TriangleMesh::kObstacle);
    add_cap(mesh, footprint, top, true, config.obstacle_texture, TriangleMesh::kObstacle);
  }
  return mesh;
}

void write_obj(const TriangleMesh& mesh, const std::string& path) {
  geometry::write_file_atomically(path, [&](std::ostream& out) {
    out << "# fpx extruded floor plan: " << mesh.vertices.size() << " vertices, "
        << mesh.triangles.size() << " triangles\n";
    out << std::setprecision(9);
    for (const auto& v : mesh.vertices)
      out << "v " << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
    int group = -1, material = -1;
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
      if (mesh.surface[i] != group) {
        group = mesh.surface[i];
        out << "g " << surface_name(mesh.surface[i]) << '\n';
        material = -1;
      }
      if (int(mesh.texture[i]) != material) {
        material = int(mesh.texture[i]);
        out << "usemtl " << to_string(mesh.texture[i]) << '\n';
      }
      const auto& t = mesh.triangles[i];
      out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
    }
  });
}

void write_ply(const TriangleMesh& mesh, const std::string& path) {
  geometry::write_file_atomically(path, [&](std::ostream& out) {
    out << "ply\nformat ascii 1.0\ncomment fpx extruded floor plan\n"
        << "comment texture: 0 textured, 1 sparse, 2 untextured; surface: 0 floor, 1 ceiling, 2 "
           "wall, 3 obstacle\n"
        << "element vertex " << mesh.vertices.size()
        << "\nproperty float x\nproperty float y\nproperty float z\n"
        << "element face " << mesh.triangles.size()
        << "\nproperty list uchar int vertex_indices\nproperty uchar texture\nproperty uchar "
           "surface\nend_header\n";
    out << std::setprecision(9);
    for (const auto& v : mesh.vertices) out << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
      const auto& t = mesh.triangles[i];
      out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << ' ' << int(mesh.texture[i]) << ' '
          << int(mesh.surface[i]) << '\n';
    }
  });
}

void write_mesh(const TriangleMesh& mesh, const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".obj")
    write_obj(mesh, path);
  else if (ext == ".ply")
    write_ply(mesh, path);
  else
    throw geometry::InputError(path, "mesh output must end in .obj or .ply");
}

}  // namespace fpx::floorplan
