// ATE on TUM RGB-D freiburg1_xyz against the published evo / TUM-script values
// listed in ../shared/data/README.md (rounded to 6 decimals, compared within 1e-6).

#include <gtest/gtest.h>

#include <ostream>
#include <string>

#include "fpx/evaluation/metrics/association.hpp"
#include "fpx/evaluation/metrics/ate.hpp"
#include "fpx/geometry/trajectory_io.hpp"
#include "test_data.hpp"

namespace fpx::evaluation {
namespace {

struct Expected {
  const char* estimate;
  Alignment alignment;
  std::size_t pairs;
  double scale, rmse, mean, median, std, min, max;
};

// Readable in gtest's failure messages (instead of a byte dump).
void PrintTo(const Expected& c, std::ostream* os) { *os << c.estimate; }

// Rows of the table in data/README.md ("trajectories/").
constexpr Expected kExpected[] = {
    {"rgbdslam", Alignment::none, 786, 1.0, 0.020078, 0.018063, 0.016522, 0.008765, 0.001256,
     0.043289},
    {"rgbdslam", Alignment::se3, 786, 1.0, 0.013473, 0.012029, 0.011176, 0.006068, 0.000939,
     0.034727},
    {"rgbdslam", Alignment::sim3, 786, 1.007924, 0.013394, 0.011993, 0.011125, 0.005964, 0.000721,
     0.034810},
    {"rgbdslam", Alignment::posyaw, 786, 1.0, 0.014047, 0.012741, 0.012283, 0.005915, 0.001372,
     0.034058},
    {"ORB_kf_mono", Alignment::sim3, 32, 1.105622, 0.009755, 0.008219, 0.007909, 0.005254, 0.001877,
     0.027924},
};

class AteReference : public ::testing::TestWithParam<Expected> {};

TEST_P(AteReference, MatchesPublishedValues) {
  FPX_REQUIRE_DATA("trajectories");
  const Expected& e = GetParam();
  const auto dir = fpx::test::data_dir() / "trajectories";
  const geometry::Trajectory gt =
      geometry::read_tum((dir / "freiburg1_xyz-groundtruth.txt").string());
  const geometry::Trajectory est =
      geometry::read_tum((dir / ("freiburg1_xyz-" + std::string(e.estimate) + ".txt")).string());
  const Association matches = associate_by_time(gt, est, {.max_dt = 0.02, .offset = 0.0});
  const SynchronizedPair sync = synchronize(gt, est, matches);
  const AteResult r = compute_ate(sync.a, sync.b, {.alignment = e.alignment});

  constexpr double kTol = 1e-6;
  EXPECT_EQ(r.pairs, e.pairs);
  EXPECT_NEAR(r.alignment.scale, e.scale, kTol);
  EXPECT_NEAR(r.translation.rmse, e.rmse, kTol);
  EXPECT_NEAR(r.translation.mean, e.mean, kTol);
  EXPECT_NEAR(r.translation.median, e.median, kTol);
  EXPECT_NEAR(r.translation.std, e.std, kTol);
  EXPECT_NEAR(r.translation.min, e.min, kTol);
  EXPECT_NEAR(r.translation.max, e.max, kTol);
  // sse is not tabulated; it is tied to rmse by sse = n rmse^2.
  EXPECT_NEAR(r.translation.sse, r.pairs * r.translation.rmse * r.translation.rmse, 1e-12);
  std::printf(
      "%s %s: pairs %zu scale %.9f rmse %.9f mean %.9f median %.9f std %.9f min %.9f "
      "max %.9f | rot rmse %.6f deg\n",
      e.estimate, to_string(e.alignment), r.pairs, r.alignment.scale, r.translation.rmse,
      r.translation.mean, r.translation.median, r.translation.std, r.translation.min,
      r.translation.max, r.rotation_deg.rmse);
}

INSTANTIATE_TEST_SUITE_P(Freiburg1Xyz, AteReference, ::testing::ValuesIn(kExpected),
                         [](const auto& info) {
                           return std::string(info.param.estimate == std::string("rgbdslam")
                                                  ? "rgbdslam_"
                                                  : "orb_kf_mono_") +
                                  to_string(info.param.alignment);
                         });

}  // namespace
}  // namespace fpx::evaluation
