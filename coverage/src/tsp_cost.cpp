#include "tsp_cost.hpp"

#include <algorithm>
#include <array>
#include <numeric>
#include <stdexcept>
#include <utility>

namespace fpx::coverage::detail {

TspCost::TspCost(const TspDistances& distances, std::int32_t start, std::int32_t end,
                 std::size_t dense_max_nodes)
    : distances_(&distances), start_(start), end_(end) {
  const auto n_real = static_cast<std::int32_t>(distances.size());
  n_ = n_real;
  if (start != kNone) {
    dummy_ = n_real;
    n_ = n_real + 1;
  }
  if (static_cast<std::size_t>(n_) <= dense_max_nodes) {
    const auto n = static_cast<std::size_t>(n_);
    dense_.assign(n * n, 0.0);
    for (std::int32_t i = 0; i < n_; ++i)
      for (std::int32_t j = i + 1; j < n_; ++j) {
        const double d = evaluate(i, j);
        dense_[std::size_t(i) * n + j] = d;
        dense_[std::size_t(j) * n + i] = d;
      }
  }
}

double TspCost::evaluate(std::int32_t i, std::int32_t j) const {
  if (i == j) return 0.0;
  // The dummy's edges cost nothing; with a fixed end only its two fixed edges
  // can ever be in the tour, so the value of the others does not matter.
  if (i == dummy_ || j == dummy_) return 0.0;
  return (*distances_)(static_cast<std::size_t>(i), static_cast<std::size_t>(j));
}

namespace {

struct DisjointSets {
  std::vector<std::int32_t> parent;
  explicit DisjointSets(std::int32_t n) : parent(static_cast<std::size_t>(n)) {
    std::iota(parent.begin(), parent.end(), 0);
  }
  std::int32_t find(std::int32_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  }
  bool unite(std::int32_t a, std::int32_t b) {
    a = find(a);
    b = find(b);
    if (a == b) return false;
    parent[a] = b;
    return true;
  }
};

}  // namespace

std::vector<std::int32_t> greedy_edge_tour(const TspCost& cost, const TspNeighbours& neighbours) {
  const std::int32_t n = cost.size();
  if (n <= 3) {
    std::vector<std::int32_t> order(static_cast<std::size_t>(n));
    std::iota(order.begin(), order.end(), 0);
    return order;
  }
  std::vector<std::array<std::int32_t, 2>> adj(static_cast<std::size_t>(n), {kNone, kNone});
  DisjointSets sets(n);
  auto degree = [&](std::int32_t v) { return (adj[v][0] != kNone) + (adj[v][1] != kNone); };
  auto link = [&](std::int32_t a, std::int32_t b) {
    adj[a][adj[a][0] == kNone ? 0 : 1] = b;
    adj[b][adj[b][0] == kNone ? 0 : 1] = a;
    sets.unite(a, b);
  };
  std::int32_t links = 0;
  if (cost.has_dummy()) {
    link(cost.dummy(), cost.start());
    ++links;
    if (cost.end() != kNone) {
      link(cost.dummy(), cost.end());
      ++links;
    }
  }
  // Candidate edges from the neighbour lists, shortest first (ties by index
  // so the order does not depend on the sort implementation).
  struct Edge {
    double d;
    std::int32_t a, b;
  };
  std::vector<Edge> edges;
  for (std::int32_t i = 0; i < n; ++i)
    for (const std::int32_t* p = neighbours.begin(i); p != neighbours.end(i); ++p)
      if (*p != kNone) edges.push_back({cost(i, *p), std::min(i, *p), std::max(i, *p)});
  std::sort(edges.begin(), edges.end(), [](const Edge& x, const Edge& y) {
    if (x.d != y.d) return x.d < y.d;
    if (x.a != y.a) return x.a < y.a;
    return x.b < y.b;
  });
  edges.erase(std::unique(edges.begin(), edges.end(),
                          [](const Edge& x, const Edge& y) { return x.a == y.a && x.b == y.b; }),
              edges.end());
  for (const Edge& e : edges) {
    if (links == n - 1) break;
    if (degree(e.a) == 2 || degree(e.b) == 2) continue;
    if (cost.has_dummy() && (e.a == cost.dummy() || e.b == cost.dummy())) continue;
    if (sets.find(e.a) == sets.find(e.b)) continue;
    link(e.a, e.b);
    ++links;
  }
  // Join the fragments: from the current fragment's far end go to the nearest
  // free endpoint of another fragment. The dummy (degree 2 or, with a free end,
  // an endpoint) is treated like any endpoint.
  std::vector<char> used(static_cast<std::size_t>(n), 0);
  auto walk_to_end = [&](std::int32_t from) {
    // Marks the fragment containing endpoint `from` and returns its other end.
    std::int32_t prev = kNone, cur = from;
    used[cur] = 1;
    while (true) {
      std::int32_t next = adj[cur][0] != prev ? adj[cur][0] : adj[cur][1];
      if (next == kNone || next == prev || used[next]) return cur;
      prev = cur;
      cur = next;
      used[cur] = 1;
    }
  };
  std::vector<std::int32_t> endpoints;
  for (std::int32_t v = 0; v < n; ++v)
    if (degree(v) < 2) endpoints.push_back(v);
  if (!endpoints.empty()) {
    std::int32_t first = endpoints.front();
    std::int32_t tail = walk_to_end(first);
    while (links < n - 1) {
      std::int32_t best = kNone;
      double best_d = 0.0;
      for (std::int32_t v : endpoints) {
        if (used[v]) continue;
        const double d = cost(tail, v);
        if (best == kNone || d < best_d) {
          best = v;
          best_d = d;
        }
      }
      link(tail, best);
      ++links;
      tail = walk_to_end(best);
    }
    link(tail, first);
  }
  // Read the cycle off the adjacency.
  std::vector<std::int32_t> order;
  order.reserve(static_cast<std::size_t>(n));
  std::int32_t prev = kNone, cur = 0;
  for (std::int32_t i = 0; i < n; ++i) {
    order.push_back(cur);
    const std::int32_t next = adj[cur][0] != prev ? adj[cur][0] : adj[cur][1];
    prev = cur;
    cur = next;
  }
  return order;
}

}  // namespace fpx::coverage::detail
