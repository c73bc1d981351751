// Lin-Kernighan-style variable-depth move (Lin & Kernighan 1973), built from
// 2-opt flips as Johnson & McGeoch (1997) describe it.
//
// Keep t1 fixed and t2 = succ(t1), so the edge (t1, t2) is the one the move
// will close last. One step picks a candidate t3 of t2 and t4 = pred(t3) and
// flips t2..t4: edges (t1,t2), (t4,t3) go, (t2,t3), (t4,t1) come, and t4 is
// the new t2. With the open gain G = sum(removed) - sum(added) counted
// without the closing edge, a step needs G - d(t2,t3) > 0 (the gain
// criterion) and the tour after it is G' - d(t4,t1) shorter, G' = G -
// d(t2,t3) + d(t4,t3). The deepest step that is best ends the move; the
// flips after it are rolled back. Edges added by the move are never removed
// again, and the depth is bounded, so a move always ends.

#include <algorithm>
#include <array>

#include "tsp_local_search.hpp"

namespace fpx::coverage::detail {

namespace {
constexpr double kEps = 1e-9;  // a move must gain more than this [distance units]
constexpr std::int32_t kMaxBreadth = 8;
}  // namespace

bool TspLocalSearch::lk_added(std::int32_t a, std::int32_t b) const {
  if (lk_.degree[a] == 0 || lk_.degree[b] == 0) return false;
  for (const auto& [x, y] : lk_.added)
    if ((x == a && y == b) || (x == b && y == a)) return true;
  return false;
}

bool TspLocalSearch::improve_lin_kernighan(std::int32_t t1) {
  if (n_ < 6) return false;
  for (int dir = 0; dir < 2; ++dir) {
    const std::int32_t t2 = dir == 0 ? next(t1) : prev(t1);
    if (cost_.fixed(t1, t2)) continue;
    const std::size_t start = log_.size();
    lk_.best_gain = 0.0;
    lk_.best_flips = start;
    for (const auto& [a, b] : lk_.added) --lk_.degree[a], --lk_.degree[b];
    lk_.added.clear();
    lk_.touched.assign({t1, t2});
    lk_step(t1, t2, cost_(t1, t2), 1);
    roll_back_to(lk_.best_flips);
    if (lk_.best_gain > kEps) {
      length_ -= lk_.best_gain;
      for (std::int32_t v : lk_.touched) activate(v);
      return true;
    }
  }
  return false;
}

void TspLocalSearch::lk_step(std::int32_t t1, std::int32_t t2, double open_gain,
                             std::int32_t depth) {
  // The flips can reverse the array, so read the orientation afresh.
  const bool forward = next(t1) == t2;
  const std::int32_t breadth =
      depth == 1 ? std::min(kMaxBreadth, std::max<std::int32_t>(limits_.lk_breadth, 1)) : 1;
  // The `breadth` candidates with the largest d(t4,t3) - d(t2,t3), best first.
  struct Choice {
    double score;
    std::int32_t t3, t4;
  };
  std::array<Choice, kMaxBreadth> best{};
  std::int32_t count = 0;
  const std::int32_t t2_succ = succ(t2, forward);
  for (const std::int32_t* it = nb_.begin(t2); it != nb_.end(t2); ++it) {
    const std::int32_t t3 = *it;
    if (t3 == kNone) break;
    const double d23 = nb_.distance_at(it);
    if (open_gain - d23 <= kEps) break;  // lists are sorted: no later t3 passes
    if (t3 == t1 || t3 == t2_succ) continue;
    const std::int32_t t4 = pred(t3, forward);
    if (cost_.fixed(t4, t3) || lk_added(t4, t3)) continue;
    const Choice c{cost_(t4, t3) - d23, t3, t4};
    std::int32_t k = std::min(count, breadth - 1);
    if (count == breadth && c.score <= best[k].score) continue;
    while (k > 0 && best[k - 1].score < c.score) {
      best[k] = best[k - 1];
      --k;
    }
    best[k] = c;
    count = std::min(count + 1, breadth);
  }
  for (std::int32_t k = 0; k < count; ++k) {
    const auto [score, t3, t4] = best[k];
    const double gain = open_gain + score;  // open gain after the flip
    const bool closes_better = gain - cost_(t4, t1) > lk_.best_gain;
    // Deeper steps start from t4 and need gain - d(t4, t5) > 0 for some
    // candidate t5; the nearest one tells whether any can. A flip that
    // neither improves nor leads on is not made at all.
    const bool can_go_on =
        depth < limits_.lk_max_depth && gain - nb_.distance[std::size_t(t4) * nb_.k] > kEps;
    if (!closes_better && !can_go_on) continue;
    const std::size_t flips = log_.size();
    const std::size_t touched = lk_.touched.size();
    two_opt_move(t1, t2, t4, t3);  // adds (t1,t4), (t2,t3)
    lk_.added.emplace_back(t2, t3);
    ++lk_.degree[t2];
    ++lk_.degree[t3];
    lk_.touched.push_back(t3);
    lk_.touched.push_back(t4);
    if (closes_better) {
      lk_.best_gain = gain - cost_(t4, t1);
      lk_.best_flips = log_.size();
    }
    if (can_go_on) lk_step(t1, t4, gain, depth + 1);
    // An improvement found on this branch ends the search; the caller rolls
    // back whatever came after its best point.
    if (lk_.best_gain > kEps) return;
    roll_back_to(flips);
    lk_.added.pop_back();
    --lk_.degree[t2];
    --lk_.degree[t3];
    lk_.touched.resize(touched);
  }
}

}  // namespace fpx::coverage::detail
