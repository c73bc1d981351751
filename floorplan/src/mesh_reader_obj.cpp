// Wavefront OBJ: `v x y z`, `f i j k ...` (i, i/t, i/t/n, i//n, negative =
// relative), `g <surface>` and `usemtl <texture>` as fpx writes them.

#include <cmath>
#include <fstream>
#include <sstream>

#include "fpx/floorplan/mesh_reader.hpp"
#include "fpx/geometry/input_error.hpp"

namespace fpx::floorplan {

namespace {

using geometry::InputError;
using geometry::TextureClass;
using geometry::TriangleMesh;

struct ObjState {
  const std::string& path;
  TextureClass texture;
  TriangleMesh::SurfaceKind surface = TriangleMesh::kWall;
  std::size_t line = 0;

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(path, "line " + std::to_string(line) + ": " + what);
  }
};

// "7", "7/2", "7/2/3", "7//3" or negative (relative to the end) -> 0-based.
std::size_t vertex_index(const std::string& token, std::size_t vertices, const ObjState& s) {
  long long i = 0;
  std::size_t used = 0;
  try {
    i = std::stoll(token.substr(0, token.find('/')), &used);
  } catch (const std::exception&) {
    s.fail("bad face index '" + token + "'");
  }
  if (i < 0) i += static_cast<long long>(vertices) + 1;
  if (i < 1 || i > static_cast<long long>(vertices))
    s.fail("face index " + token + " out of range (" + std::to_string(vertices) + " vertices)");
  return static_cast<std::size_t>(i - 1);
}

void vertex(std::istringstream& in, TriangleMesh& mesh, const ObjState& s) {
  double x, y, z;
  if (!(in >> x >> y >> z)) s.fail("a vertex needs x y z");
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) s.fail("non-finite vertex");
  mesh.add_vertex({x, y, z});
}

void face(std::istringstream& in, TriangleMesh& mesh, const ObjState& s) {
  std::vector<std::size_t> v;
  for (std::string token; in >> token;) v.push_back(vertex_index(token, mesh.vertices.size(), s));
  if (v.size() < 3) s.fail("a face needs at least 3 vertices");
  for (std::size_t k = 1; k + 1 < v.size(); ++k)  // fan from the first vertex
    mesh.add_triangle(v[0], v[k], v[k + 1], s.texture, s.surface);
}

void group(std::istringstream& in, ObjState& s) {
  std::string name;
  in >> name;
  if (name == "floor")
    s.surface = TriangleMesh::kFloor;
  else if (name == "ceiling")
    s.surface = TriangleMesh::kCeiling;
  else if (name == "obstacle")
    s.surface = TriangleMesh::kObstacle;
  else
    s.surface = TriangleMesh::kWall;
}

void material(std::istringstream& in, ObjState& s, TextureClass fallback) {
  std::string name;
  in >> name;
  if (name == "textured")
    s.texture = TextureClass::kTextured;
  else if (name == "sparse")
    s.texture = TextureClass::kSparse;
  else if (name == "untextured")
    s.texture = TextureClass::kUntextured;
  else
    s.texture = fallback;
}

}  // namespace

TriangleMesh read_obj(const std::string& path, TextureClass default_texture) {
  std::ifstream file(path);
  if (!file) throw InputError(path, "cannot open the mesh file");
  TriangleMesh mesh;
  ObjState s{path, default_texture};
  for (std::string text; std::getline(file, text);) {
    ++s.line;
    std::istringstream in(text);
    std::string key;
    if (!(in >> key) || key[0] == '#') continue;
    if (key == "v")
      vertex(in, mesh, s);
    else if (key == "f")
      face(in, mesh, s);
    else if (key == "g")
      group(in, s);
    else if (key == "usemtl")
      material(in, s, default_texture);
    // vn, vt, o, s, mtllib, l, p: not geometry a ray can hit.
  }
  if (mesh.triangles.empty()) throw InputError(path, "the mesh has no faces");
  return mesh;
}

}  // namespace fpx::floorplan
