// Planners against a baseline over paired seeds, on sweep results built in
// memory: the numbers each ratio is made of are written out below.

#include "fpx/evaluation/experiments/baseline_comparison.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>

#include "evaluation/synthetic_sweep.hpp"
#include "fpx/evaluation/experiments/sweep_aggregate.hpp"

namespace fpx::evaluation {
namespace {

// A complete run whose first histogram bin (0-1 m) holds `under_1m` queries of
// `localized`, and which covered `free` of the free area.
RunResult run(const std::string& planner, std::int64_t seed, double under_1m, int localized,
              double free) {
  RunResult r;
  r.env = "maze";
  r.planner = planner;
  r.seed = seed;
  r.status = RunStatus::kComplete;
  r.summary.free_area_fraction = free;
  RunReloc reloc;
  reloc.queries = 100;
  reloc.localized = static_cast<std::size_t>(localized);
  reloc.bin_edges_m = {0, 1, 2};
  reloc.counts = {under_1m, localized - under_1m, 0};
  r.reloc = reloc;
  return r;
}

// Six seeds; "better" has 1.5x rcp's queries under 1 m on every seed but one, the
// same localized queries, and the same coverage.
SweepResults six_seeds() {
  SweepResults s;
  s.envs = {"maze"};
  s.planners = {"rcp", "better", "idle"};
  const double rcp_under[] = {20, 30, 24, 18, 26, 22};
  for (std::int64_t seed = 1; seed <= 6; ++seed) {
    const double u = rcp_under[seed - 1];
    s.seeds.push_back(seed);
    s.runs.push_back(run("rcp", seed, u, 60, 0.8));
    s.runs.push_back(run("better", seed, seed == 4 ? u : 1.5 * u, 60, 0.8));
    s.runs.push_back(run("idle", seed, 0, 0, 0.1));
  }
  return s;
}

const BaselineRatio& find(const BaselineComparison& c, const std::string& planner,
                          RatioMetric metric) {
  for (const BaselineRatio& r : c.ratios)
    if (r.planner == planner && r.metric == metric) return r;
  throw std::runtime_error("no ratio for " + planner);
}

TEST(BaselineComparison, RatiosPairTheSeeds) {
  const auto c = compare_with_baseline(six_seeds(), "maze", {});
  ASSERT_TRUE(c);
  EXPECT_EQ(c->baseline, "rcp");
  ASSERT_EQ(c->ratios.size(), 8u);  // two planners x four metrics
  const BaselineRatio& under = find(*c, "better", RatioMetric::kQueriesUnder1m);
  EXPECT_EQ(under.pairs, 6u);
  ASSERT_TRUE(under.interval);
  // sum(better) = 1.5 * (140 - 18) + 18 = 201, sum(rcp) = 140.
  EXPECT_DOUBLE_EQ(under.interval->ratio, 201.0 / 140.0);
  EXPECT_EQ(under.verdict, RatioVerdict::kHigher);
  // The same numbers through the bootstrap directly.
  const std::vector<double> a = {30, 45, 36, 18, 39, 33}, b = {20, 30, 24, 18, 26, 22};
  const auto direct = paired_ratio_interval(a, b, {});
  ASSERT_TRUE(direct);
  EXPECT_DOUBLE_EQ(under.interval->low, direct->low);
  EXPECT_DOUBLE_EQ(under.interval->high, direct->high);

  const BaselineRatio& localized = find(*c, "better", RatioMetric::kQueriesLocalized);
  EXPECT_DOUBLE_EQ(localized.interval->ratio, 1.0);
  EXPECT_EQ(localized.verdict, RatioVerdict::kNotSeparable);
  EXPECT_EQ(find(*c, "idle", RatioMetric::kFinalFreeArea).verdict, RatioVerdict::kLower);
}

TEST(BaselineComparison, MissingSeedsAndZeroBaselines) {
  SweepResults s = six_seeds();
  // Only two of rcp's seeds complete: too few pairs for an interval.
  for (RunResult& r : s.runs)
    if (r.planner == "rcp" && r.seed > 2) r.status = RunStatus::kMissing;
  auto c = compare_with_baseline(s, "maze", {});
  ASSERT_TRUE(c);
  const BaselineRatio& few = find(*c, "better", RatioMetric::kQueriesUnder1m);
  EXPECT_EQ(few.pairs, 2u);
  EXPECT_EQ(few.verdict, RatioVerdict::kTooFewSeeds);
  EXPECT_FALSE(few.interval);
  // idle as the baseline: it localized nothing, so no ratio exists.
  BaselineConfig config;
  config.planner = "idle";
  c = compare_with_baseline(six_seeds(), "maze", config);
  ASSERT_TRUE(c);
  EXPECT_EQ(find(*c, "rcp", RatioMetric::kQueriesUnder1m).verdict, RatioVerdict::kUndefined);
  EXPECT_EQ(find(*c, "rcp", RatioMetric::kFinalFreeArea).verdict, RatioVerdict::kHigher);
  // No baseline in the environment, or none asked for.
  config.planner = "fuel";
  EXPECT_FALSE(compare_with_baseline(six_seeds(), "maze", config));
  config.planner = "";
  EXPECT_FALSE(compare_with_baseline(six_seeds(), "maze", config));
}

// Coverage rising linearly, (t + 0.25 s) / t_full up to 1, one row per second
// up to `t_end`: a fraction f of whole seconds f t_full is first reached at
// that second (the row before has 1 / t_full less), away from rounding.
CoverageSeries linear_coverage(double t_full, double t_end) {
  CoverageSeries c;
  for (double t = 0.0; t <= t_end; t += 1.0) {
    c.t_s.push_back(t);
    c.free_area_fraction.push_back(std::min(1.0, (t + 0.25) / t_full));
  }
  return c;
}

TEST(BaselineComparison, TheTimeToCoverAShareIsTheFirstRowAtIt) {
  // 0.9 of 1000 s is reached at 900 s (0.90025); the row at 899 s has 0.89925.
  EXPECT_EQ(time_to_free_area(linear_coverage(1000.0, 1200.0), 0.9), 900.0);
  EXPECT_EQ(time_to_free_area(linear_coverage(1000.0, 1200.0), 1.0), 1000.0);
  EXPECT_FALSE(time_to_free_area(linear_coverage(1000.0, 800.0), 0.9));  // ends at 0.8
  EXPECT_FALSE(time_to_free_area(CoverageSeries{}, 0.9));
}

TEST(BaselineComparison, TimesPairTheSeedsWhereBothRunsGetThere) {
  SweepResults s = six_seeds();
  // rcp covers all in 2000 s on every seed (0.9 at 1800 s), "better" in
  // 1000 + 100 seed s (0.9 at 990, 1080, ..., 1440 s), but its seed 5 run
  // ends at 1300 s, short of its 1350 s.
  for (RunResult& r : s.runs) {
    if (r.planner == "rcp") r.coverage = linear_coverage(2000.0, 2400.0);
    if (r.planner == "better")
      r.coverage = linear_coverage(1000.0 + 100.0 * static_cast<double>(r.seed),
                                   r.seed == 5 ? 1300.0 : 2400.0);
  }
  const auto c = compare_with_baseline(s, "maze", {});
  ASSERT_TRUE(c);
  EXPECT_DOUBLE_EQ(c->coverage_fraction, 0.9);
  const BaselineRatio& t = find(*c, "better", RatioMetric::kTimeToFreeArea);
  EXPECT_EQ(t.pairs, 5u);
  EXPECT_EQ(t.short_of_fraction, 1u);
  ASSERT_TRUE(t.interval);
  // 0.9 x (1100 + 1200 + 1300 + 1400 + 1600) against 5 x 1800 s.
  const std::vector<double> a = {990, 1080, 1170, 1260, 1440}, b(5, 1800.0);
  EXPECT_DOUBLE_EQ(t.interval->ratio, (990.0 + 1080 + 1170 + 1260 + 1440) / 9000.0);
  const auto direct = paired_ratio_interval(a, b, {});
  ASSERT_TRUE(direct);
  EXPECT_DOUBLE_EQ(t.interval->low, direct->low);
  EXPECT_DOUBLE_EQ(t.interval->high, direct->high);
  EXPECT_EQ(t.verdict, RatioVerdict::kLower);
  // idle has no coverage series: no pairs, none counted as short.
  const BaselineRatio& idle = find(*c, "idle", RatioMetric::kTimeToFreeArea);
  EXPECT_EQ(idle.pairs, 0u);
  EXPECT_EQ(idle.short_of_fraction, 0u);
  EXPECT_EQ(idle.verdict, RatioVerdict::kTooFewSeeds);
  // Another share: 0.5 of every run is reached on all six seeds.
  BaselineConfig half;
  half.coverage_fraction = 0.5;
  EXPECT_EQ(
      find(*compare_with_baseline(s, "maze", half), "better", RatioMetric::kTimeToFreeArea).pairs,
      6u);
  half.coverage_fraction = 0.0;
  EXPECT_THROW(compare_with_baseline(s, "maze", half), std::invalid_argument);
}

TEST(BaselineComparison, BinsThatDoNotSplitAtOneMetreGiveNoCount) {
  SweepResults s = six_seeds();
  for (RunResult& r : s.runs) r.reloc->bin_edges_m = {0, 2, 4};
  const auto c = compare_with_baseline(s, "maze", {});
  ASSERT_TRUE(c);
  EXPECT_EQ(find(*c, "better", RatioMetric::kQueriesUnder1m).pairs, 0u);
}

TEST(BaselineComparison, TheReportAggregatesIt) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("fpx_baseline_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  test::write_synthetic_sweep(dir);
  AggregateConfig config;
  config.baseline.min_pairs = 2;
  const SweepAggregate a = aggregate_sweep(read_sweep(dir), config);
  fs::remove_all(dir);
  ASSERT_TRUE(a.envs.at(0).baseline);
  const BaselineComparison& c = *a.envs[0].baseline;
  // dafp seed 2 has no re-localization: one pair only.
  EXPECT_EQ(find(c, "dafp", RatioMetric::kQueriesUnder1m).pairs, 1u);
  EXPECT_EQ(find(c, "dafp", RatioMetric::kQueriesUnder1m).verdict, RatioVerdict::kTooFewSeeds);
  // Every summary covers 0.5: the ratio is 1 on both seeds.
  const BaselineRatio& cov = find(c, "dafp", RatioMetric::kFinalFreeArea);
  EXPECT_EQ(cov.pairs, 2u);
  EXPECT_DOUBLE_EQ(cov.interval->low, 1.0);
  EXPECT_EQ(cov.verdict, RatioVerdict::kNotSeparable);
}

}  // namespace
}  // namespace fpx::evaluation
