// Sample statistics over seeds against values worked out by hand and
// Student's t tables (e.g. scipy.stats.t.ppf).

#include "fpx/evaluation/metrics/sample_statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace fpx::evaluation {
namespace {

TEST(StudentT, QuantilesMatchTables) {
  EXPECT_NEAR(student_t_quantile(0.975, 1), 12.706204736, 1e-8);
  EXPECT_NEAR(student_t_quantile(0.975, 2), 4.302652730, 1e-8);
  EXPECT_NEAR(student_t_quantile(0.975, 4), 2.776445105, 1e-8);
  EXPECT_NEAR(student_t_quantile(0.975, 7), 2.364624252, 1e-8);
  EXPECT_NEAR(student_t_quantile(0.975, 30), 2.042272456, 1e-8);
  EXPECT_NEAR(student_t_quantile(0.95, 10), 1.812461123, 1e-8);
  EXPECT_NEAR(student_t_quantile(0.025, 4), -2.776445105, 1e-8);
  EXPECT_DOUBLE_EQ(student_t_quantile(0.5, 3), 0.0);
  EXPECT_NEAR(student_t_quantile(0.975, 1e6), 1.959966, 1e-5);  // the normal limit
  EXPECT_THROW(student_t_quantile(1.0, 3), std::invalid_argument);
  EXPECT_THROW(student_t_quantile(0.9, 0), std::invalid_argument);
}

TEST(MeanInterval, KnownSample) {
  // mean 5, squared deviations 9 1 1 1 0 0 4 16 = 32, sample variance 32 / 7.
  const std::vector<double> x = {2, 4, 4, 4, 5, 5, 7, 9};
  const MeanInterval m = mean_interval(x);
  EXPECT_EQ(m.n, 8u);
  EXPECT_DOUBLE_EQ(m.mean, 5.0);
  EXPECT_NEAR(m.std, std::sqrt(32.0 / 7.0), 1e-12);
  const double half = 2.364624252 * std::sqrt(32.0 / 7.0) / std::sqrt(8.0);  // t(0.975, 7)
  EXPECT_NEAR(m.ci95_low, 5.0 - half, 1e-8);
  EXPECT_NEAR(m.ci95_high, 5.0 + half, 1e-8);
}

TEST(MeanInterval, TwoSeedsAndOne) {
  const std::vector<double> two = {10, 14};  // std sqrt(8), half width 12.706 * sqrt(8) / sqrt(2)
  const MeanInterval m = mean_interval(two);
  EXPECT_DOUBLE_EQ(m.mean, 12.0);
  EXPECT_NEAR(m.std, std::sqrt(8.0), 1e-12);
  EXPECT_NEAR(m.ci95_high - m.mean, 2.0 * 12.706204736, 1e-7);
  const std::vector<double> one = {3.5};
  const MeanInterval s = mean_interval(one);
  EXPECT_DOUBLE_EQ(s.mean, 3.5);
  EXPECT_DOUBLE_EQ(s.std, 0.0);
  EXPECT_DOUBLE_EQ(s.ci95_low, 3.5);
  EXPECT_DOUBLE_EQ(s.ci95_high, 3.5);
  EXPECT_THROW(mean_interval(std::vector<double>{}), std::invalid_argument);
}

TEST(Quantile, NumpyLinear) {
  const std::vector<double> x = {4, 1, 3, 2};  // sorted 1 2 3 4, h = q * 3
  EXPECT_DOUBLE_EQ(quantile(x, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(quantile(x, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile(x, 0.75), 3.25);
  EXPECT_DOUBLE_EQ(quantile(x, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile(x, 1.0), 4.0);
  EXPECT_THROW(quantile(x, 1.5), std::invalid_argument);
}

TEST(BoxStatistics, WhiskersAndOutliers) {
  // q1 2, q3 4, IQR 2: fences -1 and 7, so 100 is an outlier and the whiskers end at 1 and 4.
  const std::vector<double> x = {3, 100, 1, 4, 2};
  const BoxStatistics b = box_statistics(x);
  EXPECT_EQ(b.n, 5u);
  EXPECT_DOUBLE_EQ(b.q1, 2.0);
  EXPECT_DOUBLE_EQ(b.median, 3.0);
  EXPECT_DOUBLE_EQ(b.q3, 4.0);
  EXPECT_DOUBLE_EQ(b.whisker_low, 1.0);
  EXPECT_DOUBLE_EQ(b.whisker_high, 4.0);
  ASSERT_EQ(b.outliers.size(), 1u);
  EXPECT_DOUBLE_EQ(b.outliers[0], 100.0);
  EXPECT_DOUBLE_EQ(b.max, 100.0);
  const std::vector<double> two = {0.5, 1.5};  // q1 0.75, median 1, q3 1.25; no outliers
  const BoxStatistics c = box_statistics(two);
  EXPECT_DOUBLE_EQ(c.q1, 0.75);
  EXPECT_DOUBLE_EQ(c.q3, 1.25);
  EXPECT_DOUBLE_EQ(c.whisker_low, 0.5);
  EXPECT_DOUBLE_EQ(c.whisker_high, 1.5);
  EXPECT_TRUE(c.outliers.empty());
}

}  // namespace
}  // namespace fpx::evaluation
