#pragma once
// The numbers behind every table and figure of `fpx report`, aggregated over
// the seeds of each (environment, planner) of a sweep:
//  - re-localization: queries localized (mean, std) and the error histogram
//    (per bin: mean over seeds and the 95 % CI of the mean, t distribution),
//  - runs diverged, ATE translation / rotation RMSE box plots (diverged runs
//    excluded, as in the seed thesis' Figure 6.7),
//  - coverage over time (mean, std per time step) and the time to cover a
//    share of the free area (BaselineConfig::coverage_fraction),
//  - localized keyframes (queries.csv `edges`) per query: mean over seeds,
//  - floor-plan localization error against odometry (dafp* runs),
//  - every planner against the baseline planner, seed by seed (baseline_comparison.hpp).

#include <optional>
#include <string>
#include <vector>

#include "fpx/evaluation/experiments/baseline_comparison.hpp"
#include "fpx/evaluation/experiments/sweep_results.hpp"
#include "fpx/evaluation/metrics/sample_statistics.hpp"

namespace fpx::evaluation {

struct RelocAggregate {
  std::size_t runs = 0;                  ///< runs with reloc.json
  std::size_t queries = 0;               ///< queries per run
  std::vector<double> localized_values;  ///< per run, in manifest order
  MeanInterval localized;
  std::vector<double> bin_edges_m;  ///< lower edges; the last bin is open
  std::vector<MeanInterval> bins;   ///< queries per bin over the runs
};

struct AteAggregate {
  std::size_t runs = 0;               ///< runs with ate.json that did not diverge
  std::size_t excluded_diverged = 0;  ///< runs with ate.json that diverged (not in the boxes)
  std::vector<double> translation_rmse_m;
  std::vector<double> rotation_rmse_deg;
  BoxStatistics translation;  ///< valid when runs > 0
  BoxStatistics rotation;     ///< valid when runs > 0
};

struct CoverageAggregate {
  std::size_t runs = 0;
  std::vector<double> t_s;        ///< time steps of the curve [s]
  std::vector<std::size_t> n;     ///< runs that reach each time step
  std::vector<double> free_mean;  ///< free_area_fraction, 0..1
  std::vector<double> free_std;   ///< sample std (ddof 1; 0 with one run)
  std::vector<double> wall_mean;  ///< wall_length_fraction; empty when no run has it
  std::vector<double> wall_std;
  MeanInterval final_free;  ///< each run's last row
  std::optional<MeanInterval> final_wall;
  double coverage_fraction = 0.9;  ///< BaselineConfig::coverage_fraction [-]
  /// Time to cover coverage_fraction of the free area over the runs that do
  /// (its n: how many; runs - n never do) [s]; absent when none does.
  std::optional<MeanInterval> time_to_fraction;
};

struct FloorPlanAggregate {
  std::size_t runs = 0;
  std::vector<std::int64_t> seeds;
  std::vector<double> floorplan_median_m, floorplan_rmse_m;
  std::vector<double> odometry_median_m, odometry_rmse_m;
  MeanInterval floorplan_median, floorplan_rmse, odometry_median, odometry_rmse;
};

struct PlannerAggregate {
  std::string planner;
  std::size_t listed = 0;    ///< runs in the manifest
  std::size_t complete = 0;  ///< runs with DONE
  std::size_t diverged = 0;  ///< complete runs whose summary says diverged
  std::optional<RelocAggregate> reloc;
  std::optional<AteAggregate> ate;
  std::optional<CoverageAggregate> coverage;
  std::optional<FloorPlanAggregate> floorplan;
};

/// Mean localized keyframes per query (rows = planners with queries.csv).
struct KeyframeHeatMap {
  std::size_t queries = 0;
  std::vector<std::string> planners;
  std::vector<std::size_t> runs;                ///< per planner
  std::vector<std::vector<double>> mean_edges;  ///< [planner][query]
  double max_value = 0.0;
};

struct EnvironmentAggregate {
  std::string env;
  std::vector<PlannerAggregate> planners;  ///< manifest order, planners with listed runs
  std::optional<KeyframeHeatMap> heat_map;
  std::optional<BaselineComparison> baseline;  ///< absent: no baseline run in the environment
};

struct AggregateConfig {
  std::size_t max_coverage_points = 400;  ///< the coverage curve is thinned to this many steps
  BaselineConfig baseline;                ///< the planner every other one is compared with
};

struct SweepAggregate {
  std::vector<EnvironmentAggregate> envs;
};

/// Throws geometry::InputError(file) when runs of one environment disagree
/// (histogram bin edges, number of queries).
SweepAggregate aggregate_sweep(const SweepResults& sweep, const AggregateConfig& config = {});

}  // namespace fpx::evaluation
