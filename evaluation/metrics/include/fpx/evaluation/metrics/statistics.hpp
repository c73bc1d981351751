#pragma once
// Summary statistics of a list of errors, as evo and the TUM scripts report them.

#include <span>

namespace fpx::evaluation {

struct ErrorStatistics {
  double rmse = 0.0;    ///< sqrt(sse / n)
  double mean = 0.0;    ///< arithmetic mean
  double median = 0.0;  ///< numpy.median: mean of the two middle values when n is even
  double std = 0.0;     ///< population standard deviation (numpy.std, ddof 0)
  double min = 0.0;
  double max = 0.0;
  double sse = 0.0;  ///< sum of squared errors
};

/// Throws std::invalid_argument on an empty list.
ErrorStatistics compute_statistics(std::span<const double> errors);

}  // namespace fpx::evaluation
