// TSP solver against brute force on small instances, plus determinism,
// validity and limits.

#include "fpx/coverage/tsp.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>

namespace {

using fpx::coverage::solve_tsp_path;
using fpx::coverage::solve_tsp_tour;
using fpx::coverage::TspConfig;
using fpx::coverage::TspDistances;

std::vector<fpx::geometry::Point2> random_points(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 100.0);
  std::vector<fpx::geometry::Point2> p(n);
  for (auto& q : p) q = {u(rng), u(rng)};
  return p;
}

/// Symmetric random matrix, not necessarily metric (tests the matrix interface
/// and moves that only pay off without the triangle inequality).
TspDistances random_matrix(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> u(1, 100);
  std::vector<std::int64_t> m(n * n, 0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) m[i * n + j] = m[j * n + i] = u(rng);
  return TspDistances::matrix(n, m);
}

/// Exact optimum by enumeration. Closed: node 0 first. Path: `start` first and,
/// when end >= 0, `end` last.
double brute_force(const TspDistances& d, bool closed, std::size_t start, long end) {
  const std::size_t n = d.size();
  std::vector<std::size_t> middle;
  for (std::size_t v = 0; v < n; ++v)
    if (v != start && static_cast<long>(v) != end) middle.push_back(v);
  double best = std::numeric_limits<double>::infinity();
  do {
    std::vector<std::size_t> order{start};
    order.insert(order.end(), middle.begin(), middle.end());
    if (end >= 0) order.push_back(static_cast<std::size_t>(end));
    best = std::min(
        best, closed ? fpx::coverage::tour_length(d, order) : fpx::coverage::path_length(d, order));
  } while (std::next_permutation(middle.begin(), middle.end()));
  return best;
}

TspConfig small_config(std::uint64_t seed) {
  TspConfig c;
  c.max_iterations = 1500;
  c.seed = seed;
  return c;
}

TEST(TspSolver, ClosedTourMatchesBruteForceOnPoints) {
  for (std::size_t n = 4; n <= 9; ++n)
    for (std::uint64_t s = 0; s < 6; ++s) {
      const auto d = TspDistances::euclidean(random_points(n, 100 * n + s));
      const auto r = solve_tsp_tour(d, small_config(s));
      ASSERT_TRUE(fpx::coverage::is_permutation_of_nodes(r.order, n));
      EXPECT_EQ(r.order.front(), 0u);
      EXPECT_NEAR(r.length, brute_force(d, true, 0, -1), 1e-9) << "n=" << n << " seed=" << s;
      EXPECT_NEAR(r.length, fpx::coverage::tour_length(d, r.order), 1e-9);
    }
}

TEST(TspSolver, NearestCandidatesMatchBruteForceToo) {
  for (std::size_t n = 4; n <= 9; ++n)
    for (std::uint64_t s = 0; s < 4; ++s) {
      const auto d = TspDistances::euclidean(random_points(n, 500 * n + s));
      TspConfig c = small_config(s);
      c.candidates = fpx::coverage::TspCandidates::kNearest;
      const auto r = solve_tsp_tour(d, c);
      EXPECT_NEAR(r.length, brute_force(d, true, 0, -1), 1e-9) << "n=" << n << " seed=" << s;
    }
}

TEST(TspSolver, ClosedTourMatchesBruteForceOnMatrix) {
  for (std::size_t n = 4; n <= 9; ++n)
    for (std::uint64_t s = 0; s < 6; ++s) {
      const auto d = random_matrix(n, 7 * n + s);
      const auto r = solve_tsp_tour(d, small_config(s));
      ASSERT_TRUE(fpx::coverage::is_permutation_of_nodes(r.order, n));
      EXPECT_DOUBLE_EQ(r.length, brute_force(d, true, 0, -1)) << "n=" << n << " seed=" << s;
    }
}

TEST(TspSolver, OpenPathWithFixedStartMatchesBruteForce) {
  for (std::size_t n = 3; n <= 9; ++n)
    for (std::uint64_t s = 0; s < 6; ++s) {
      const auto d = TspDistances::euclidean(random_points(n, 300 * n + s));
      const std::size_t start = s % n;
      const auto r = solve_tsp_path(d, start, std::nullopt, small_config(s));
      ASSERT_TRUE(fpx::coverage::is_permutation_of_nodes(r.order, n));
      EXPECT_EQ(r.order.front(), start);
      EXPECT_NEAR(r.length, fpx::coverage::path_length(d, r.order), 1e-9);
      EXPECT_NEAR(r.length, brute_force(d, false, start, -1), 1e-9) << "n=" << n << " seed=" << s;
    }
}

