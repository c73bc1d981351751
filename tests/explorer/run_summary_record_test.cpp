// summary.json written by run_summary.hpp and read back by run_summary_record.hpp:
// the fields the reader returns are the ones the writer was given.

#include "fpx/explorer/run_summary_record.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "fpx/explorer/run_summary.hpp"
#include "fpx/geometry/input_error.hpp"

namespace fpx::explorer {
namespace {

geometry::SE3 at(const Eigen::Vector3d& t) { return {Eigen::Quaterniond::Identity(), t}; }

// A short straight flight: truth along x, the estimate 0.1 m off in y.
SimulationResult straight_flight(double seconds) {
  SimulationResult r;
  for (int k = 0; k <= 10; ++k) {
    const double t = seconds * k / 10.0;
    r.ground_truth.push_back(t, at(Eigen::Vector3d(t, 0.0, 1.0)));
    r.estimate.push_back(t, at(Eigen::Vector3d(t, 0.1, 1.0)));
  }
  r.map = std::make_unique<VoxelMap>();
  r.stats.duration_s = seconds;
  r.stats.distance_m = seconds;
  r.loop_closures.accepted = 3;
  r.loop_closures.false_accepted = 1;
  return r;
}

RunIdentity identity() {
  RunIdentity run;
  run.environment = "warehouse";
  run.seed = 17;
  run.world_seed = 4242;
  run.wall_time_s = 2.0;
  return run;
}

TEST(RunSummaryRecord, ExplorationSummaryReadsBackWhatWasWritten) {
  ExploreResult result;
  result.simulation = straight_flight(30.0);
  result.simulation.diverged = true;
  result.observed_fraction = {0.0, 0.25, 0.625};
  result.observed_wall_fraction = {0.0, 0.5, 0.75};
  ExplorationRunInfo info;
  info.run = identity();
  info.planner = "uap";
  const std::string text = format_exploration_summary(info, result);

  const RunSummary s = parse_run_summary(text, "summary.json");
  EXPECT_EQ(s.format, RunFormat::kExploration);
  EXPECT_EQ(s.environment, "warehouse");
  EXPECT_EQ(s.planner, "uap");
  EXPECT_EQ(s.seed, 17u);
  EXPECT_EQ(s.world_seed, 4242u);
  EXPECT_TRUE(s.diverged);
  EXPECT_DOUBLE_EQ(s.simulated_s, 30.0);
  EXPECT_DOUBLE_EQ(s.free_area_fraction, 0.625);
  EXPECT_EQ(s.loop_closures_accepted, 3u);
  EXPECT_EQ(s.false_loop_closures_accepted, 1u);
  EXPECT_FALSE(s.localization.has_value());  // no floor-plan reference in this run
}

TEST(RunSummaryRecord, FloorPlanLocalizationReadsBackItsErrors) {
  ExploreResult result;
  result.simulation = straight_flight(10.0);
  result.observed_fraction = {0.5};
  result.observed_wall_fraction = {0.5};
  // The floor-plan reference 0.3 m off the truth in x, the odometry 0.4 m in y.
  for (int k = 0; k < 4; ++k) {
    const double t = k;
    result.floorplan_truth.push_back(t, at(Eigen::Vector3d(t, 0.0, 1.0)));
    result.floorplan_estimate.push_back(t, at(Eigen::Vector3d(t + 0.3, 0, 1.0)));
    result.floorplan_odometry.push_back(t, at(Eigen::Vector3d(t, 0.4, 1.0)));
  }
  ExplorationRunInfo info;
  info.run = identity();
  info.planner = "dafp";
  const RunSummary s = parse_run_summary(format_exploration_summary(info, result), "s.json");
  ASSERT_TRUE(s.localization.has_value());
  EXPECT_EQ(s.localization->samples, 4u);
  EXPECT_NEAR(s.localization->floorplan.rmse_m, 0.3, 1e-12);
  EXPECT_NEAR(s.localization->floorplan.median_m, 0.3, 1e-12);
  EXPECT_NEAR(s.localization->odometry.rmse_m, 0.4, 1e-12);
}

TEST(RunSummaryRecord, SimulationSummaryReadsBackWhatWasWritten) {
  const SimulationResult result = straight_flight(12.0);
  SimulationRunInfo info;
  info.run = identity();
  info.trajectory = "route.tum";
  const RunSummary s =
      parse_run_summary(format_simulation_summary(info, result, 0.05), "summary.json");
  EXPECT_EQ(s.format, RunFormat::kSimulation);
  EXPECT_EQ(s.environment, "warehouse");
  EXPECT_TRUE(s.planner.empty());
  EXPECT_EQ(s.seed, 17u);
  EXPECT_EQ(s.world_seed, 4242u);
  EXPECT_FALSE(s.diverged);
  EXPECT_DOUBLE_EQ(s.simulated_s, 12.0);
}

TEST(RunSummaryRecord, BadSummariesNameTheFileAndTheKey) {
  const auto message = [](const std::string& text) {
    try {
      parse_run_summary(text, "run/summary.json");
    } catch (const geometry::InputError& e) {
      return e.file() + ": " + e.what();
    }
    return std::string("no error");
  };
  EXPECT_NE(message("[1, 2]").find("run/summary.json: not a JSON object"), std::string::npos);
  EXPECT_NE(message("{\"format\": \"fpx-reloc\"}").find("'fpx-reloc' is not fpx-exploration"),
            std::string::npos);
  const std::string no_seed =
      R"({"format": "fpx-simulation", "environment": "maze", "world_seed": 1})";
  EXPECT_NE(message(no_seed).find("missing key 'seed'"), std::string::npos);
  const std::string bad_diverged =
      R"({"format": "fpx-simulation", "environment": "maze", "seed": 1, "world_seed": 1,
          "diverged": 0, "simulated_s": 1})";
  EXPECT_NE(message(bad_diverged).find("'diverged' must be true or false"), std::string::npos);
}

}  // namespace
}  // namespace fpx::explorer
