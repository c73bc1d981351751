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
                               std::vector<std::int32_t> initial, std::size_t or_opt_max_segment)
    : cost_(cost),
      nb_(neighbours),
      n_(static_cast<std::int32_t>(initial.size())),
      or_max_(static_cast<std::int32_t>(or_opt_max_segment)),
      order_(std::move(initial)),
      pos_(order_.size()),
      queued_(order_.size(), 0) {
  for (std::int32_t i = 0; i < n_; ++i) pos_[order_[i]] = i;
  length_ = recompute_length();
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
    // An improving move re-activates its endpoints (a among them).
    if (!improve_two_opt(a)) improve_or_opt(a);
  }
}

void TspLocalSearch::mark() {
  logging_ = true;
  log_.clear();
  marked_length_ = length_;
}

void TspLocalSearch::undo() {
  logging_ = false;
  // A logged reversal covers at most n/2 positions, so replaying it takes the
  // same positions again; reversals are their own inverse.
  for (auto it = log_.rbegin(); it != log_.rend(); ++it) reverse_positions(it->first, it->second);
  log_.clear();
  length_ = marked_length_;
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
  if (logging_) log_.emplace_back(i, j);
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
      const double g1 = d_ab - cost_(a, c);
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
  for (std::int32_t len = 1; len <= or_max_; ++len) {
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
      const double d_xc = cost_(x, c);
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

bool TspLocalSearch::kick(std::mt19937_64& rng, std::size_t max_segment) {
  if (n_ < 5) return false;
  const auto limit = std::max<std::int32_t>(
      1, std::min<std::int32_t>(static_cast<std::int32_t>(max_segment), (n_ - 1) / 3));
  auto at = [&](std::int64_t p) { return order_[static_cast<std::size_t>(p % n_)]; };
  for (int attempt = 0; attempt < 16; ++attempt) {
    // Raw engine output keeps the kick sequence identical across standard libraries.
    const std::int64_t i0 = static_cast<std::int64_t>(rng() % static_cast<std::uint64_t>(n_));
    const std::int64_t l1 = 1 + static_cast<std::int64_t>(rng() % std::uint64_t(limit));
    const std::int64_t l2 = 1 + static_cast<std::int64_t>(rng() % std::uint64_t(limit));
    const std::int64_t l3 = 1 + static_cast<std::int64_t>(rng() % std::uint64_t(limit));
    const std::int32_t r1 = at(i0), b1 = at(i0 + 1), b2 = at(i0 + l1), c1 = at(i0 + l1 + 1),
                       c2 = at(i0 + l1 + l2), d1 = at(i0 + l1 + l2 + 1), d2 = at(i0 + l1 + l2 + l3),
                       r2 = at(i0 + l1 + l2 + l3 + 1);
    if (cost_.fixed(r1, b1) || cost_.fixed(b2, c1) || cost_.fixed(c2, d1) || cost_.fixed(d2, r2))
      continue;
    // r1 B C D r2 -> r1 D C B r2.
    const double delta = cost_(r1, d1) + cost_(d2, c1) + cost_(c2, b1) + cost_(b2, r2) -
                         cost_(r1, b1) - cost_(b2, c1) - cost_(c2, d1) - cost_(d2, r2);
    two_opt_move(r1, b1, d2, r2);  // r1 d2..d1 c2..c1 b2..b1 r2
    two_opt_move(r1, d2, d1, c2);  // r1 D c2..c1 b2..b1 r2
    two_opt_move(d2, c2, c1, b2);  // r1 D C b2..b1 r2
    two_opt_move(c2, b2, b1, r2);  // r1 D C B r2
    length_ += delta;
    for (std::int32_t v : {r1, b1, b2, c1, c2, d1, d2, r2}) activate(v);
    return true;
  }
  return false;
}

}  // namespace fpx::coverage::detail