TEST(TspSolver, OpenPathWithFixedStartAndEndMatchesBruteForce) {
  for (std::size_t n = 3; n <= 9; ++n)
    for (std::uint64_t s = 0; s < 6; ++s) {
      const auto d = s % 2 ? random_matrix(n, 500 * n + s)
                           : TspDistances::euclidean(random_points(n, 500 * n + s));
      const std::size_t start = s % n, end = (s + 1 + s % (n - 1)) % n;
      ASSERT_NE(start, end);
      const auto r = solve_tsp_path(d, start, end, small_config(s));
      ASSERT_TRUE(fpx::coverage::is_permutation_of_nodes(r.order, n));
      EXPECT_EQ(r.order.front(), start);
      EXPECT_EQ(r.order.back(), end);
      EXPECT_NEAR(r.length, brute_force(d, false, start, static_cast<long>(end)), 1e-9)
          << "n=" << n << " seed=" << s;
    }
}

TEST(TspSolver, FreeEndPathIsNotLongerThanTheTour) {
  // An open path with a free end never exceeds the best tour, and with the
  // end fixed to the free path's end it finds the same length.
  const auto d = TspDistances::euclidean(random_points(60, 42));
  TspConfig c;
  c.max_iterations = 3000;
  const auto tour = solve_tsp_tour(d, c);
  const auto path = solve_tsp_path(d, 5, std::nullopt, c);
  EXPECT_LE(path.length, tour.length);
  const auto fixed = solve_tsp_path(d, 5, path.order.back(), c);
  EXPECT_EQ(fixed.order.back(), path.order.back());
  EXPECT_LE(fixed.length, path.length * 1.01);
}

TEST(TspSolver, TinyInstances) {
  for (std::size_t n = 0; n <= 3; ++n) {
    const auto d = TspDistances::euclidean(random_points(n, n));
    const auto r = solve_tsp_tour(d);
    EXPECT_TRUE(fpx::coverage::is_permutation_of_nodes(r.order, n));
  }
  const auto d2 = TspDistances::euclidean({{0, 0}, {3, 4}});
  const auto p = solve_tsp_path(d2, 1, 0u);
  EXPECT_EQ(p.order, (std::vector<std::size_t>{1, 0}));
  EXPECT_DOUBLE_EQ(p.length, 5.0);
  EXPECT_DOUBLE_EQ(solve_tsp_tour(d2).length, 10.0);
  const auto d1 = TspDistances::euclidean({{1, 1}});
  EXPECT_EQ(solve_tsp_path(d1, 0, std::nullopt).order, (std::vector<std::size_t>{0}));
}

TEST(TspSolver, BadArgumentsThrow) {
  const auto d = TspDistances::euclidean(random_points(5, 1));
  EXPECT_THROW(solve_tsp_path(d, 5, std::nullopt), std::invalid_argument);
  EXPECT_THROW(solve_tsp_path(d, 2, 2u), std::invalid_argument);
  EXPECT_THROW(solve_tsp_path(d, 2, 9u), std::invalid_argument);
  EXPECT_THROW(TspDistances::matrix(3, std::vector<double>(8, 1.0)), std::invalid_argument);
}

