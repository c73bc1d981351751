#include "fpx/geometry/visibility_graph.hpp"

#include <algorithm>
#include <cstdint>
#include <functional>
#include <numeric>
#include <queue>
#include <stdexcept>

#include "boundary_index.hpp"
#include "fpx/geometry/offset.hpp"
#include "fpx/geometry/validate.hpp"

namespace fpx::geometry {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Arc {
  std::uint32_t to;
  double length_m;
};

struct Link {
  std::uint32_t node;  // local node index
  double length_m;
};

Point2 to_point(const detail::EpickPoint& p) { return {p.x(), p.y()}; }

// One connected free component with its own edge index and graph.
struct Component {
  Component(const PolygonWithHoles& region, double cell_m) : index(region, cell_m) {
    const auto& vertices = index.vertices();
    for (std::uint32_t v = 0; v < vertices.size(); ++v)
      if (vertices[v].reflex) {
        node_vertex.push_back(v);
        node_point.push_back(to_point(vertices[v].p));
      }
    const std::size_t n = node_vertex.size();
    std::vector<std::vector<Arc>> adjacency(n);
    for (std::uint32_t i = 0; i < n; ++i)
      for (std::uint32_t j = i + 1; j < n; ++j) {
        const Point2& pi = node_point[i];
        const Point2& pj = node_point[j];
        // Cheap tangency tests first; the segment test walks the grid.
        if (!index.tangent_at(node_vertex[i], pj) || !index.tangent_at(node_vertex[j], pi))
          continue;
        if (!index.segment_clear_from(pi, pj)) continue;
        const double length = (pj - pi).norm();
        adjacency[i].push_back({j, length});
        adjacency[j].push_back({i, length});
      }
    arc_start.assign(n + 1, 0);
    for (std::size_t i = 0; i < n; ++i) arc_start[i + 1] = arc_start[i] + adjacency[i].size();
    arcs.reserve(arc_start[n]);
    for (const auto& list : adjacency) arcs.insert(arcs.end(), list.begin(), list.end());
  }

  // Nodes a free point p sees along a tangent (p must lie in the component).
  std::vector<Link> links(const Point2& p) const {
    std::vector<Link> result;
    for (std::uint32_t i = 0; i < node_vertex.size(); ++i) {
      const Point2& q = node_point[i];
      if (p == q) {
        result.push_back({i, 0.0});
      } else if (index.tangent_at(node_vertex[i], p) && index.segment_clear_from(p, q)) {
        result.push_back({i, (q - p).norm()});
      }
    }
    return result;
  }

  struct Search {
    std::vector<double> dist;
    std::vector<std::int64_t> parent;
    std::int64_t best_node = -1;
    double best = kInf;
  };

  // Dijkstra from the linked sources. With goal links it stops once no path
  // through an unsettled node can beat the best goal found.
  Search dijkstra(const std::vector<Link>& sources, const std::vector<double>* goal) const {
    const std::size_t n = node_vertex.size();
    Search s{std::vector<double>(n, kInf), std::vector<std::int64_t>(n, -1)};
    using Entry = std::pair<double, std::uint32_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
    for (const Link& l : sources)
      if (l.length_m < s.dist[l.node]) {
        s.dist[l.node] = l.length_m;
        queue.push({l.length_m, l.node});
      }
    while (!queue.empty()) {
      const auto [d, u] = queue.top();
      queue.pop();
      if (d > s.dist[u]) continue;
      if (goal != nullptr) {
        if (d >= s.best) break;
        if (d + (*goal)[u] < s.best) {
          s.best = d + (*goal)[u];
          s.best_node = u;
        }
      }
      for (std::size_t k = arc_start[u]; k < arc_start[u + 1]; ++k) {
        const double nd = d + arcs[k].length_m;
        if (nd < s.dist[arcs[k].to]) {
          s.dist[arcs[k].to] = nd;
          s.parent[arcs[k].to] = u;
          queue.push({nd, arcs[k].to});
        }
      }
    }
    return s;
  }

  detail::BoundaryIndex index;
  std::vector<std::uint32_t> node_vertex;  // node -> vertex of index
  std::vector<Point2> node_point;
  std::size_t node_offset = 0;  // global index of local node 0
  std::vector<std::size_t> arc_start;
  std::vector<Arc> arcs;
};

}  // namespace

struct VisibilityGraph::Impl {
  std::vector<PolygonWithHoles> regions;
  std::vector<Component> components;
  std::vector<Point2> nodes;

  const Component* find(const Point2& p) const {
    for (const Component& c : components)
      if (c.index.contains(p)) return &c;
    return nullptr;
  }

  void build(double grid_cell_m) {
    components.reserve(regions.size());
    for (const PolygonWithHoles& region : regions) {
      Component& c = components.emplace_back(region, grid_cell_m);
      c.node_offset = nodes.size();
      nodes.insert(nodes.end(), c.node_point.begin(), c.node_point.end());
    }
  }
};

VisibilityGraph::VisibilityGraph() : impl_(std::make_unique<Impl>()) {}

VisibilityGraph VisibilityGraph::over_regions(std::vector<PolygonWithHoles> regions,
                                              double grid_cell_m) {
  // Used as given, like the constructor's own eroded regions (shrink's
  // output may touch itself at a vertex, which find_polygon_problem rejects).
  VisibilityGraph graph;
  graph.impl_->regions = std::move(regions);
  graph.impl_->build(grid_cell_m);
  return graph;
}

