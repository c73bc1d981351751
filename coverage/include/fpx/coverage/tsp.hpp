#pragma once
// Symmetric travelling-salesman solver: closed tours and open paths with a
// fixed start (and optionally a fixed end).
//
// Method: greedy-edge construction, then iterated local search (Martin, Otto
// & Felten 1991; Johnson & McGeoch 1997). The local search is a
// Lin-Kernighan-style variable-depth search (Lin & Kernighan 1973) made of
// 2-opt flips, plus Or-opt (Or 1976: segments of 1..3 nodes, both
// orientations), over candidate lists (the K alpha-nearest nodes of
// Helsgaun 2000, from the minimum spanning tree without node penalties, plus
// the node's tree neighbours) with don't-look bits (a queue of active
// nodes). It is perturbed by double-bridge kicks, most of them local (three
// short consecutive segments B C D become D C B), some global: only the
// kick's endpoints are re-activated, so a kick and its repair cost far less
// than a pass over the tour, and a kick whose re-optimized tour is longer is
// undone. All randomness comes from a std::mt19937_64 seeded with
// TspConfig::seed and drawn through fpx/geometry/portable_random.hpp, so with
// time_limit_s == 0 the result is the same on every machine.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "fpx/geometry/polygon.hpp"

namespace fpx::coverage {

/// Symmetric distances between nodes 0..size()-1, from coordinates, a dense
/// matrix or any callable. Cheap to copy (the data is shared).
class TspDistances {
 public:
  using Function = std::function<double(std::size_t, std::size_t)>;

  /// Euclidean distances between points [m].
  static TspDistances euclidean(std::vector<geometry::Point2> points);
  /// Row-major symmetric n x n matrix, d(i, j) = m[i * n + j].
  static TspDistances matrix(std::size_t n, std::vector<double> row_major);
  /// Integer row-major n x n matrix (e.g. TSPLIB EXPLICIT weights).
  static TspDistances matrix(std::size_t n, const std::vector<std::int64_t>& row_major);
  /// Any symmetric callable d(i, j) >= 0 with d(i, i) == 0.
  static TspDistances function(std::size_t n, Function d);

  std::size_t size() const { return n_; }
  double operator()(std::size_t i, std::size_t j) const { return d_(i, j); }

 private:
  TspDistances(std::size_t n, Function d) : n_(n), d_(std::move(d)) {}
  std::size_t n_ = 0;
  Function d_;
};

/// How the candidate neighbours of the moves are chosen.
enum class TspCandidates {
  kNearest,       ///< the nearest nodes
  kAlphaNearest,  ///< least alpha-nearness (Helsgaun 2000, no node penalties), then nearest
};

struct TspConfig {
  /// Number of double-bridge kicks of the iterated local search [count]. This is
  /// the deterministic stopping rule; 0 runs the local search only. The default
  /// takes well under a second for a few hundred nodes (bench/results/tsp.md).
  std::uint64_t max_iterations = 50000;
  /// Wall-clock limit of the whole solve [s]; 0 = none. When > 0 the run stops at
  /// whichever limit comes first, so results then depend on the machine.
  double time_limit_s = 0.0;
  /// Seed of the std::mt19937_64 that draws the kicks [-].
  std::uint64_t seed = 1;
  /// Candidate neighbours per node for the moves [count], >= 1; each node's
  /// minimum-spanning-tree neighbours are added to them. The lists are found
  /// exactly with n^2 distance evaluations (fine up to ~20000 nodes).
  std::size_t neighbours = 10;
  /// Which nodes are the candidates.
  TspCandidates candidates = TspCandidates::kAlphaNearest;
  /// Deepest Lin-Kernighan move: flips in one improving sequence [count], >= 1.
  std::size_t lk_max_depth = 20;
  /// Alternatives for the first flip of a Lin-Kernighan move before it gives
  /// up on a node [count], 1..8 (deeper flips take the best candidate only).
  std::size_t lk_breadth = 5;
  /// Longest segment moved by Or-opt [nodes], >= 1.
  std::size_t or_opt_max_segment = 3;
  /// Longest of the three consecutive segments a local double-bridge kick
  /// exchanges [nodes], >= 1.
  std::size_t kick_max_segment = 50;
  /// One kick in this many, drawn at random, cuts the tour at four random
  /// positions instead of three short segments [count]; 0 = never.
  std::size_t global_kick_one_in = 8;
  /// Up to this many nodes the distances are cached in a dense matrix
  /// (8 (n+1)^2 bytes); above it the callable is evaluated on demand [nodes].
  std::size_t dense_matrix_max_nodes = 5000;

  /// Throws std::invalid_argument naming the first field out of range.
  void validate() const;
};

struct TspResult {
  /// Closed tour: every node once, starting at node 0 (the edge back is implied).
  /// Open path: every node once, from the start to the end.
  std::vector<std::size_t> order;
  /// Closed: tour length including the closing edge. Open: path length [distance units].
  double length = 0.0;
  /// Kicks performed [count].
  std::uint64_t iterations = 0;
  /// Kicks that improved the tour [count].
  std::uint64_t improvements = 0;
  /// Wall-clock time of the solve [s].
  double seconds = 0.0;
  /// True when time_limit_s stopped the run before max_iterations.
  bool stopped_by_time = false;
};

/// Shortest closed tour through all nodes (heuristic).
TspResult solve_tsp_tour(const TspDistances& distances, const TspConfig& config = {});

/// Shortest open path through all nodes that starts at `start` and, when given,
/// ends at `end` (end != start). Throws std::invalid_argument on bad indices.
TspResult solve_tsp_path(const TspDistances& distances, std::size_t start,
                         std::optional<std::size_t> end, const TspConfig& config = {});

/// Length of a closed tour (including the edge back to the first node).
double tour_length(const TspDistances& distances, const std::vector<std::size_t>& order);
/// Length of an open path (no closing edge).
double path_length(const TspDistances& distances, const std::vector<std::size_t>& order);
/// True when `order` holds each of 0..n-1 exactly once.
bool is_permutation_of_nodes(const std::vector<std::size_t>& order, std::size_t n);

}  // namespace fpx::coverage
