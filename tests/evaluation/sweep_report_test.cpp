// Reading and aggregating a hand-made sweep (synthetic_sweep.hpp); every
// expected number is worked out by hand from the values written there.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>

#include "evaluation/synthetic_sweep.hpp"
#include "fpx/evaluation/experiments/sweep_aggregate.hpp"
#include "fpx/evaluation/report/report.hpp"
#include "fpx/evaluation/report/svg_charts.hpp"
#include "fpx/geometry/input_error.hpp"

namespace fpx::evaluation {
namespace {

namespace fs = std::filesystem;

constexpr double kT1 = 12.706204736;  // t(0.975, 1 dof): two seeds

class SweepReport : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("fpx_sweep_report_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    test::write_synthetic_sweep(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

const PlannerAggregate& planner(const SweepAggregate& a, const std::string& name) {
  for (const PlannerAggregate& p : a.envs.at(0).planners)
    if (p.planner == name) return p;
  throw std::runtime_error("no planner " + name);
}

TEST_F(SweepReport, ReadsStatusOfEveryListedRun) {
  const SweepResults s = read_sweep(dir_);
  ASSERT_EQ(s.runs.size(), 5u);
  EXPECT_EQ(s.runs[2].status, RunStatus::kMissing);
  EXPECT_EQ(s.runs[0].status, RunStatus::kComplete);
  EXPECT_FALSE(s.runs[4].reloc.has_value());
  EXPECT_TRUE(s.runs[3].summary.diverged);
  // A directory without DONE is incomplete, not missing.
  fs::create_directories(dir_ / "runs/maze/rcp/seed-3.partial");
  EXPECT_EQ(read_sweep(dir_).runs[2].status, RunStatus::kIncomplete);
}

TEST_F(SweepReport, RelocalizationMeansAndIntervals) {
  const SweepAggregate a = aggregate_sweep(read_sweep(dir_));
  const PlannerAggregate& rcp = planner(a, "rcp");
  EXPECT_EQ(rcp.listed, 3u);
  EXPECT_EQ(rcp.complete, 2u);
  ASSERT_TRUE(rcp.reloc);
  EXPECT_EQ(rcp.reloc->runs, 2u);
  EXPECT_DOUBLE_EQ(rcp.reloc->localized.mean, 12.0);             // (10 + 14) / 2
  EXPECT_NEAR(rcp.reloc->localized.std, std::sqrt(8.0), 1e-12);  // (4 + 4) / 1
  EXPECT_NEAR(rcp.reloc->localized.ci95_high, 12.0 + kT1 * 2.0, 1e-6);
  ASSERT_EQ(rcp.reloc->bins.size(), 8u);
  EXPECT_DOUBLE_EQ(rcp.reloc->bins[0].mean, 3.0);  // 2, 4
  EXPECT_NEAR(rcp.reloc->bins[0].ci95_low, 3.0 - kT1 * std::sqrt(2.0) / std::sqrt(2.0), 1e-6);
  EXPECT_DOUBLE_EQ(rcp.reloc->bins[7].mean, 1.0);  // 1, 1: no spread
  EXPECT_DOUBLE_EQ(rcp.reloc->bins[7].ci95_high, 1.0);
  const PlannerAggregate& dafp = planner(a, "dafp");
  EXPECT_EQ(dafp.diverged, 1u);
  ASSERT_TRUE(dafp.reloc);
  EXPECT_EQ(dafp.reloc->runs, 1u);  // seed 2 was not evaluated
  EXPECT_DOUBLE_EQ(dafp.reloc->localized.mean, 8.0);
  EXPECT_DOUBLE_EQ(dafp.reloc->localized.std, 0.0);
}

TEST_F(SweepReport, AteBoxesExcludeDivergedRuns) {
  const SweepAggregate a = aggregate_sweep(read_sweep(dir_));
  const AteAggregate& rcp = *planner(a, "rcp").ate;
  EXPECT_EQ(rcp.runs, 2u);
  EXPECT_DOUBLE_EQ(rcp.translation.q1, 0.75);
  EXPECT_DOUBLE_EQ(rcp.translation.median, 1.0);
  EXPECT_DOUBLE_EQ(rcp.translation.q3, 1.25);
  EXPECT_DOUBLE_EQ(rcp.rotation.median, 3.0);
  const AteAggregate& dafp = *planner(a, "dafp").ate;
  EXPECT_EQ(dafp.runs, 1u);
  EXPECT_EQ(dafp.excluded_diverged, 1u);
  EXPECT_DOUBLE_EQ(dafp.translation.median, 0.8);
}

TEST_F(SweepReport, CoverageMeanAndStdPerTimeStep) {
  const SweepAggregate a = aggregate_sweep(read_sweep(dir_));
  const CoverageAggregate& c = *planner(a, "rcp").coverage;
  ASSERT_EQ(c.t_s.size(), 4u);
  EXPECT_NEAR(c.free_mean[1], 0.2, 1e-12);             // 0.1, 0.3
  EXPECT_NEAR(c.free_std[1], std::sqrt(0.02), 1e-12);  // (0.01 + 0.01) / 1
  EXPECT_EQ(c.n[3], 1u);                               // seed 1 ends at t = 2
  EXPECT_NEAR(c.free_mean[3], 0.5, 1e-12);
  EXPECT_NEAR(c.final_free.mean, 0.35, 1e-12);  // 0.2, 0.5
  EXPECT_NEAR(c.final_free.std, std::sqrt(0.045), 1e-12);
  ASSERT_EQ(c.wall_mean.size(), 4u);  // only seed 2 has walls
  EXPECT_NEAR(c.wall_mean[2], 0.4, 1e-12);
  ASSERT_TRUE(c.final_wall);
  EXPECT_EQ(c.final_wall->n, 1u);
}

TEST_F(SweepReport, HeatMapAndFloorPlanLocalization) {
  const SweepAggregate a = aggregate_sweep(read_sweep(dir_));
  const KeyframeHeatMap& h = *a.envs[0].heat_map;
  ASSERT_EQ(h.planners.size(), 2u);
  EXPECT_EQ(h.queries, 20u);
  EXPECT_DOUBLE_EQ(h.mean_edges[0][5], 3.0);  // rcp: (5 % 3 + 2 * (5 % 3)) / 2
  EXPECT_DOUBLE_EQ(h.mean_edges[0][3], 0.0);
  EXPECT_DOUBLE_EQ(h.mean_edges[1][7], 1.0);  // dafp: one run, 1 everywhere
  EXPECT_DOUBLE_EQ(h.max_value, 3.0);
  const FloorPlanAggregate& f = *planner(a, "dafp").floorplan;
  EXPECT_EQ(f.runs, 2u);
  EXPECT_DOUBLE_EQ(f.floorplan_rmse.mean, 3.0);
  EXPECT_NEAR(f.floorplan_rmse.std, std::sqrt(2.0), 1e-12);
  EXPECT_DOUBLE_EQ(f.odometry_median.mean, 1.5);
  EXPECT_FALSE(planner(a, "rcp").floorplan.has_value());
}

TEST_F(SweepReport, PageHasEveryFigureAndListsMissingRuns) {
  const Report r = build_report(read_sweep(dir_), {}, "report.html");
  ASSERT_GE(r.files.size(), 5u);
  const std::string& html = r.files[0].content;
  for (const char* id : {"tab-reloc-maze", "fig-reloc-hist-maze", "fig-heatmap-maze",
                         "fig-ate-maze", "fig-coverage-maze", "fig-coverage-wall-maze",
                         "fig-maps-maze", "fig-floorplan-loc", "tab-runs-missing"})
    EXPECT_NE(html.find(std::string("id=\"") + id + "\""), std::string::npos) << id;
  EXPECT_NE(html.find("runs/maze/rcp/seed-3"), std::string::npos);
  EXPECT_NE(html.find("Re-localization not evaluated"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
}

TEST_F(SweepReport, InconsistentOrMalformedRunsAreInputErrors) {
  test::write_text(dir_ / "runs/maze/rcp/seed-2/reloc/reloc.json",
                   R"({"format":"fpx-reloc","queries":20,"localized":3,)"
                   R"("histogram":{"bin_edges_m":[0,1],"counts":[1,2]}})");
  EXPECT_THROW(aggregate_sweep(read_sweep(dir_)), geometry::InputError);  // other bin edges
  test::write_text(dir_ / "runs/maze/rcp/seed-2/reloc/reloc.json",
                   R"({"format":"fpx-reloc","queries":20,"localized":3,)"
                   R"("histogram":{"bin_edges_m":[0,1,2],"counts":[1,2]}})");
  EXPECT_THROW(read_sweep(dir_), geometry::InputError);  // a count missing
  test::write_text(dir_ / "runs/maze/rcp/seed-2/coverage.csv", "t_s,free_area_fraction\n0,x\n");
  EXPECT_THROW(read_sweep(dir_), geometry::InputError);
  fs::remove(dir_ / "manifest.json");
  EXPECT_THROW(read_sweep(dir_), geometry::InputError);
}

TEST(SvgCharts, NiceTicksAndViridis) {
  const std::vector<double> t = nice_ticks(0.0, 7.3, 5);
  ASSERT_GE(t.size(), 2u);
  EXPECT_DOUBLE_EQ(t.front(), 0.0);
  EXPECT_DOUBLE_EQ(t[1] - t[0], 2.0);
  EXPECT_GE(t.back(), 7.3);
  EXPECT_EQ(viridis(0.0), "#440154");
  EXPECT_EQ(viridis(1.0), "#fde725");
}

}  // namespace
}  // namespace fpx::evaluation
