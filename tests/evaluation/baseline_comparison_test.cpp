// Planners against a baseline over paired seeds, on sweep results built in
// memory: the numbers each ratio is made of are written out below.

#include "fpx/evaluation/experiments/baseline_comparison.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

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
  ASSERT_EQ(c->ratios.size(), 6u);  // two planners x three metrics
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
