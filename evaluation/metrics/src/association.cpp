#include "fpx/evaluation/metrics/association.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <tuple>

namespace fpx::evaluation {

Association associate_by_time(const geometry::Trajectory& a, const geometry::Trajectory& b,
                              const TimeAssociationConfig& config) {
  if (!(config.max_dt > 0.0) || !std::isfinite(config.max_dt) || !std::isfinite(config.offset))
    throw std::invalid_argument("association: max_dt must be a positive finite number of seconds");

  // b's stamps in ascending order, so the candidates of each t_a are a contiguous range.
  std::vector<std::size_t> order(b.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t i, std::size_t j) { return b.stamps[i] < b.stamps[j]; });
  std::vector<double> sorted_b(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) sorted_b[k] = b.stamps[order[k]];

  struct Candidate {
    double diff, ta, tb;
    std::size_t ia, ib;
  };
  std::vector<Candidate> candidates;
  for (std::size_t ia = 0; ia < a.size(); ++ia) {
    const double ta = a.stamps[ia];
    // The range search is widened by a rounding slack; the exact test below,
    // |t_a - (t_b + offset)| < max_dt, is the one associate.py evaluates.
    const double slack = 1e-12 * (std::abs(ta) + std::abs(config.offset) + 1.0);
    const double lo = ta - config.offset - config.max_dt - slack;
    const double hi = ta - config.offset + config.max_dt + slack;
    for (auto it = std::lower_bound(sorted_b.begin(), sorted_b.end(), lo);
         it != sorted_b.end() && *it <= hi; ++it) {
      const double diff = std::abs(ta - (*it + config.offset));
      if (diff < config.max_dt)
        candidates.push_back(
            {diff, ta, *it, ia, order[static_cast<std::size_t>(it - sorted_b.begin())]});
    }
  }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) {
    return std::tie(x.diff, x.ta, x.tb, x.ia, x.ib) < std::tie(y.diff, y.ta, y.tb, y.ia, y.ib);
  });

  std::vector<bool> used_a(a.size(), false), used_b(b.size(), false);
  Association matches;
  for (const Candidate& c : candidates) {
    if (used_a[c.ia] || used_b[c.ib]) continue;
    used_a[c.ia] = used_b[c.ib] = true;
    matches.emplace_back(c.ia, c.ib);
  }
  std::sort(matches.begin(), matches.end(), [&](const auto& x, const auto& y) {
    return std::tie(a.stamps[x.first], b.stamps[x.second]) <
           std::tie(a.stamps[y.first], b.stamps[y.second]);
  });
  return matches;
}

Association associate_by_index(const geometry::Trajectory& a, const geometry::Trajectory& b) {
  if (a.size() != b.size())
    throw std::invalid_argument("index association needs trajectories of equal length, got " +
                                std::to_string(a.size()) + " and " + std::to_string(b.size()) +
                                " poses");
  Association matches(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) matches[i] = {i, i};
  return matches;
}

SynchronizedPair synchronize(const geometry::Trajectory& a, const geometry::Trajectory& b,
                             const Association& association) {
  SynchronizedPair out;
  for (const auto& [ia, ib] : association) {
    out.a.push_back(a.stamps.at(ia), a.poses.at(ia));
    out.b.push_back(b.stamps.at(ib), b.poses.at(ib));
  }
  return out;
}

}  // namespace fpx::evaluation
