#include "fpx/geometry/triangulate.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>

#include <deque>
#include <map>

namespace fpx::geometry {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
struct FaceInfo {
  int nesting = -1;  // number of boundary crossings from the infinite face
};
using Vb = CGAL::Triangulation_vertex_base_2<K>;
using Fbb = CGAL::Triangulation_face_base_with_info_2<FaceInfo, K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K, Fbb>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;

void insert_ring(Cdt& cdt, const Ring& ring) {
  const auto& p = ring.points;
  for (std::size_t i = 0, n = p.size(); i < n; ++i) {
    const auto& a = p[i];
    const auto& b = p[(i + 1) % n];
    cdt.insert_constraint(K::Point_2(a.x(), a.y()), K::Point_2(b.x(), b.y()));
  }
}

// Flood fill from the infinite face: crossing a constrained edge increases the
// nesting level; odd levels are inside the polygon (inside outer, outside holes).
void mark_nesting(Cdt& cdt) {
  std::deque<std::pair<Cdt::Face_handle, int>> queue{{cdt.infinite_face(), 0}};
  while (!queue.empty()) {
    auto [start, level] = queue.front();
    queue.pop_front();
    if (start->info().nesting != -1) continue;
    std::deque<Cdt::Face_handle> region{start};
    start->info().nesting = level;
    while (!region.empty()) {
      Cdt::Face_handle f = region.front();
      region.pop_front();
      for (int i = 0; i < 3; ++i) {
        Cdt::Face_handle n = f->neighbor(i);
        if (n->info().nesting != -1) continue;
        if (cdt.is_constrained({f, i})) {
          queue.emplace_back(n, level + 1);
        } else {
          n->info().nesting = level;
          region.push_back(n);
        }
      }
    }
  }
}
}  // namespace

PlanarTriangulation triangulate(const PolygonWithHoles& polygon) {
  Cdt cdt;
  insert_ring(cdt, polygon.outer);
  for (const Ring& hole : polygon.holes) insert_ring(cdt, hole);
  mark_nesting(cdt);
  PlanarTriangulation result;
  std::map<Cdt::Vertex_handle, int> index;
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) {
    index[v] = int(result.vertices.size());
    result.vertices.emplace_back(v->point().x(), v->point().y());
  }
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
    if (f->info().nesting % 2 == 1)
      result.triangles.emplace_back(index[f->vertex(0)], index[f->vertex(1)], index[f->vertex(2)]);
  return result;
}

}  // namespace fpx::geometry
