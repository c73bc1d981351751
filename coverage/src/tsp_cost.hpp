#pragma once
// Internal to the TSP solver: the cost the local search sees. It wraps the
// user's distances and adds an optional dummy node that turns an open path
// into a closed tour: the dummy is joined to the start (and the end, if fixed)
// by zero-cost edges that no move may remove ("fixed edges"). With a free end
// the dummy is 0 away from every node, so the node next to it on its other
// side is where the path ends.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "fpx/coverage/tsp.hpp"

namespace fpx::coverage::detail {

inline constexpr std::int32_t kNone = -1;

class TspCost {
 public:
  /// `start`/`end` == kNone: closed tour, no dummy. `start` set: one dummy node
  /// with index distances.size(); `end` may stay kNone (free end).
  TspCost(const TspDistances& distances, std::int32_t start, std::int32_t end,
          std::size_t dense_max_nodes);

  /// Nodes including the dummy.
  std::int32_t size() const { return n_; }
  std::int32_t dummy() const { return dummy_; }
  bool has_dummy() const { return dummy_ != kNone; }
  std::int32_t start() const { return start_; }
  std::int32_t end() const { return end_; }

  double operator()(std::int32_t i, std::int32_t j) const {
    if (!dense_.empty()) return dense_[static_cast<std::size_t>(i) * n_ + j];
    return evaluate(i, j);
  }

  /// True for the dummy's edges that must stay in the tour.
  bool fixed(std::int32_t a, std::int32_t b) const {
    if (dummy_ == kNone) return false;
    if (a == dummy_) return b == start_ || b == end_;
    if (b == dummy_) return a == start_ || a == end_;
    return false;
  }

  /// Whether the dummy may appear in other nodes' candidate lists.
  bool dummy_is_candidate() const { return dummy_ != kNone && end_ == kNone; }

 private:
  double evaluate(std::int32_t i, std::int32_t j) const;

  const TspDistances* distances_;
  std::int32_t n_ = 0;
  std::int32_t dummy_ = kNone;
  std::int32_t start_ = kNone;
  std::int32_t end_ = kNone;
  std::vector<double> dense_;
};

/// Candidates of every node, nearest first (row i at i * k, padded with
/// kNone), and their distances (the moves read them most).
struct TspNeighbours {
  std::int32_t k = 0;
  std::vector<std::int32_t> list;
  std::vector<double> distance;
  const std::int32_t* begin(std::int32_t i) const { return list.data() + std::size_t(i) * k; }
  const std::int32_t* end(std::int32_t i) const { return begin(i) + k; }
  /// d(i, *it) for an iterator `it` into row i.
  double distance_at(const std::int32_t* it) const {
    return distance[std::size_t(it - list.data())];
  }
};

/// A minimum spanning tree of the real nodes (the dummy left out: its edges
/// cost nothing or are fixed), by Prim's algorithm on the complete graph
/// [O(n^2)]: each node's parent (kNone at the root and the dummy) and the
/// nodes in the order they joined (every parent before its children).
struct SpanningTree {
  std::vector<std::int32_t> parent;
  std::vector<std::int32_t> order;
};
SpanningTree spanning_tree(const TspCost& cost);

/// Alpha-nearness of every real node j to the real node i (Helsgaun 2000,
/// without the subgradient's node penalties) into alpha[j]: alpha(i, j) =
/// d(i, j) - beta(i, j), beta the longest edge on the tree path between i and
/// j, i.e. how much longer the minimum spanning tree gets when it must contain
/// the edge (i, j); 0 for tree edges [O(n)]. `beta` and `mark` are scratch of
/// size() entries, `mark` initially kNone.
void alpha_row(const TspCost& cost, const SpanningTree& tree, std::int32_t i,
               std::vector<double>& beta, std::vector<std::int32_t>& mark,
               std::vector<double>& alpha);

/// Candidate lists: the k nearest (or least alpha-near, ties nearest first)
/// nodes plus up to kMstExtra neighbours in a minimum spanning tree (the
/// edges a 1-tree bound deems best, which join clusters that
/// nearest-neighbour lists miss), each row nearest first (the moves stop at
/// the first candidate too far to gain).
inline constexpr std::int32_t kMstExtra = 3;
TspNeighbours candidate_neighbours(const TspCost& cost, std::size_t k, TspCandidates kind);

/// Greedy-edge tour (shortest candidate edges first, fragments then joined
/// nearest-endpoint-first). Contains the cost's fixed edges.
std::vector<std::int32_t> greedy_edge_tour(const TspCost& cost, const TspNeighbours& neighbours);

}  // namespace fpx::coverage::detail
