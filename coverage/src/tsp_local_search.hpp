#pragma once
// Internal to the TSP solver: a tour stored as an array with a position
// index, changed only through segment reversals ("flips", each one logged so
// that a tentative move or a rejected kick can be rolled back), and the
// Lin-Kernighan / Or-opt local search over it.

#include <cstddef>
#include <cstdint>
#include <deque>
#include <random>
#include <utility>
#include <vector>

#include "tsp_cost.hpp"

namespace fpx::coverage::detail {

/// TspConfig's search fields, clamped to int.
struct TspSearchLimits {
  std::int32_t lk_max_depth = 10;
  std::int32_t lk_breadth = 5;
  std::int32_t or_opt_max_segment = 3;
  std::int32_t kick_max_segment = 50;
  std::int32_t global_kick_one_in = 8;
};

class TspLocalSearch {
 public:
  TspLocalSearch(const TspCost& cost, const TspNeighbours& neighbours,
                 std::vector<std::int32_t> initial, const TspSearchLimits& limits);

  /// Marks a node for (re-)examination.
  void activate(std::int32_t v);
  /// Activates every node.
  void activate_all();
  /// Applies improving moves until no active node is left (a local optimum).
  void optimize();

  /// Double-bridge kick (Martin, Otto & Felten 1991): four cuts split the
  /// tour into A B C D, which becomes A D C B (four edges change; the longest
  /// part stays in place). The cuts are usually close together in the tour
  /// (three segments of 1..kick_max_segment nodes), one time in
  /// global_kick_one_in anywhere. Activates the eight endpoints. Returns false
  /// when no valid kick was found (tiny tours, fixed edges in the way).
  bool kick(std::mt19937_64& rng);

  /// Starts logging flips; undo() rolls back to this point.
  void mark();
  void undo();

  /// Current length, kept up to date move by move [distance units].
  double length() const { return length_; }
  /// Length summed from scratch.
  double recompute_length() const;
  const std::vector<std::int32_t>& order() const { return order_; }

 private:
  std::int32_t next(std::int32_t v) const {
    const std::int32_t p = pos_[v] + 1;
    return order_[p == n_ ? 0 : p];
  }
  std::int32_t prev(std::int32_t v) const {
    const std::int32_t p = pos_[v] - 1;
    return order_[p < 0 ? n_ - 1 : p];
  }
  std::int32_t succ(std::int32_t v, bool forward) const { return forward ? next(v) : prev(v); }
  std::int32_t pred(std::int32_t v, bool forward) const { return forward ? prev(v) : next(v); }
  /// Offset of v after `from` going forward [0, n).
  std::int32_t offset(std::int32_t from, std::int32_t v) const {
    const std::int32_t d = pos_[v] - pos_[from];
    return d < 0 ? d + n_ : d;
  }
  /// Reverses the positions i..j (forward, circular), or the complement when
  /// that is shorter (same cycle, read the other way). Logged.
  void reverse_positions(std::int32_t i, std::int32_t j);
  /// Undoes the logged flips after the first `size` ones.
  void roll_back_to(std::size_t size);
  /// Removes edges {a,b}, {c,d} and adds {a,c}, {b,d}; requires b == next(a)
  /// and d == next(c), or b == prev(a) and d == prev(c).
  void two_opt_move(std::int32_t a, std::int32_t b, std::int32_t c, std::int32_t d);
  /// Moves segment s1..s2 (forward, p before it, nx after it) between the
  /// forward edge c1 -> c2; `reversed` joins c1-s2 and s1-c2, else c1-s1, s2-c2.
  void or_move(std::int32_t p, std::int32_t s1, std::int32_t s2, std::int32_t nx, std::int32_t c1,
               std::int32_t c2, bool reversed);

  // Lin-Kernighan move from t1 (tsp_lin_kernighan.cpp).
  bool improve_lin_kernighan(std::int32_t t1);
  void lk_step(std::int32_t t1, std::int32_t t2, double open_gain, std::int32_t depth);
  bool lk_added(std::int32_t a, std::int32_t b) const;

  // 2-opt move removing an edge at a (first improvement).
  bool improve_two_opt(std::int32_t a);
  // Or-opt move of a segment at a.
  bool improve_or_opt(std::int32_t a);
  bool try_segment(std::int32_t s1, std::int32_t s2, std::int32_t len);

  // Kick helpers (tsp_kick.cpp).
  bool pick_kick_positions(std::mt19937_64& rng, std::int32_t (&positions)[4]) const;
  void double_bridge(const std::int32_t (&positions)[4]);

  const TspCost& cost_;
  const TspNeighbours& nb_;
  std::int32_t n_;
  TspSearchLimits limits_;
  std::vector<std::int32_t> order_;
  std::vector<std::int32_t> pos_;
  double length_ = 0.0;

  // Active-node queue (FIFO) with membership flags: the don't-look bits.
  std::deque<std::int32_t> queue_;
  std::vector<char> queued_;

  // Flip log: the kick's since mark(), or the current move's.
  bool marked_ = false;
  std::vector<std::pair<std::int32_t, std::int32_t>> log_;
  double marked_length_ = 0.0;

  // State of the Lin-Kernighan move under construction.
  struct LkMove {
    double best_gain = 0.0;      // best closed-tour gain seen [distance units]
    std::size_t best_flips = 0;  // log size at that point
    std::vector<std::pair<std::int32_t, std::int32_t>> added;  // edges it added
    std::vector<std::int32_t> degree;   // per node: added edges at it [count]
    std::vector<std::int32_t> touched;  // endpoints of changed edges
  };
  LkMove lk_;
};

}  // namespace fpx::coverage::detail
