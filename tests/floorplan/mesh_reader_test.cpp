// Mesh files in: fpx's own PLY and OBJ round-trip, foreign polygons are
// fan-triangulated, malformed files are InputErrors saying what is wrong.

#include "fpx/floorplan/mesh_reader.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <ostream>

#include "fpx/floorplan/extrude.hpp"
#include "fpx/floorplan/import.hpp"
#include "fpx/geometry/input_error.hpp"
#include "temp_path.hpp"

namespace fpx::floorplan {
namespace {

using geometry::TextureClass;

std::filesystem::path temp(const std::string& name) {
  const auto dir = fpx::test::temp_path("mesh_reader_test");
  std::filesystem::create_directories(dir);
  return dir / name;
}

class RoundTrip : public ::testing::TestWithParam<std::string> {};

TEST_P(RoundTrip, FpxOwnMeshReadsBackTheSame) {
  const EnvironmentPlan env = import_environment("warehouse");  // all four surface kinds
  const geometry::TriangleMesh mesh = extrude(env.plan, env.environment.world);
  const std::string path = temp("world." + GetParam()).string();
  write_mesh(mesh, path);
  const geometry::TriangleMesh back = read_mesh(path, TextureClass::kUntextured);
  ASSERT_EQ(back.vertices.size(), mesh.vertices.size());
  ASSERT_EQ(back.triangles.size(), mesh.triangles.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    ASSERT_LT((back.vertices[i] - mesh.vertices[i]).norm(), 1e-6);
  EXPECT_EQ(back.triangles, mesh.triangles);
  EXPECT_EQ(back.texture, mesh.texture);
  EXPECT_EQ(back.surface, mesh.surface);
}

INSTANTIATE_TEST_SUITE_P(MeshReader, RoundTrip, ::testing::Values("ply", "obj"),
                         [](const auto& info) { return info.param; });

TEST(MeshReader, ForeignPolygonsAreFanTriangulatedWithTheDefaultTexture) {
  const auto obj = temp("quad.obj");
  std::ofstream(obj) << "# a quad and a pentagon\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 1.5 0\n"
                        "vn 0 0 1\nf 1//1 2//1 3//1 4//1\nf -5 -4 -3 -1 -2\n";
  const auto m = read_mesh(obj.string(), TextureClass::kSparse);
  ASSERT_EQ(m.triangles.size(), 5u);
  EXPECT_EQ(m.triangles[1], Eigen::Vector3i(0, 2, 3));
  EXPECT_EQ(m.texture[0], TextureClass::kSparse);
  EXPECT_EQ(m.surface[0], geometry::TriangleMesh::kWall);
  const auto ply = temp("quad.ply");
  std::ofstream(ply) << "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float "
                        "y\nproperty float z\nproperty uchar red\nelement face 1\nproperty list "
                        "uchar int vertex_index\nend_header\n0 0 0 9\n1 0 0 9\n1 1 0 9\n0 1 0 9\n"
                        "4 0 1 2 3\n";
  const auto p = read_mesh(ply.string(), TextureClass::kTextured);
  ASSERT_EQ(p.triangles.size(), 2u);
  EXPECT_EQ(p.texture[1], TextureClass::kTextured);
}

struct BadMesh {
  const char* name;
  const char* file;
  const char* content;
  const char* expect;
};

// Readable in gtest's failure messages (instead of a byte dump).
void PrintTo(const BadMesh& c, std::ostream* os) { *os << c.name; }

class MalformedMesh : public ::testing::TestWithParam<BadMesh> {};

TEST_P(MalformedMesh, IsAnInputErrorSayingWhat) {
  const auto path = temp(GetParam().file);
  std::ofstream(path) << GetParam().content;
  try {
    read_mesh(path.string(), TextureClass::kTextured);
    FAIL() << "accepted";
  } catch (const geometry::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(GetParam().expect), std::string::npos) << e.what();
    EXPECT_EQ(e.file(), path.string());
  }
}

INSTANTIATE_TEST_SUITE_P(
    MeshReader, MalformedMesh,
    ::testing::Values(
        BadMesh{"obj_index_out_of_range", "a.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n",
                "line 4: face index 4 out of range"},
        BadMesh{"obj_two_vertex_face", "b.obj", "v 0 0 0\nv 1 0 0\nf 1 2\n", "at least 3"},
        BadMesh{"obj_bad_vertex", "c.obj", "v 0 zero 0\n", "line 1: a vertex needs x y z"},
        BadMesh{"obj_no_faces", "d.obj", "v 0 0 0\n", "no faces"},
        BadMesh{"ply_binary", "e.ply", "ply\nformat binary_little_endian 1.0\nend_header\n",
                "only ASCII PLY"},
        BadMesh{"ply_no_end_header", "f.ply", "ply\nformat ascii 1.0\nelement vertex 3\n",
                "no end_header"},
        BadMesh{"ply_truncated", "g.ply",
                "ply\nformat ascii 1.0\nelement vertex 3\nproperty float "
                "x\nproperty float y\nproperty float z\nend_header\n0 0 0\n1 0\n",
                "vertex 1: missing or bad values"},
        BadMesh{"ply_index_out_of_range", "h.ply",
                "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float "
                "y\nproperty float z\nelement face 1\nproperty list uchar int "
                "vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n",
                "face 0: vertex index out of range"},
        BadMesh{"ply_coordinate_a_list", "k.ply",
                "ply\nformat ascii 1.0\nelement vertex 1\nproperty list uchar float x\n"
                "property float y\nproperty float z\nend_header\n0 0 0\n",
                "vertex property x is a list, not a number"},
        BadMesh{"ply_texture_a_list", "l.ply",
                "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float "
                "y\nproperty float z\nelement face 1\nproperty list uchar int "
                "vertex_indices\nproperty list uchar uchar texture\nend_header\n0 0 0\n1 0 0\n"
                "0 1 0\n3 0 1 2 0\n",
                "face property texture is a list, not a number"},
        BadMesh{"ply_endless_empty_element", "m.ply",
                "ply\nformat ascii 1.0\nelement padding 9000000000000000000\nend_header\n",
                "no faces"},
        BadMesh{"not_a_ply", "i.ply", "solid ascii stl\n", "not a PLY file"},
        BadMesh{"other_extension", "j.stl", "solid\n", "must be .ply or .obj"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace fpx::floorplan
