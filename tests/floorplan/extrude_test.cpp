#include "fpx/floorplan/extrude.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>

#include "fpx/geometry/triangulate.hpp"
#include "temp_path.hpp"

namespace fpx::floorplan {
namespace {

Plan room_with_pillar() {
  Plan plan;
  plan.free.outer.points = {{0, 0}, {6, 0}, {6, 4}, {0, 4}};
  plan.free.holes.push_back({{{2, 1}, {2, 2}, {3, 2}, {3, 1}}});  // CW
  plan.obstacles.push_back({{{{4, 1}, {5, 1}, {5, 3}, {4, 3}}}, 2.0, "shelf"});
  return plan;
}

TEST(Triangulate, CoversExactlyThePolygon) {
  const Plan plan = room_with_pillar();
  const auto t = geometry::triangulate(plan.free);
  double area = 0.0;
  for (const auto& tri : t.triangles) {
    const auto& a = t.vertices[tri[0]];
    const auto& b = t.vertices[tri[1]];
    const auto& c = t.vertices[tri[2]];
    const double signed2 = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    EXPECT_GT(signed2, 0.0) << "triangles are counter-clockwise";
    area += 0.5 * signed2;
  }
  EXPECT_NEAR(area, 23.0, 1e-12);
}

TEST(Extrude, AreasMatchHandComputation) {
  ExtrudeConfig config;
  config.wall_height_m = 3.0;
  const geometry::TriangleMesh mesh = extrude(room_with_pillar(), config);
  double floor = 0, ceiling = 0, wall = 0, obstacle = 0;
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const auto& t = mesh.triangles[i];
    const Eigen::Vector3d n = (mesh.vertices[t[1]] - mesh.vertices[t[0]])
                                  .cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
    const double a = 0.5 * n.norm();
    switch (mesh.surface[i]) {
      case geometry::TriangleMesh::kFloor:
        floor += a;
        EXPECT_GT(n.z(), 0.0);
        break;
      case geometry::TriangleMesh::kCeiling:
        ceiling += a;
        EXPECT_LT(n.z(), 0.0);
        break;
      case geometry::TriangleMesh::kWall:
        wall += a;
        break;
      case geometry::TriangleMesh::kObstacle:
        obstacle += a;
        break;
    }
  }
  EXPECT_NEAR(floor, 23.0, 1e-9);
  EXPECT_NEAR(ceiling, 23.0, 1e-9);
  EXPECT_NEAR(wall, (20.0 + 4.0) * 3.0, 1e-9);   // perimeters 20 m + 4 m, 3 m high
  EXPECT_NEAR(obstacle, 6.0 * 2.0 + 2.0, 1e-9);  // sides 6 m x 2 m plus a 2 m^2 top
}

TEST(Extrude, WallNormalsFaceTheFreeSpace) {
  const geometry::TriangleMesh mesh = extrude(room_with_pillar(), {});
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    if (mesh.surface[i] != geometry::TriangleMesh::kWall) continue;
    const auto& t = mesh.triangles[i];
    const Eigen::Vector3d a = mesh.vertices[t[0]], b = mesh.vertices[t[1]], c = mesh.vertices[t[2]];
    const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
    const Eigen::Vector3d centre = (a + b + c) / 3.0;
    const Eigen::Vector2d probe = centre.head<2>() + 0.01 * n.head<2>();
    // A point just in front of each wall is in the room and outside the pillar.
    const bool in_room = probe.x() > 0 && probe.x() < 6 && probe.y() > 0 && probe.y() < 4;
    const bool in_pillar = probe.x() > 2 && probe.x() < 3 && probe.y() > 1 && probe.y() < 2;
    EXPECT_TRUE(in_room && !in_pillar)
        << "wall normal points away from free space at " << centre.transpose();
  }
}

TEST(Extrude, TextureZonesAssignWallClasses) {
  ExtrudeConfig config;
  config.texture_zones.push_back(
      {Eigen::AlignedBox2d(Eigen::Vector2d(-1, -1), Eigen::Vector2d(7, 0.5)),
       geometry::TextureClass::kUntextured});
  const geometry::TriangleMesh mesh = extrude(room_with_pillar(), config);
  int untextured = 0;
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
    if (mesh.surface[i] == geometry::TriangleMesh::kWall &&
        mesh.texture[i] == geometry::TextureClass::kUntextured)
      ++untextured;
  EXPECT_EQ(untextured, 2);  // only the bottom wall's quad
}

TEST(Extrude, WritesObjAndPly) {
  const auto dir = fpx::test::temp_path("extrude_test");
  std::filesystem::create_directories(dir);
  const geometry::TriangleMesh mesh = extrude(room_with_pillar(), {});
  write_mesh(mesh, (dir / "m.obj").string());
  write_mesh(mesh, (dir / "m.ply").string());
  std::ifstream obj(dir / "m.obj");
  std::string line;
  std::size_t v = 0, f = 0;
  while (std::getline(obj, line)) {
    v += line.rfind("v ", 0) == 0;
    f += line.rfind("f ", 0) == 0;
  }
  EXPECT_EQ(v, mesh.vertices.size());
  EXPECT_EQ(f, mesh.triangles.size());
  std::ifstream ply(dir / "m.ply");
  std::getline(ply, line);
  EXPECT_EQ(line, "ply");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace fpx::floorplan
