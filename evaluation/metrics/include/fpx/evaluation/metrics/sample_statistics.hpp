#pragma once
// Statistics of a small sample over seeds (a sweep's runs): mean, sample
// standard deviation, the 95 % confidence interval of the mean with Student's
// t quantile, and box-plot figures (quartiles as numpy's default linear
// interpolation, whiskers at 1.5 IQR, outliers), as matplotlib draws them.

#include <cstddef>
#include <span>
#include <vector>

namespace fpx::evaluation {

/// Quantile of Student's t distribution with `dof` degrees of freedom:
/// t such that P(T <= t) = p. Requires 0 < p < 1 and dof > 0.
double student_t_quantile(double p, double dof);

/// Mean, sample standard deviation (ddof 1) and the 95 % confidence interval
/// of the mean, mean -+ t(0.975, n - 1) * std / sqrt(n).
struct MeanInterval {
  std::size_t n = 0;       ///< sample size
  double mean = 0.0;       ///< arithmetic mean [unit of the sample]
  double std = 0.0;        ///< sample standard deviation, ddof 1; 0 when n == 1
  double ci95_low = 0.0;   ///< lower end of the 95 % CI of the mean; == mean when n == 1
  double ci95_high = 0.0;  ///< upper end of the 95 % CI of the mean; == mean when n == 1
};

/// Throws std::invalid_argument on an empty sample.
MeanInterval mean_interval(std::span<const double> sample);

/// numpy.quantile(sample, q) with the default "linear" method (Hyndman-Fan type 7).
/// Throws std::invalid_argument on an empty sample or q outside [0, 1].
double quantile(std::span<const double> sample, double q);

/// A box plot's figures (matplotlib.boxplot defaults, whis = 1.5).
struct BoxStatistics {
  std::size_t n = 0;
  double q1 = 0.0;               ///< 25 % quantile
  double median = 0.0;           ///< 50 % quantile
  double q3 = 0.0;               ///< 75 % quantile
  double whisker_low = 0.0;      ///< smallest value >= q1 - 1.5 IQR
  double whisker_high = 0.0;     ///< largest value <= q3 + 1.5 IQR
  std::vector<double> outliers;  ///< values beyond the whiskers, ascending
  double min = 0.0;
  double max = 0.0;
};

/// Throws std::invalid_argument on an empty sample.
BoxStatistics box_statistics(std::span<const double> sample);

}  // namespace fpx::evaluation
