#pragma once
// Reduced visibility graph over the reflex vertices of a free region and
// geodesic (shortest collision-free) paths and distances inside it.

#include <cstddef>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "fpx/geometry/polygon.hpp"

namespace fpx::geometry {

struct VisibilityGraphConfig {
  // The free region is first eroded by this radius (fpx::geometry::shrink,
  // mitred corners) and paths run in the component holding the query [m].
  double robot_radius_m = 0.0;
  // Cell size of the uniform grid over boundary edges that accelerates the
  // segment tests [m]; <= 0 chooses about two edges per cell.
  double grid_cell_m = 0.0;
};

struct GeodesicPath {
  double length_m = std::numeric_limits<double>::infinity();  // +inf when unreachable [m]
  std::vector<Point2> points;  // a, bends at reflex vertices, b; empty when unreachable
  bool reachable() const { return !points.empty(); }
};

/// Nodes are the reflex vertices of the (eroded) free region: interior angle
/// > 180 deg seen from free space, i.e. reflex corners of the outer ring and
/// convex corners of holes. Two nodes are joined when the segment between them
/// lies in the closed free region (exact predicates: no proper crossing of a
/// boundary edge, and every piece between boundary touches enters free space)
/// and is tangent to the boundary at both ends (the line through a node does
/// not separate its two ring neighbours; other edges are never on a shortest
/// path). Edge weight = Euclidean length. Queries connect the endpoints to the
/// nodes they see and run Dijkstra. Const queries are thread-safe.
class VisibilityGraph {
 public:
  /// Throws std::invalid_argument when `free_region` is invalid (see
  /// find_polygon_problem) or the radius is negative.
  explicit VisibilityGraph(const PolygonWithHoles& free_region,
                           const VisibilityGraphConfig& config = {});
  /// The graph over regions already eroded (e.g. by fpx::geometry::shrink, so
  /// a caller that needs the eroded space too computes it once); each region is
  /// one component. Regions are not validated (as the constructor's own eroded
  /// regions); they must be disjoint and oriented (outer CCW, holes CW).
  static VisibilityGraph over_regions(std::vector<PolygonWithHoles> regions,
                                      double grid_cell_m = 0.0);
  ~VisibilityGraph();
  VisibilityGraph(VisibilityGraph&&) noexcept;
  VisibilityGraph& operator=(VisibilityGraph&&) noexcept;

  /// Shortest path from a to b in the closed free region; unreachable (length
  /// +inf, no points) when a or b lies outside it or they are in different
  /// components. Cost: O(n) segment tests to link a and b, then Dijkstra.
  GeodesicPath shortest_path(const Point2& a, const Point2& b) const;

  /// Geodesic distances from `a` to every target (+inf when unreachable), with
  /// one Dijkstra from a; each target costs O(n) segment tests to link.
  std::vector<double> distances_from(const Point2& a, const std::vector<Point2>& targets) const;

  /// Geodesic distances between all `points`, row-major n x n, symmetric, +inf
  /// between points in different components or outside every component. Each
  /// point is linked to the nodes once and one Dijkstra runs per point, so the
  /// cost is n (linking + Dijkstra) + n^2 / 2 direct segment tests + n^2 link scans.
  std::vector<double> distance_matrix(const std::vector<Point2>& points) const;

  /// Index in regions() of the component holding p (closed), or -1.
  std::ptrdiff_t component_of(const Point2& p) const;

  /// Exact: the closed segment [a, b] lies in one component of the free region.
  bool visible(const Point2& a, const Point2& b) const;

  /// Node positions (all components) and undirected edges as node index pairs.
  const std::vector<Point2>& nodes() const;
  std::vector<std::pair<std::size_t, std::size_t>> edges() const;
  std::size_t edge_count() const;

  /// The free components the graph works on (the eroded region when
  /// robot_radius_m > 0, else the input region).
  const std::vector<PolygonWithHoles>& regions() const;

 private:
  struct Impl;
  VisibilityGraph();
  std::unique_ptr<Impl> impl_;
};

}  // namespace fpx::geometry
