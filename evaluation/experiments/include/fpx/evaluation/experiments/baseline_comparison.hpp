#pragma once
// Each planner of a sweep environment against a baseline planner (rcp by
// default), seed by seed: the ratio of means of queries re-localized within
// 1 m, of queries localized at all, of the free area covered at the end and
// of the time to cover a share of it, each with its paired bootstrap interval
// (bootstrap.hpp) and a verdict.

#include <optional>
#include <string>
#include <vector>

#include "fpx/evaluation/experiments/sweep_results.hpp"
#include "fpx/evaluation/metrics/bootstrap.hpp"

namespace fpx::evaluation {

enum class RatioMetric {
  kQueriesUnder1m,    ///< re-localization queries with error below 1 m (histogram bins)
  kQueriesLocalized,  ///< queries localized at all (reloc.json)
  kFinalFreeArea,     ///< free area fraction covered at the end (summary.json)
  /// Simulated time to cover BaselineConfig::coverage_fraction of the free
  /// area (coverage.csv); seeds where a run never gets there are left out.
  kTimeToFreeArea,
};
const char* to_string(RatioMetric metric);  ///< e.g. "queries_under_1m"

enum class RatioVerdict {
  kHigher,        ///< the whole interval is above 1
  kLower,         ///< the whole interval is below 1
  kNotSeparable,  ///< the interval contains 1
  kTooFewSeeds,   ///< fewer pairs than BaselineConfig::min_pairs
  kUndefined,     ///< the baseline's mean is 0: no ratio
};
const char* to_string(RatioVerdict verdict);  ///< e.g. "not separable"

struct BaselineConfig {
  std::string planner = "rcp";  ///< the baseline; empty: no comparison
  std::size_t min_pairs = 3;    ///< fewer seeds on both sides give no interval [-]
  /// kTimeToFreeArea's share of the free area, in (0, 1] [-].
  double coverage_fraction = 0.9;
  BootstrapConfig bootstrap;
  void validate() const;  ///< throws std::invalid_argument
};

struct BaselineRatio {
  std::string planner;
  RatioMetric metric = RatioMetric::kQueriesUnder1m;
  std::size_t pairs = 0;  ///< seeds with the metric on both sides
  /// kTimeToFreeArea: seeds both ran whose run on either side never covered
  /// the fraction (not in `pairs`); 0 for the other metrics [-].
  std::size_t short_of_fraction = 0;
  std::optional<RatioInterval> interval;  ///< set for kHigher, kLower, kNotSeparable
  RatioVerdict verdict = RatioVerdict::kTooFewSeeds;
};

struct BaselineComparison {
  std::string baseline;
  BootstrapConfig bootstrap;          ///< the resampling that gave the intervals
  double coverage_fraction = 0.9;     ///< kTimeToFreeArea's share of the free area [-]
  std::vector<BaselineRatio> ratios;  ///< planners in manifest order, then metrics in enum order
};

/// The first time of `coverage` whose free_area_fraction is at least
/// `fraction` [s]; none when it never is.
std::optional<double> time_to_free_area(const CoverageSeries& coverage, double fraction);

/// The comparison in one environment; empty when the baseline has no listed run
/// there. Only complete runs count; a seed pairs when both planners have it.
std::optional<BaselineComparison> compare_with_baseline(const SweepResults& sweep,
                                                        const std::string& env,
                                                        const BaselineConfig& config);

}  // namespace fpx::evaluation
