#include "tsp_local_search.hpp"

#include <algorithm>
#include <array>

namespace fpx::coverage::detail {

namespace {
// A move must gain more than this to be applied, so rounding noise cannot
// make the search cycle [distance units].
constexpr double kEps = 1e-9;
}  // namespace

TspLocalSearch::TspLocalSearch(const TspCost& cost, const TspNeighbours& neighbours,
                               std::vector<std::int32_t> initial, const TspSearchLimits& limits)
    : cost_(cost),
      nb_(neighbours),
      n_(static_cast<std::int32_t>(initial.size())),
      limits_(limits),
      order_(std::move(initial)),
      pos_(order_.size()),
      queued_(order_.size(), 0) {
  for (std::int32_t i = 0; i < n_; ++i) pos_[order_[i]] = i;
  length_ = recompute_length();
  lk_.degree.assign(order_.size(), 0);
}

double TspLocalSearch::recompute_length() const {
  double sum = 0.0;
  for (std::int32_t i = 0; i < n_; ++i) sum += cost_(order_[i], order_[i + 1 == n_ ? 0 : i + 1]);
  return sum;
}

void TspLocalSearch::activate(std::int32_t v) {
  if (queued_[v]) return;
  queued_[v] = 1;
  queue_.push_back(v);
}

void TspLocalSearch::activate_all() {
  for (std::int32_t v : order_) activate(v);
}

void TspLocalSearch::optimize() {
  if (n_ < 4) {
    queue_.clear();
    std::fill(queued_.begin(), queued_.end(), 0);
    return;
  }
  while (!queue_.empty()) {
    const std::int32_t a = queue_.front();
    queue_.pop_front();
    queued_[a] = 0;
    // Without a kick to undo, the log only serves the move under way.
    if (!marked_) log_.clear();
    // An improving move re-activates its endpoints (a among them). The cheap
    // complete neighbourhoods first, the deep one last.
    if (!improve_two_opt(a) && !improve_or_opt(a)) improve_lin_kernighan(a);
  }
}

void TspLocalSearch::mark() {
  marked_ = true;
  log_.clear();
  marked_length_ = length_;
}

void TspLocalSearch::undo() {
  roll_back_to(0);
  marked_ = false;
  length_ = marked_length_;
}

void TspLocalSearch::roll_back_to(std::size_t size) {
  // A logged reversal covers at most n/2 positions, so replaying it takes the
  // same positions again; reversals are their own inverse.
  while (log_.size() > size) {
    const auto [i, j] = log_.back();
    log_.pop_back();
    reverse_positions(i, j);
    log_.pop_back();  // the replay logged itself
  }
}

void TspLocalSearch::reverse_positions(std::int32_t i, std::int32_t j) {
  std::int32_t len = j - i;
  if (len < 0) len += n_;
  len += 1;
  if (2 * len > n_) {
    const std::int32_t ni = j + 1 == n_ ? 0 : j + 1;
    const std::int32_t nj = i == 0 ? n_ - 1 : i - 1;
    i = ni;
    j = nj;
    len = n_ - len;
  }
  if (len < 2) return;
  log_.emplace_back(i, j);
  for (std::int32_t k = 0; k < len / 2; ++k) {
    const std::int32_t vi = order_[i], vj = order_[j];
    order_[i] = vj;
    pos_[vj] = i;
    order_[j] = vi;
    pos_[vi] = j;
    if (++i == n_) i = 0;
    if (--j < 0) j = n_ - 1;
  }
}

void TspLocalSearch::two_opt_move(std::int32_t a, std::int32_t b, std::int32_t c, std::int32_t d) {
  // Forward a -> b ... c -> d: reversing b..c yields a -> c ... b -> d.
  // Backward b <- a ... d <- c (i.e. d -> c ... b -> a): reverse c..b.
  (void)d;
  if (next(a) == b)
    reverse_positions(pos_[b], pos_[c]);
  else
    reverse_positions(pos_[c], pos_[b]);
}

void TspLocalSearch::or_move(std::int32_t p, std::int32_t s1, std::int32_t s2, std::int32_t nx,
                             std::int32_t c1, std::int32_t c2, bool reversed) {
  if (c2 == p) {
    // Target edge right before the segment: the same move seen backwards.
    or_move(nx, s2, s1, p, c2, c1, reversed);
    return;
  }
  // p s1..s2 nx..c1 c2  ->  p c1..nx s2..s1 c2  ->  p nx..c1 s2..s1 c2.
  two_opt_move(p, s1, c1, c2);
  if (c1 != nx) two_opt_move(p, c1, nx, s2);
  if (!reversed && s1 != s2) two_opt_move(c1, s2, s1, c2);  // c1 s1..s2 c2
}

bool TspLocalSearch::improve_two_opt(std::int32_t a) {
  for (int dir = 0; dir < 2; ++dir) {
    const bool forward = dir == 0;
    const std::int32_t b = forward ? next(a) : prev(a);
    if (cost_.fixed(a, b)) continue;
    const double d_ab = cost_(a, b);
    for (const std::int32_t* it = nb_.begin(a); it != nb_.end(a); ++it) {
      const std::int32_t c = *it;
      if (c == kNone) break;
      // Gain criterion: the new edge a-c must be shorter than the removed a-b.
      const double g1 = d_ab - nb_.distance_at(it);
      if (g1 <= kEps) break;
      const std::int32_t d = forward ? next(c) : prev(c);
      if (c == b || d == a || cost_.fixed(c, d)) continue;
      // gain = d(a,b) + d(c,d) - d(a,c) - d(b,d)
      const double gain = g1 + cost_(c, d) - cost_(b, d);
      if (gain > kEps) {
        two_opt_move(a, b, c, d);
        length_ -= gain;
        for (std::int32_t v : {a, b, c, d}) activate(v);
        return true;
      }
    }
  }
  return false;
}

bool TspLocalSearch::improve_or_opt(std::int32_t a) {
  for (std::int32_t len = 1; len <= limits_.or_opt_max_segment; ++len) {
    if (n_ < len + 3) break;
    // Segment starting at a, and (for len > 1) the one ending at a.
    std::int32_t pe = pos_[a] + len - 1;
    if (pe >= n_) pe -= n_;
    if (try_segment(a, order_[pe], len)) return true;
    if (len > 1) {
      std::int32_t ps = pos_[a] - len + 1;
      if (ps < 0) ps += n_;
      if (try_segment(order_[ps], a, len)) return true;
    }
  }
  return false;
}

bool TspLocalSearch::try_segment(std::int32_t s1, std::int32_t s2, std::int32_t len) {
  const std::int32_t p = prev(s1), nx = next(s2);
  if (cost_.fixed(p, s1) || cost_.fixed(s2, nx)) return false;
  // Removing the segment and closing p-nx saves d(p,s1) + d(s2,nx) - d(p,nx).
  const double g_remove = cost_(p, s1) + cost_(s2, nx) - cost_(p, nx);
  if (g_remove <= kEps) return false;
  const std::array<std::int32_t, 2> ends{s1, s2};
  for (int k = 0; k < (s1 == s2 ? 1 : 2); ++k) {
    const std::int32_t x = ends[k], y = ends[1 - k];
    for (const std::int32_t* it = nb_.begin(x); it != nb_.end(x); ++it) {
      const std::int32_t c = *it;
      if (c == kNone) break;
      const double d_xc = nb_.distance_at(it);
      if (d_xc >= g_remove - kEps) break;
      if (offset(s1, c) < len) continue;
      for (int side = 0; side < 2; ++side) {
        const std::int32_t e = side == 0 ? next(c) : prev(c);
        if (offset(s1, e) < len || cost_.fixed(c, e)) continue;
        // Inserting between c and e costs d(x,c) + d(y,e) - d(c,e).
        const double gain = g_remove - (d_xc + cost_(y, e) - cost_(c, e));
        if (gain <= kEps) continue;
        // Forward edge c1 -> c2; `reversed` means c1 joins s2.
        const std::int32_t c1 = side == 0 ? c : e;
        const std::int32_t c2 = side == 0 ? e : c;
        const bool reversed = (side == 0) == (x == s2);
        or_move(p, s1, s2, nx, c1, c2, reversed);
        length_ -= gain;
        for (std::int32_t v : {p, s1, s2, nx, c1, c2}) activate(v);
        return true;
      }
    }
  }
  return false;
}

}  // namespace fpx::coverage::detail
