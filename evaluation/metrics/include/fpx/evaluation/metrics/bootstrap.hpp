#pragma once
// Paired percentile bootstrap of a ratio of means, for comparing a planner with
// a baseline over the same seeds (Efron & Tibshirani, An Introduction to the
// Bootstrap, ch. 13): the seeds are resampled with replacement, each resample's
// ratio mean(a*) / mean(b*) is computed from the pairs drawn, and the interval
// is the (1 - c) / 2 and (1 + c) / 2 quantiles of those ratios. Pairing keeps a
// seed's world (the same fidelity draws) on both sides of the ratio.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

namespace fpx::evaluation {

struct BootstrapConfig {
  std::size_t resamples = 10000;  ///< bootstrap resamples [-], >= 100
  double confidence = 0.95;       ///< two-sided level of the interval, in (0, 1)
  std::uint64_t seed = 1;         ///< seed of the resampling generator (std::mt19937_64)
  /// Throws std::invalid_argument naming the field out of range.
  void validate() const;
};

struct RatioInterval {
  std::size_t pairs = 0;  ///< seeds present on both sides
  double ratio = 0.0;     ///< mean(a) / mean(b) over the pairs [-]
  double low = 0.0;       ///< lower end of the percentile interval [-]
  double high = 0.0;      ///< upper end of the percentile interval [-]
  /// Resamples whose mean(b*) was 0 (no ratio); they are left out of the quantiles.
  std::size_t undefined_resamples = 0;
};

/// The interval of mean(a) / mean(b), a[i] and b[i] from the same seed. Empty when
/// mean(b) == 0 over the pairs or fewer than half the resamples have a ratio.
/// Throws std::invalid_argument when a and b differ in size or are empty.
std::optional<RatioInterval> paired_ratio_interval(std::span<const double> a,
                                                   std::span<const double> b,
                                                   const BootstrapConfig& config = {});

}  // namespace fpx::evaluation
