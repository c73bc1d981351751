#pragma once
// Internal to the TSP solver: a tour stored as an array with a position
// index, changed only through segment reversals (each one logged so that a
// rejected kick can be undone), and the 2-opt / Or-opt local search over it.

#include <cstddef>
#include <cstdint>
#include <deque>
#include <random>
#include <utility>
#include <vector>

#include "tsp_cost.hpp"

namespace fpx::coverage::detail {

class TspLocalSearch {
 public:
  TspLocalSearch(const TspCost& cost, const TspNeighbours& neighbours,
                 std::vector<std::int32_t> initial, std::size_t or_opt_max_segment);

  /// Marks a node for (re-)examination.
  void activate(std::int32_t v);
  /// Activates every node.
  void activate_all();
  /// Applies improving moves until no active node is left (a local optimum).
  void optimize();

  /// Local double-bridge kick: the three consecutive segments of lengths
  /// 1..max_segment after a random position are rewritten from B C D to D C B
  /// (four edges change). Activates the eight endpoints. Returns false when no
  /// valid kick was found (tiny tours or fixed edges in the way).
  bool kick(std::mt19937_64& rng, std::size_t max_segment);

  /// Starts logging reversals; undo() rolls back to this point.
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
  /// Offset of v after `from` going forward [0, n).
  std::int32_t offset(std::int32_t from, std::int32_t v) const {
    const std::int32_t d = pos_[v] - pos_[from];
    return d < 0 ? d + n_ : d;
  }
  /// Reverses the positions i..j (forward, circular), or the complement when
  /// that is shorter (same cycle, read the other way).
  void reverse_positions(std::int32_t i, std::int32_t j);
  /// Removes edges {a,b}, {c,d} and adds {a,c}, {b,d}; requires b == next(a)
  /// and d == next(c), or b == prev(a) and d == prev(c).
  void two_opt_move(std::int32_t a, std::int32_t b, std::int32_t c, std::int32_t d);
  /// Moves segment s1..s2 (forward, p before it, nx after it) between the
  /// forward edge c1 -> c2; `reversed` joins c1-s2 and s1-c2, else c1-s1, s2-c2.
  void or_move(std::int32_t p, std::int32_t s1, std::int32_t s2, std::int32_t nx, std::int32_t c1,
               std::int32_t c2, bool reversed);

  bool improve_two_opt(std::int32_t a);
  bool improve_or_opt(std::int32_t a);
  bool try_segment(std::int32_t s1, std::int32_t s2, std::int32_t len);

  const TspCost& cost_;
  const TspNeighbours& nb_;
  std::int32_t n_;
  std::int32_t or_max_;
  std::vector<std::int32_t> order_;
  std::vector<std::int32_t> pos_;
  double length_ = 0.0;

  // Active-node queue (FIFO) with membership flags: the don't-look bits.
  std::deque<std::int32_t> queue_;
  std::vector<char> queued_;

  bool logging_ = false;
  std::vector<std::pair<std::int32_t, std::int32_t>> log_;
  double marked_length_ = 0.0;
};

}  // namespace fpx::coverage::detail
