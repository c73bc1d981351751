// The paired bootstrap against its exact distribution: with n = 5 pairs all
// 5^5 = 3125 equally likely resamples can be listed, so the percentile interval
// the Monte Carlo estimates has an exact value to be compared with.

#include "fpx/evaluation/metrics/bootstrap.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <vector>

namespace fpx::evaluation {
namespace {

// Queries under 1 m of five seeds: a planner and its baseline.
const std::vector<double> kPlanner = {31, 44, 27, 52, 40};
const std::vector<double> kBaseline = {25, 30, 29, 33, 24};

// Every resample of n indices (n^n of them), its ratio of sums; sorted.
std::vector<double> exact_ratios(const std::vector<double>& a, const std::vector<double>& b) {
  const std::size_t n = a.size();
  std::vector<std::size_t> idx(n, 0);
  std::vector<double> ratios;
  while (true) {
    double sa = 0.0, sb = 0.0;
    for (std::size_t i : idx) {
      sa += a[i];
      sb += b[i];
    }
    ratios.push_back(sa / sb);
    std::size_t k = 0;
    while (k < n && ++idx[k] == n) idx[k++] = 0;
    if (k == n) break;
  }
  std::sort(ratios.begin(), ratios.end());
  return ratios;
}

// The exact distribution's value at cumulative probability p (inverse CDF).
double exact_at(const std::vector<double>& sorted, double p) {
  const auto k = static_cast<std::size_t>(p * static_cast<double>(sorted.size()));
  return sorted[std::min(k, sorted.size() - 1)];
}

TEST(PairedBootstrap, RatioIsTheRatioOfMeans) {
  const auto r = paired_ratio_interval(kPlanner, kBaseline);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->pairs, 5u);
  EXPECT_DOUBLE_EQ(r->ratio, (31.0 + 44 + 27 + 52 + 40) / (25.0 + 30 + 29 + 33 + 24));
  EXPECT_LT(r->low, r->ratio);
  EXPECT_GT(r->high, r->ratio);
  EXPECT_EQ(r->undefined_resamples, 0u);
}

TEST(PairedBootstrap, IntervalMatchesTheExactDistribution) {
  const std::vector<double> exact = exact_ratios(kPlanner, kBaseline);
  ASSERT_EQ(exact.size(), 3125u);
  BootstrapConfig config;
  config.resamples = 200000;
  const auto r = paired_ratio_interval(kPlanner, kBaseline, config);
  ASSERT_TRUE(r);
  // With 2e5 resamples the estimated 2.5 % quantile has a standard error of about
  // 0.035 % in probability: it lies between the exact 2 % and 3 % points.
  EXPECT_GE(r->low, exact_at(exact, 0.020));
  EXPECT_LE(r->low, exact_at(exact, 0.030));
  EXPECT_GE(r->high, exact_at(exact, 0.970));
  EXPECT_LE(r->high, exact_at(exact, 0.980));
}

TEST(PairedBootstrap, SameSeedSameInterval) {
  BootstrapConfig config;
  const auto a = paired_ratio_interval(kPlanner, kBaseline, config);
  const auto b = paired_ratio_interval(kPlanner, kBaseline, config);
  config.seed = 2;
  const auto c = paired_ratio_interval(kPlanner, kBaseline, config);
  ASSERT_TRUE(a && b && c);
  EXPECT_EQ(a->low, b->low);
  EXPECT_EQ(a->high, b->high);
  // Another seed draws other resamples: the same interval within Monte Carlo error.
  EXPECT_NEAR(a->low, c->low, 0.02);
  EXPECT_NEAR(a->high, c->high, 0.02);
}

TEST(PairedBootstrap, PairingNarrowsTheIntervalOfCorrelatedSeeds) {
  // The planner gets 1.5x the baseline on every seed, while seeds differ 4x:
  // every resample pairs them, so the ratio is exactly 1.5.
  const std::vector<double> base = {10, 40, 20, 30};
  const std::vector<double> planner = {15, 60, 30, 45};
  const auto r = paired_ratio_interval(planner, base);
  ASSERT_TRUE(r);
  EXPECT_DOUBLE_EQ(r->low, 1.5);
  EXPECT_DOUBLE_EQ(r->high, 1.5);
}

TEST(PairedBootstrap, ZeroBaselineHasNoRatio) {
  EXPECT_FALSE(paired_ratio_interval(std::vector<double>{1, 2}, std::vector<double>{0, 0}));
  // One baseline seed of three is non-zero: 8/27 of resamples draw it never.
  const auto r = paired_ratio_interval(std::vector<double>{1, 2, 3}, std::vector<double>{0, 0, 6});
  ASSERT_TRUE(r);
  EXPECT_NEAR(static_cast<double>(r->undefined_resamples) / 10000.0, 8.0 / 27.0, 0.02);
}

TEST(PairedBootstrap, BadInputThrows) {
  EXPECT_THROW(paired_ratio_interval(std::vector<double>{1}, std::vector<double>{1, 2}),
               std::invalid_argument);
  EXPECT_THROW(paired_ratio_interval(std::vector<double>{}, std::vector<double>{}),
               std::invalid_argument);
  BootstrapConfig config;
  config.confidence = 1.0;
  EXPECT_THROW(config.validate(), std::invalid_argument);
  config = {};
  config.resamples = 10;
  EXPECT_THROW(config.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace fpx::evaluation
