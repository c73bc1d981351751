// Error statistics on lists whose numpy values are worked out by hand.

#include "fpx/evaluation/metrics/statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace fpx::evaluation {
namespace {

TEST(Statistics, EvenCountUsesMeanOfMiddleValuesAndPopulationStd) {
  const std::vector<double> e = {4.0, 1.0, 3.0, 2.0};
  const ErrorStatistics s = compute_statistics(e);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(1.25));  // numpy.std: sum (e - 2.5)^2 / 4 = 1.25
  EXPECT_DOUBLE_EQ(s.sse, 30.0);
  EXPECT_DOUBLE_EQ(s.rmse, std::sqrt(7.5));
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.max, 4.0);
}

TEST(Statistics, OddCountAndSingleValue) {
  const std::vector<double> e = {5.0, 0.0, 1.0};
  EXPECT_DOUBLE_EQ(compute_statistics(e).median, 1.0);
  const std::vector<double> one = {0.5};
  const ErrorStatistics s = compute_statistics(one);
  EXPECT_DOUBLE_EQ(s.rmse, 0.5);
  EXPECT_DOUBLE_EQ(s.std, 0.0);
  EXPECT_THROW(compute_statistics(std::vector<double>{}), std::invalid_argument);
}

}  // namespace
}  // namespace fpx::evaluation