VisibilityGraph::VisibilityGraph(const PolygonWithHoles& free_region,
                                 const VisibilityGraphConfig& config)
    : impl_(std::make_unique<Impl>()) {
  if (const auto problem = find_polygon_problem(free_region))
    throw std::invalid_argument("VisibilityGraph: invalid free region: " + *problem);
  if (!(config.robot_radius_m >= 0.0))
    throw std::invalid_argument("VisibilityGraph: robot_radius_m must be >= 0");
  impl_->regions = config.robot_radius_m > 0.0 ? shrink(free_region, config.robot_radius_m)
                                               : std::vector<PolygonWithHoles>{free_region};
  impl_->build(config.grid_cell_m);
}

VisibilityGraph::~VisibilityGraph() = default;
VisibilityGraph::VisibilityGraph(VisibilityGraph&&) noexcept = default;
VisibilityGraph& VisibilityGraph::operator=(VisibilityGraph&&) noexcept = default;

GeodesicPath VisibilityGraph::shortest_path(const Point2& a, const Point2& b) const {
  const Component* c = impl_->find(a);
  if (c == nullptr || !c->index.contains(b)) return {};
  if (c->index.segment_clear_from(a, b)) return {(b - a).norm(), {a, b}};
  std::vector<double> goal(c->node_vertex.size(), kInf);
  for (const Link& l : c->links(b)) goal[l.node] = l.length_m;
  const Component::Search s = c->dijkstra(c->links(a), &goal);
  if (s.best_node < 0) return {};
  GeodesicPath path;
  path.length_m = s.best;
  path.points.push_back(b);
  for (std::int64_t u = s.best_node; u >= 0; u = s.parent[u])
    path.points.push_back(c->node_point[u]);
  path.points.push_back(a);
  std::reverse(path.points.begin(), path.points.end());
  return path;
}

std::vector<double> VisibilityGraph::distances_from(const Point2& a,
                                                    const std::vector<Point2>& targets) const {
  std::vector<double> result(targets.size(), kInf);
  const Component* c = impl_->find(a);
  if (c == nullptr) return result;
  const Component::Search s = c->dijkstra(c->links(a), nullptr);
  // Nodes by increasing distance, so a target's scan stops at its first bound.
  std::vector<std::uint32_t> order(c->node_vertex.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](auto i, auto j) { return s.dist[i] < s.dist[j]; });
  for (std::size_t t = 0; t < targets.size(); ++t) {
    const Point2& p = targets[t];
    if (!c->index.contains(p)) continue;
    if (c->index.segment_clear_from(a, p)) {
      result[t] = (p - a).norm();
      continue;
    }
    double best = kInf;
    for (std::uint32_t i : order) {
      if (s.dist[i] >= best) break;
      const double candidate = s.dist[i] + (c->node_point[i] - p).norm();
      if (candidate >= best) continue;
      if (c->node_point[i] == p || (c->index.tangent_at(c->node_vertex[i], p) &&
                                    c->index.segment_clear_from(p, c->node_point[i])))
        best = candidate;
    }
    result[t] = best;
  }
  return result;
}

std::vector<double> VisibilityGraph::distance_matrix(const std::vector<Point2>& points) const {
  const std::size_t n = points.size();
  std::vector<double> result(n * n, kInf);
  std::vector<const Component*> component(n);
  std::vector<std::vector<Link>> links(n);
  for (std::size_t i = 0; i < n; ++i) {
    component[i] = impl_->find(points[i]);
    if (component[i] != nullptr) links[i] = component[i]->links(points[i]);
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (component[i] == nullptr) continue;
    result[i * n + i] = 0.0;
    const Component& c = *component[i];
    const std::vector<double> dist = c.dijkstra(links[i], nullptr).dist;
    for (std::size_t j = i + 1; j < n; ++j) {
      if (component[j] != &c) continue;
      double best = kInf;
      if (c.index.segment_clear_from(points[i], points[j])) {
        best = (points[j] - points[i]).norm();
      } else {
        for (const Link& l : links[j]) best = std::min(best, dist[l.node] + l.length_m);
      }
      result[i * n + j] = result[j * n + i] = best;
    }
  }
  return result;
}

std::ptrdiff_t VisibilityGraph::component_of(const Point2& p) const {
  const Component* c = impl_->find(p);
  return c == nullptr ? -1 : c - impl_->components.data();
}

bool VisibilityGraph::visible(const Point2& a, const Point2& b) const {
  const Component* c = impl_->find(a);
  return c != nullptr && c->index.visible(a, b);
}

const std::vector<Point2>& VisibilityGraph::nodes() const { return impl_->nodes; }

std::vector<std::pair<std::size_t, std::size_t>> VisibilityGraph::edges() const {
  std::vector<std::pair<std::size_t, std::size_t>> result;
  for (const Component& c : impl_->components)
    for (std::size_t u = 0; u + 1 < c.arc_start.size(); ++u)
      for (std::size_t k = c.arc_start[u]; k < c.arc_start[u + 1]; ++k)
        if (u < c.arcs[k].to) result.emplace_back(c.node_offset + u, c.node_offset + c.arcs[k].to);
  return result;
}

std::size_t VisibilityGraph::edge_count() const {
  std::size_t count = 0;
  for (const Component& c : impl_->components) count += c.arcs.size() / 2;
  return count;
}

const std::vector<PolygonWithHoles>& VisibilityGraph::regions() const { return impl_->regions; }

}  // namespace fpx::geometry
