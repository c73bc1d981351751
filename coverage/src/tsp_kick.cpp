// Double-bridge kicks (Martin, Otto & Felten 1991). Most are local, as
// Johnson & McGeoch (1997) recommend for large instances: three consecutive
// short segments after a random position, so the kick and its repair by the
// local search stay within a small stretch of the tour. One in
// TspConfig::global_kick_one_in cuts at four uniformly random positions
// instead; only such kicks can rearrange how distant clusters are joined
// (TSPLIB p654 stays 2.7 % above its optimum without them).

#include <algorithm>

#include "fpx/geometry/portable_random.hpp"
#include "tsp_local_search.hpp"

namespace fpx::coverage::detail {

namespace {

std::int32_t draw(std::mt19937_64& rng, std::int64_t n) {
  return static_cast<std::int32_t>(geometry::uniform_index(rng, static_cast<std::uint64_t>(n)));
}

}  // namespace

bool TspLocalSearch::pick_kick_positions(std::mt19937_64& rng, std::int32_t (&positions)[4]) const {
  const bool global = limits_.global_kick_one_in > 0 && draw(rng, limits_.global_kick_one_in) == 0;
  if (global) {
    for (std::int32_t& p : positions) p = draw(rng, n_);
  } else {
    const std::int64_t longest = std::min<std::int64_t>(limits_.kick_max_segment, (n_ - 1) / 3);
    std::int64_t p = draw(rng, n_);
    positions[0] = static_cast<std::int32_t>(p);
    for (int k = 1; k < 4; ++k) {
      p += 1 + draw(rng, std::max<std::int64_t>(longest, 1));
      positions[k] = static_cast<std::int32_t>(p % n_);
    }
  }
  std::sort(positions, positions + 4);
  for (int k = 1; k < 4; ++k)
    if (positions[k] == positions[k - 1]) return false;
  // Each cut removes the edge order[p] -> order[p + 1]; none may be fixed.
  for (std::int32_t p : positions)
    if (cost_.fixed(order_[p], next(order_[p]))) return false;
  return true;
}

void TspLocalSearch::double_bridge(const std::int32_t (&positions)[4]) {
  // Parts between the cuts: P_k = (positions[k], positions[k+1]], cyclic. The
  // tour read from the longest part A is A B C D; it becomes A D C B. That
  // is one cycle whichever part plays A, so A is the one not moved.
  std::int32_t longest = 0, longest_len = -1;
  for (int k = 0; k < 4; ++k) {
    std::int32_t len = positions[(k + 1) % 4] - positions[k];
    if (len <= 0) len += n_;
    if (len > longest_len) {
      longest_len = len;
      longest = k;
    }
  }
  auto at = [&](int k) { return order_[positions[(longest + 1 + k) % 4]]; };
  // Cut nodes: r1 = end of A, then the ends of B, C and D.
  const std::int32_t r1 = at(0), b2 = at(1), c2 = at(2), d2 = at(3);
  const std::int32_t b1 = next(r1), c1 = next(b2), d1 = next(c2), r2 = next(d2);
  // r1 B C D r2 -> r1 D C B r2.
  const double delta = cost_(r1, d1) + cost_(d2, c1) + cost_(c2, b1) + cost_(b2, r2) -
                       cost_(r1, b1) - cost_(b2, c1) - cost_(c2, d1) - cost_(d2, r2);
  two_opt_move(r1, b1, d2, r2);  // r1 d2..d1 c2..c1 b2..b1 r2
  two_opt_move(r1, d2, d1, c2);  // r1 D c2..c1 b2..b1 r2
  two_opt_move(d2, c2, c1, b2);  // r1 D C b2..b1 r2
  two_opt_move(c2, b2, b1, r2);  // r1 D C B r2
  length_ += delta;
  for (std::int32_t v : {r1, b1, b2, c1, c2, d1, d2, r2}) activate(v);
}

bool TspLocalSearch::kick(std::mt19937_64& rng) {
  if (n_ < 5) return false;
  std::int32_t positions[4];
  for (int attempt = 0; attempt < 16; ++attempt)
    if (pick_kick_positions(rng, positions)) {
      double_bridge(positions);
      return true;
    }
  return false;
}

}  // namespace fpx::coverage::detail
