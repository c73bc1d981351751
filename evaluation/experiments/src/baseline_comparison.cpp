#include "fpx/evaluation/experiments/baseline_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

namespace fpx::evaluation {

namespace {

constexpr RatioMetric kMetrics[] = {RatioMetric::kQueriesUnder1m, RatioMetric::kQueriesLocalized,
                                    RatioMetric::kFinalFreeArea, RatioMetric::kTimeToFreeArea};

// Queries in the histogram bins that end at or below 1 m; empty when the bins
// do not split at 1 m (the last bin is open).
std::optional<double> queries_under_1m(const RunReloc& reloc) {
  constexpr double kLimit_m = 1.0, kSlack_m = 1e-9;
  const auto& edges = reloc.bin_edges_m;
  double count = 0.0;
  for (std::size_t i = 0; i + 1 < edges.size(); ++i) {
    if (edges[i + 1] > kLimit_m + kSlack_m) {
      if (i == 0 || std::abs(edges[i] - kLimit_m) > kSlack_m) return std::nullopt;
      return count;
    }
    count += reloc.counts[i];
  }
  return std::nullopt;
}

std::optional<double> metric_of(const RunResult& run, RatioMetric metric, double fraction) {
  switch (metric) {
    case RatioMetric::kQueriesUnder1m:
      return run.reloc ? queries_under_1m(*run.reloc) : std::nullopt;
    case RatioMetric::kQueriesLocalized:
      return run.reloc ? std::optional<double>(static_cast<double>(run.reloc->localized))
                       : std::nullopt;
    case RatioMetric::kFinalFreeArea:
      return run.summary.free_area_fraction;
    case RatioMetric::kTimeToFreeArea:
      return run.coverage ? time_to_free_area(*run.coverage, fraction) : std::nullopt;
  }
  return std::nullopt;
}

// seed -> the planner's complete run in the environment.
std::map<std::int64_t, const RunResult*> complete_runs(const SweepResults& sweep,
                                                       const std::string& env,
                                                       const std::string& planner) {
  std::map<std::int64_t, const RunResult*> runs;
  for (const RunResult& r : sweep.runs)
    if (r.env == env && r.planner == planner && r.status == RunStatus::kComplete) runs[r.seed] = &r;
  return runs;
}

// The manifest lists runs of the planner in the environment (complete or not).
bool has_listed_runs(const SweepResults& sweep, const std::string& env,
                     const std::string& planner) {
  return std::any_of(sweep.runs.begin(), sweep.runs.end(),
                     [&](const RunResult& r) { return r.env == env && r.planner == planner; });
}

BaselineRatio compare(const std::map<std::int64_t, const RunResult*>& planner,
                      const std::map<std::int64_t, const RunResult*>& baseline, RatioMetric metric,
                      const BaselineConfig& config) {
  BaselineRatio out;
  out.metric = metric;
  std::vector<double> a, b;
  for (const auto& [seed, run] : planner) {
    const auto other = baseline.find(seed);
    if (other == baseline.end()) continue;
    const double f = config.coverage_fraction;
    const auto va = metric_of(*run, metric, f), vb = metric_of(*other->second, metric, f);
    if (!va || !vb) {
      // Both have a coverage series, and one of them never covers the fraction.
      if (metric == RatioMetric::kTimeToFreeArea && run->coverage && other->second->coverage)
        ++out.short_of_fraction;
      continue;
    }
    a.push_back(*va);
    b.push_back(*vb);
  }
  out.pairs = a.size();
  if (out.pairs < config.min_pairs) return out;  // kTooFewSeeds
  out.interval = paired_ratio_interval(a, b, config.bootstrap);
  if (!out.interval)
    out.verdict = RatioVerdict::kUndefined;
  else if (out.interval->low > 1.0)
    out.verdict = RatioVerdict::kHigher;
  else if (out.interval->high < 1.0)
    out.verdict = RatioVerdict::kLower;
  else
    out.verdict = RatioVerdict::kNotSeparable;
  return out;
}

}  // namespace

const char* to_string(RatioMetric metric) {
  switch (metric) {
    case RatioMetric::kQueriesUnder1m:
      return "queries_under_1m";
    case RatioMetric::kQueriesLocalized:
      return "queries_localized";
    case RatioMetric::kFinalFreeArea:
      return "final_free_area";
    case RatioMetric::kTimeToFreeArea:
      return "time_to_free_area";
  }
  return "?";
}

const char* to_string(RatioVerdict verdict) {
  switch (verdict) {
    case RatioVerdict::kHigher:
      return "higher";
    case RatioVerdict::kLower:
      return "lower";
    case RatioVerdict::kNotSeparable:
      return "not separable";
    case RatioVerdict::kTooFewSeeds:
      return "too few seeds";
    case RatioVerdict::kUndefined:
      return "undefined";
  }
  return "?";
}

std::optional<double> time_to_free_area(const CoverageSeries& coverage, double fraction) {
  for (std::size_t i = 0; i < coverage.t_s.size() && i < coverage.free_area_fraction.size(); ++i)
    if (coverage.free_area_fraction[i] >= fraction) return coverage.t_s[i];
  return std::nullopt;
}

void BaselineConfig::validate() const {
  if (min_pairs < 2)
    throw std::invalid_argument("baseline min_pairs must be at least 2, got " +
                                std::to_string(min_pairs));
  if (!(coverage_fraction > 0.0 && coverage_fraction <= 1.0))
    throw std::invalid_argument("baseline coverage_fraction must be in (0, 1], got " +
                                std::to_string(coverage_fraction));
  bootstrap.validate();
}

std::optional<BaselineComparison> compare_with_baseline(const SweepResults& sweep,
                                                        const std::string& env,
                                                        const BaselineConfig& config) {
  config.validate();
  if (config.planner.empty()) return std::nullopt;
  if (!has_listed_runs(sweep, env, config.planner)) return std::nullopt;
  BaselineComparison out;
  out.baseline = config.planner;
  out.bootstrap = config.bootstrap;
  out.coverage_fraction = config.coverage_fraction;
  const auto baseline = complete_runs(sweep, env, config.planner);
  for (const std::string& p : sweep.planners) {
    if (p == config.planner) continue;
    if (!has_listed_runs(sweep, env, p)) continue;
    const auto runs = complete_runs(sweep, env, p);
    for (RatioMetric m : kMetrics) {
      BaselineRatio r = compare(runs, baseline, m, config);
      r.planner = p;
      out.ratios.push_back(std::move(r));
    }
  }
  return out;
}

}  // namespace fpx::evaluation
