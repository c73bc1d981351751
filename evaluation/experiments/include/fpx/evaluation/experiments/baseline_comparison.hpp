#pragma once
// Each planner of a sweep environment against a baseline planner (rcp by
// default), seed by seed: the ratio of means of queries re-localized within
// 1 m, of queries localized at all and of the free area covered at the end,
// each with its paired bootstrap interval (bootstrap.hpp) and a verdict.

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
  BootstrapConfig bootstrap;
  void validate() const;  ///< throws std::invalid_argument
};

struct BaselineRatio {
  std::string planner;
  RatioMetric metric = RatioMetric::kQueriesUnder1m;
  std::size_t pairs = 0;                  ///< seeds with the metric on both sides
  std::optional<RatioInterval> interval;  ///< set for kHigher, kLower, kNotSeparable
  RatioVerdict verdict = RatioVerdict::kTooFewSeeds;
};

struct BaselineComparison {
  std::string baseline;
  BootstrapConfig bootstrap;          ///< the resampling that gave the intervals
  std::vector<BaselineRatio> ratios;  ///< planners in manifest order, then metrics in enum order
};

/// The comparison in one environment; empty when the baseline has no listed run
/// there. Only complete runs count; a seed pairs when both planners have it.
std::optional<BaselineComparison> compare_with_baseline(const SweepResults& sweep,
                                                        const std::string& env,
                                                        const BaselineConfig& config);

}  // namespace fpx::evaluation
