// Iterated local search driver: construction, local optimum, then kicks that
// are kept when the re-optimized tour is not longer and undone otherwise.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "fpx/coverage/tsp.hpp"
#include "tsp_cost.hpp"
#include "tsp_local_search.hpp"

namespace fpx::coverage {

namespace {

using detail::kNone;
using Clock = std::chrono::steady_clock;

struct Solved {
  std::vector<std::int32_t> cycle;  // includes the dummy, if any
  std::uint64_t iterations = 0;
  std::uint64_t improvements = 0;
  bool stopped_by_time = false;
};

detail::TspSearchLimits search_limits(const TspConfig& config) {
  auto clamp = [](std::size_t v) {
    return static_cast<std::int32_t>(std::min<std::size_t>(std::max<std::size_t>(v, 1), 1 << 20));
  };
  detail::TspSearchLimits limits;
  limits.lk_max_depth = clamp(config.lk_max_depth);
  limits.lk_breadth = clamp(config.lk_breadth);
  limits.or_opt_max_segment = clamp(config.or_opt_max_segment);
  limits.kick_max_segment = clamp(config.kick_max_segment);
  limits.global_kick_one_in =
      static_cast<std::int32_t>(std::min<std::size_t>(config.global_kick_one_in, 1 << 20));
  return limits;
}

Solved iterated_local_search(const detail::TspCost& cost, const TspConfig& config,
                             Clock::time_point t0) {
  const auto neighbours = detail::candidate_neighbours(cost, config.neighbours, config.candidates);
  detail::TspLocalSearch search(cost, neighbours, detail::greedy_edge_tour(cost, neighbours),
                                search_limits(config));
  search.activate_all();
  search.optimize();

  Solved out;
  std::mt19937_64 rng(config.seed);
  const bool timed = config.time_limit_s > 0.0;
  const auto deadline = t0 + std::chrono::duration_cast<Clock::duration>(
                                 std::chrono::duration<double>(timed ? config.time_limit_s : 0.0));
  // A kick and its repair take microseconds, so the clock is read every
  // kClockStride kicks only.
  constexpr std::uint64_t kClockStride = 16;
  // Accept ties so the search can drift across plateaus; a relative slack
  // absorbs the rounding of the incrementally kept length.
  for (std::uint64_t it = 0; it < config.max_iterations; ++it) {
    if (timed && it % kClockStride == 0 && Clock::now() >= deadline) {
      out.stopped_by_time = true;
      break;
    }
    const double before = search.length();
    search.mark();
    ++out.iterations;
    if (!search.kick(rng)) {
      // Tiny tours have no kick at all; otherwise fixed edges were in the way.
      if (cost.size() < 5) break;
      continue;
    }
    search.optimize();
    const double after = search.length();
    if (after < before - 1e-9 * std::max(1.0, std::abs(before))) {
      ++out.improvements;
    } else if (after > before + 1e-12 * std::max(1.0, std::abs(before))) {
      search.undo();
    }
  }
  out.cycle = search.order();
  return out;
}

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

void TspConfig::validate() const {
  auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("TspConfig: ") + what);
  };
  require(time_limit_s >= 0.0 && std::isfinite(time_limit_s), "time_limit_s must be >= 0");
  require(neighbours >= 1, "neighbours must be >= 1");
  require(lk_max_depth >= 1, "lk_max_depth must be >= 1");
  require(lk_breadth >= 1, "lk_breadth must be >= 1");
  require(or_opt_max_segment >= 1, "or_opt_max_segment must be >= 1");
  require(kick_max_segment >= 1, "kick_max_segment must be >= 1");
}

TspResult solve_tsp_tour(const TspDistances& distances, const TspConfig& config) {
  const auto t0 = Clock::now();
  config.validate();
  TspResult result;
  const std::size_t n = distances.size();
  if (n == 0) return result;
  const detail::TspCost cost(distances, kNone, kNone, config.dense_matrix_max_nodes);
  Solved solved = iterated_local_search(cost, config, t0);
  // Rotate so the tour starts at node 0.
  const auto zero = std::find(solved.cycle.begin(), solved.cycle.end(), 0);
  std::rotate(solved.cycle.begin(), zero, solved.cycle.end());
  result.order.assign(solved.cycle.begin(), solved.cycle.end());
  result.length = tour_length(distances, result.order);
  result.iterations = solved.iterations;
  result.improvements = solved.improvements;
  result.stopped_by_time = solved.stopped_by_time;
  result.seconds = seconds_since(t0);
  return result;
}

TspResult solve_tsp_path(const TspDistances& distances, std::size_t start,
                         std::optional<std::size_t> end, const TspConfig& config) {
  const auto t0 = Clock::now();
  config.validate();
  const std::size_t n = distances.size();
  if (start >= n) throw std::invalid_argument("solve_tsp_path: start out of range");
  if (end && (*end >= n || *end == start))
    throw std::invalid_argument("solve_tsp_path: end out of range or equal to start");
  TspResult result;
  if (n == 1 || (n == 2 && end)) {
    result.order = {start};
    if (end) result.order.push_back(*end);
  } else {
    const detail::TspCost cost(distances, static_cast<std::int32_t>(start),
                               end ? static_cast<std::int32_t>(*end) : kNone,
                               config.dense_matrix_max_nodes);
    Solved solved = iterated_local_search(cost, config, t0);
    // Walk away from the dummy, starting at `start`.
    const auto& cycle = solved.cycle;
    const auto m = static_cast<std::ptrdiff_t>(cycle.size());
    const auto dpos = std::find(cycle.begin(), cycle.end(), cost.dummy()) - cycle.begin();
    const std::ptrdiff_t step = cycle[(dpos + 1) % m] == cost.start() ? 1 : -1;
    if (cycle[(dpos + step + m) % m] != cost.start())
      throw std::logic_error("solve_tsp_path: start was detached from the dummy");
    for (std::ptrdiff_t k = 1; k < m; ++k)
      result.order.push_back(static_cast<std::size_t>(cycle[(dpos + step * k + m * k) % m]));
    if (end && result.order.back() != *end)
      throw std::logic_error("solve_tsp_path: end was detached from the dummy");
    result.iterations = solved.iterations;
    result.improvements = solved.improvements;
    result.stopped_by_time = solved.stopped_by_time;
  }
  result.length = path_length(distances, result.order);
  result.seconds = seconds_since(t0);
  return result;
}

}  // namespace fpx::coverage