TEST(TspSolver, ConfigValidateNamesTheField) {
  const auto d = TspDistances::euclidean(random_points(20, 2));
  EXPECT_NO_THROW(TspConfig{}.validate());
  auto expect_bad = [&](TspConfig c, const char* field) {
    try {
      solve_tsp_tour(d, c);
      ADD_FAILURE() << field << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  TspConfig c;
  c.time_limit_s = -1.0;
  expect_bad(c, "time_limit_s");
  c = {};
  c.neighbours = 0;
  expect_bad(c, "neighbours");
  c = {};
  c.lk_max_depth = 0;
  expect_bad(c, "lk_max_depth");
  c = {};
  c.lk_breadth = 0;
  expect_bad(c, "lk_breadth");
  c = {};
  c.kick_max_segment = 0;
  expect_bad(c, "kick_max_segment");
  c = {};
  c.or_opt_max_segment = 0;
  expect_bad(c, "or_opt_max_segment");
}

TEST(TspSolver, ReportedLengthIsTheTourLength) {
  // Larger random instances, all move types and both kick kinds at work: the
  // incrementally kept length must match an independent sum over the tour.
  for (std::uint64_t s = 0; s < 3; ++s) {
    const auto d = TspDistances::euclidean(random_points(250, 40 + s));
    TspConfig c;
    c.max_iterations = 2000;
    c.seed = s;
    const auto r = solve_tsp_tour(d, c);
    ASSERT_TRUE(fpx::coverage::is_permutation_of_nodes(r.order, 250));
    double sum = 0.0;
    for (std::size_t i = 0; i < r.order.size(); ++i)
      sum += d(r.order[i], r.order[(i + 1) % r.order.size()]);
    EXPECT_NEAR(r.length, sum, 1e-6 * sum);
    const auto p = solve_tsp_path(d, 7, std::nullopt, c);
    ASSERT_TRUE(fpx::coverage::is_permutation_of_nodes(p.order, 250));
    EXPECT_EQ(p.order.front(), 7u);
    double path_sum = 0.0;
    for (std::size_t i = 1; i < p.order.size(); ++i) path_sum += d(p.order[i - 1], p.order[i]);
    EXPECT_NEAR(p.length, path_sum, 1e-6 * path_sum);
  }
}

TEST(TspSolver, ClusteredGridsReachTheirOptimum) {
  // Four 6 x 6 unit grids at the corners of a square, 95 apart (the kind of
  // clustering of TSPLIB p654). A tour crosses between clusters at least four
  // times (each crossing >= 95) and walks each cluster as a Hamiltonian path
  // (>= 35 unit edges), so 4 * 35 + 4 * 95 = 520 is a lower bound, and
  // serpentines joined by axis-parallel crossings reach it.
  std::vector<fpx::geometry::Point2> pts;
  for (const auto& origin : {fpx::geometry::Point2{0, 0}, fpx::geometry::Point2{100, 0},
                             fpx::geometry::Point2{100, 100}, fpx::geometry::Point2{0, 100}})
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j)
        pts.push_back(origin + fpx::geometry::Point2{double(i), double(j)});
  const auto d = TspDistances::euclidean(pts);
  TspConfig c;
  c.max_iterations = 3000;
  const auto r = solve_tsp_tour(d, c);
  ASSERT_TRUE(fpx::coverage::is_permutation_of_nodes(r.order, pts.size()));
  EXPECT_NEAR(r.length, 520.0, 1e-6);
}

TEST(TspSolver, SameSeedSameTour) {
  const auto d = TspDistances::euclidean(random_points(300, 9));
  TspConfig c;
  c.max_iterations = 4000;
  c.seed = 77;
  const auto a = solve_tsp_tour(d, c);
  const auto b = solve_tsp_tour(d, c);
  EXPECT_EQ(a.order, b.order);
  EXPECT_EQ(a.length, b.length);
  EXPECT_EQ(a.iterations, 4000u);
  const auto pa = solve_tsp_path(d, 3, 17u, c);
  const auto pb = solve_tsp_path(d, 3, 17u, c);
  EXPECT_EQ(pa.order, pb.order);
}

TEST(TspSolver, KicksImproveOnLocalSearchAlone) {
  const auto d = TspDistances::euclidean(random_points(400, 5));
  TspConfig c;
  c.max_iterations = 0;
  const auto ls = solve_tsp_tour(d, c);
  c.max_iterations = 20000;
  const auto ils = solve_tsp_tour(d, c);
  EXPECT_TRUE(fpx::coverage::is_permutation_of_nodes(ils.order, 400));
  EXPECT_LT(ils.length, ls.length * 0.99);
  EXPECT_GT(ils.improvements, 0u);
}

TEST(TspSolver, CallableDistancesWithoutDenseCache) {
  // Above dense_matrix_max_nodes the callable is evaluated on demand; the
  // result must be as valid and as deterministic.
  const auto pts = random_points(120, 3);
  const auto d = TspDistances::function(
      120, [pts](std::size_t i, std::size_t j) { return (pts[i] - pts[j]).norm(); });
  TspConfig c;
  c.max_iterations = 3000;
  const auto dense = solve_tsp_tour(d, c);
  c.dense_matrix_max_nodes = 10;
  const auto lazy = solve_tsp_tour(d, c);
  EXPECT_TRUE(fpx::coverage::is_permutation_of_nodes(lazy.order, 120));
  EXPECT_EQ(dense.order, lazy.order);
}

TEST(TspSolver, TimeLimitStopsTheRun) {
  const auto d = TspDistances::euclidean(random_points(500, 11));
  TspConfig c;
  c.max_iterations = std::numeric_limits<std::uint64_t>::max();
  c.time_limit_s = 0.2;
  const auto r = solve_tsp_tour(d, c);
  EXPECT_TRUE(r.stopped_by_time);
  EXPECT_LT(r.seconds, 2.0);
  EXPECT_TRUE(fpx::coverage::is_permutation_of_nodes(r.order, 500));
}

}  // namespace
