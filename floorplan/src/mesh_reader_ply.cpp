// ASCII PLY: a header of elements with (list) properties, then one line per
// element row. Only `vertex` (x, y, z) and `face` (a vertex index list, and
// fpx's optional uchar `texture` and `surface`) are used; other elements and
// properties are read and ignored.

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

struct Property {
  std::string name;
  bool list = false;
};

struct Element {
  std::string name;
  std::size_t count = 0;
  std::vector<Property> properties;
};

std::vector<Element> read_header(std::istream& in, const std::string& path) {
  std::string line;
  if (!std::getline(in, line) || line.rfind("ply", 0) != 0)
    throw InputError(path, "not a PLY file (no 'ply' magic)");
  std::vector<Element> elements;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string key;
    s >> key;
    if (key == "end_header") return elements;
    if (key == "format") {
      std::string format;
      s >> format;
      if (format != "ascii") throw InputError(path, "only ASCII PLY is supported, not " + format);
    } else if (key == "element") {
      Element e;
      long long count = -1;
      if (!(s >> e.name >> count) || count < 0) throw InputError(path, "bad element line: " + line);
      e.count = static_cast<std::size_t>(count);
      elements.push_back(e);
    } else if (key == "property") {
      if (elements.empty()) throw InputError(path, "property before any element");
      Property p;
      std::string type, a, b;
      s >> type;
      p.list = type == "list";
      if (p.list) s >> a >> b;
      if (!(s >> p.name)) throw InputError(path, "bad property line: " + line);
      elements.back().properties.push_back(p);
    }
  }
  throw InputError(path, "the PLY header has no end_header");
}

// One element row: every property's values (a list's count first).
std::vector<std::vector<double>> read_row(std::istream& in, const Element& e, std::size_t row,
                                          const std::string& path) {
  std::vector<std::vector<double>> values;
  const auto fail = [&] {
    throw InputError(path, e.name + " " + std::to_string(row) + ": missing or bad values");
  };
  for (const Property& p : e.properties) {
    double v = 0.0;
    if (!(in >> v) || !std::isfinite(v)) fail();
    if (!p.list) {
      values.push_back({v});
      continue;
    }
    if (v < 0 || v != std::floor(v) || v > 1e6) fail();
    std::vector<double> list(static_cast<std::size_t>(v));
    for (double& x : list)
      if (!(in >> x) || !std::isfinite(x)) fail();
    values.push_back(std::move(list));
  }
  return values;
}

int find(const Element& e, const std::string& name) {
  for (std::size_t k = 0; k < e.properties.size(); ++k)
    if (e.properties[k].name == name) return static_cast<int>(k);
  return -1;
}

// The index of a scalar (not list) property, or -1 when the element has none by that name.
int find_scalar(const Element& e, const std::string& name, const std::string& path) {
  const int k = find(e, name);
  if (k >= 0 && e.properties[k].list)
    throw InputError(path, e.name + " property " + name + " is a list, not a number");
  return k;
}

void add_vertices(std::istream& in, const Element& e, TriangleMesh& mesh, const std::string& path) {
  const int x = find_scalar(e, "x", path), y = find_scalar(e, "y", path),
            z = find_scalar(e, "z", path);
  if (x < 0 || y < 0 || z < 0) throw InputError(path, "vertex element without x, y, z");
  for (std::size_t i = 0; i < e.count; ++i) {
    const auto v = read_row(in, e, i, path);
    mesh.add_vertex({v[x][0], v[y][0], v[z][0]});
  }
}

void add_faces(std::istream& in, const Element& e, TriangleMesh& mesh, TextureClass fallback,
               const std::string& path) {
  int list = find(e, "vertex_indices");
  if (list < 0) list = find(e, "vertex_index");
  if (list < 0 || !e.properties[list].list)
    throw InputError(path, "face element without a vertex_indices list");
  const int texture = find_scalar(e, "texture", path), surface = find_scalar(e, "surface", path);
  for (std::size_t i = 0; i < e.count; ++i) {
    const auto row = read_row(in, e, i, path);
    const auto& idx = row[list];
    const std::string where = "face " + std::to_string(i) + ": ";
    if (idx.size() < 3) throw InputError(path, where + "fewer than 3 vertices");
    for (double k : idx)
      if (k < 0 || k >= double(mesh.vertices.size()) || k != std::floor(k))
        throw InputError(path, where + "vertex index out of range");
    const double t = texture >= 0 ? row[texture][0] : double(fallback);
    const double s = surface >= 0 ? row[surface][0] : double(TriangleMesh::kWall);
    if (t != std::floor(t) || t < 0 || t > 2) throw InputError(path, where + "texture not 0-2");
    if (s != std::floor(s) || s < 0 || s > 3) throw InputError(path, where + "surface not 0-3");
    for (std::size_t k = 1; k + 1 < idx.size(); ++k)  // fan from the first vertex
      mesh.add_triangle(std::size_t(idx[0]), std::size_t(idx[k]), std::size_t(idx[k + 1]),
                        TextureClass(int(t)), TriangleMesh::SurfaceKind(int(s)));
  }
}

}  // namespace

TriangleMesh read_ply(const std::string& path, TextureClass default_texture) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot open the mesh file");
  const std::vector<Element> elements = read_header(in, path);
  TriangleMesh mesh;
  for (const Element& e : elements) {
    if (e.name == "vertex")
      add_vertices(in, e, mesh, path);
    else if (e.name == "face")
      add_faces(in, e, mesh, default_texture, path);
    else if (!e.properties.empty())  // rows without properties hold nothing to skip
      for (std::size_t i = 0; i < e.count; ++i) read_row(in, e, i, path);
  }
  if (mesh.triangles.empty()) throw InputError(path, "the mesh has no faces");
  return mesh;
}

}  // namespace fpx::floorplan
