#pragma once
// Internal (not installed): a uniform-grid index over the boundary edges of a
// polygon with holes that answers exact point-in-region and segment-in-region
// queries. Shared by visibility.cpp and visibility_graph.cpp.
//
// Every decision is an exact predicate (CGAL Epick orientation on the stored
// doubles, no constructions); the grid only selects candidate edges and is
// made conservative by visiting one extra column on each side of a segment.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cstdint>
#include <vector>

#include "fpx/geometry/polygon.hpp"

namespace fpx::geometry::detail {

using EpickKernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using EpickPoint = EpickKernel::Point_2;

/// A ring vertex with its ring neighbours; rings are oriented so that the free
/// region lies to the left of prev -> p -> next (outer CCW, holes CW).
struct BoundaryVertex {
  EpickPoint p;
  EpickPoint prev;
  EpickPoint next;
  bool reflex = false;  // interior angle > 180 deg as seen from the free region
};

class BoundaryIndex {
 public:
  /// `region` must be a valid polygon with holes (outer CCW, holes CW).
  /// cell_m <= 0 picks a cell size with about two edges per cell.
  explicit BoundaryIndex(const PolygonWithHoles& region, double cell_m = 0.0);

  /// Exact: p lies in the closed region (boundary included).
  bool contains(const Point2& p) const;
  /// Exact: the closed segment [a, b] lies in the closed region.
  bool visible(const Point2& a, const Point2& b) const;
  /// Exact: [a, b] lies in the closed region, given that a does.
  bool segment_clear_from(const Point2& a, const Point2& b) const;
  /// The line through vertex `vertex` and `other` does not separate the
  /// vertex's two ring neighbours (a taut path may bend there).
  bool tangent_at(std::size_t vertex, const Point2& other) const;

  const std::vector<BoundaryVertex>& vertices() const { return vertices_; }
  std::size_t edge_count() const { return edges_.size(); }

 private:
  struct Edge {
    EpickPoint p;
    EpickPoint q;
    std::uint32_t vertex;  // index of p in vertices_
  };

  // Calls visit(cell) for grid cells covering segment [a, b] (plus `pad`
  // columns each side), ordered from a towards b; stops early and returns
  // false as soon as visit returns false.
  template <class Visit>
  bool for_each_cell(const Point2& a, const Point2& b, int pad, Visit&& visit) const;
  int column(double x) const;
  int row(double y) const;
  bool vertex_cone_contains(const BoundaryVertex& v, const EpickPoint& target) const;

  std::vector<BoundaryVertex> vertices_;
  std::vector<Edge> edges_;
  double min_x_ = 0.0;
  double min_y_ = 0.0;
  double cell_ = 1.0;
  int nx_ = 1;
  int ny_ = 1;
  std::vector<std::uint32_t>
      cell_start_;  // CSR: edges of cell c in cell_edges_[start[c], start[c+1])
  std::vector<std::uint32_t> cell_edges_;
  std::vector<std::uint32_t> row_start_;  // CSR: edges whose y-span meets row r (each once)
  std::vector<std::uint32_t> row_edges_;
};

}  // namespace fpx::geometry::detail
