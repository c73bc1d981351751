// Candidate neighbour lists of the TSP moves: the K nearest or alpha-nearest
// nodes plus the minimum spanning tree's neighbours.

#include <algorithm>
#include <limits>
#include <tuple>
#include <utility>
#include <vector>

#include "tsp_cost.hpp"

namespace fpx::coverage::detail {

namespace {

bool may_be_candidate(const TspCost& cost, std::int32_t v) {
  return v != cost.dummy() || cost.dummy_is_candidate();
}

}  // namespace

SpanningTree spanning_tree(const TspCost& cost) {
  const std::int32_t n = cost.size();
  SpanningTree tree;
  tree.parent.assign(static_cast<std::size_t>(n), kNone);
  std::vector<double> key(static_cast<std::size_t>(n), std::numeric_limits<double>::infinity());
  std::vector<char> done(static_cast<std::size_t>(n), 0);
  if (cost.has_dummy()) done[cost.dummy()] = 1;
  std::int32_t v = cost.has_dummy() && cost.dummy() == 0 ? 1 : 0;
  for (std::int32_t added = cost.has_dummy() ? 1 : 0; added < n; ++added) {
    done[v] = 1;
    tree.order.push_back(v);
    std::int32_t next = kNone;
    for (std::int32_t u = 0; u < n; ++u) {
      if (done[u]) continue;
      const double d = cost(v, u);
      if (d < key[u]) {
        key[u] = d;
        tree.parent[u] = v;
      }
      if (next == kNone || key[u] < key[next]) next = u;
    }
    if (next == kNone) break;
    v = next;
  }
  return tree;
}

// beta(i, j) = the longest edge on the tree path i..j: along the path from i
// up to the root first, then down the tree order (a parent before its child).
void alpha_row(const TspCost& cost, const SpanningTree& tree, std::int32_t i,
               std::vector<double>& beta, std::vector<std::int32_t>& mark,
               std::vector<double>& alpha) {
  beta[i] = -std::numeric_limits<double>::infinity();
  mark[i] = i;
  for (std::int32_t u = i; tree.parent[u] != kNone; u = tree.parent[u]) {
    const std::int32_t up = tree.parent[u];
    beta[up] = std::max(beta[u], cost(u, up));
    mark[up] = i;
  }
  for (std::int32_t j : tree.order) {
    if (mark[j] != i) beta[j] = std::max(beta[tree.parent[j]], cost(j, tree.parent[j]));
    alpha[j] = j == i ? 0.0 : cost(i, j) - beta[j];
  }
}

TspNeighbours candidate_neighbours(const TspCost& cost, std::size_t k_wanted, TspCandidates kind) {
  const std::int32_t n = cost.size();
  std::vector<std::int32_t> pool;
  for (std::int32_t j = 0; j < n; ++j)
    if (may_be_candidate(cost, j)) pool.push_back(j);
  const auto k_near = static_cast<std::int32_t>(std::min<std::size_t>(
      k_wanted,
      static_cast<std::size_t>(std::max<std::int32_t>(std::int32_t(pool.size()) - 1, 0))));
  const SpanningTree tree = spanning_tree(cost);
  const bool by_alpha = kind == TspCandidates::kAlphaNearest;
  std::vector<double> beta(static_cast<std::size_t>(n)), alpha(static_cast<std::size_t>(n), 0.0);
  std::vector<std::int32_t> mark(static_cast<std::size_t>(n), kNone);
  std::vector<std::vector<std::int32_t>> rows(static_cast<std::size_t>(n));
  std::vector<std::tuple<double, double, std::int32_t>> row;
  for (std::int32_t i = 0; i < n; ++i) {
    if (!may_be_candidate(cost, i)) continue;  // the dummy's edges are fixed
    // The dummy is outside the tree: its alpha stays 0 (its edges cost 0).
    const bool row_by_alpha = by_alpha && i != cost.dummy();
    if (row_by_alpha) alpha_row(cost, tree, i, beta, mark, alpha);
    row.clear();
    for (std::int32_t j : pool)
      if (j != i)
        row.emplace_back(row_by_alpha && j != cost.dummy() ? alpha[j] : 0.0, cost(i, j), j);
    std::partial_sort(row.begin(), row.begin() + k_near, row.end());
    for (std::int32_t r = 0; r < k_near; ++r) rows[i].push_back(std::get<2>(row[r]));
  }
  // Tree neighbours not yet listed, at most kMstExtra per node.
  std::vector<std::int32_t> extra(static_cast<std::size_t>(n), 0);
  const auto& parent = tree.parent;
  auto add = [&](std::int32_t a, std::int32_t b) {
    if (extra[a] == kMstExtra || std::find(rows[a].begin(), rows[a].end(), b) != rows[a].end())
      return;
    rows[a].push_back(b);
    ++extra[a];
  };
  for (std::int32_t v = 0; v < n; ++v)
    if (parent[v] != kNone) {
      add(v, parent[v]);
      add(parent[v], v);
    }
  TspNeighbours result;
  result.k = k_near + kMstExtra;
  result.list.assign(std::size_t(n) * result.k, kNone);
  for (std::int32_t i = 0; i < n; ++i) {
    auto& r = rows[i];
    // Nearest first; ties by index so the order is the same everywhere.
    std::sort(r.begin(), r.end(), [&](std::int32_t a, std::int32_t b) {
      const double da = cost(i, a), db = cost(i, b);
      return da != db ? da < db : a < b;
    });
    std::copy(r.begin(), r.end(), result.list.begin() + std::ptrdiff_t(i) * result.k);
  }
  result.distance.assign(result.list.size(), 0.0);
  for (std::size_t e = 0; e < result.list.size(); ++e)
    if (result.list[e] != kNone)
      result.distance[e] =
          cost(static_cast<std::int32_t>(e / std::size_t(result.k)), result.list[e]);
  return result;
}

}  // namespace fpx::coverage::detail
