// Trajectory readers (TUM, route.json) and pose sampling.

#include "fpx/coverage/coverage_trajectory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "fpx/coverage/coverage_sampling.hpp"
#include "fpx/geometry/input_error.hpp"

namespace fpx::coverage {
namespace {

class TempFile {
 public:
  TempFile(const std::string& name, const std::string& text)
      : path_(std::filesystem::temp_directory_path() /
              ("fpx_cov_" + std::to_string(::getpid()) + "_" + name)) {
    std::ofstream(path_) << text;
  }
  ~TempFile() { std::filesystem::remove(path_); }
  std::string str() const { return path_.string(); }

 private:
  std::filesystem::path path_;
};

TEST(CoverageTrajectory, QuaternionYawOfRotationsAboutZ) {
  for (double yaw : {-3.0, -1.0, 0.0, 0.5, 2.5}) {
    EXPECT_NEAR(quaternion_yaw(0, 0, std::sin(yaw / 2), std::cos(yaw / 2)), yaw, 1e-12);
  }
  // A pitch of 0.3 about y after the yaw does not change the heading.
  const double yaw = 0.7, pitch = 0.3;
  const double qw = std::cos(yaw / 2) * std::cos(pitch / 2),
               qx = -std::sin(yaw / 2) * std::sin(pitch / 2);
  const double qy = std::cos(yaw / 2) * std::sin(pitch / 2),
               qz = std::sin(yaw / 2) * std::cos(pitch / 2);
  EXPECT_NEAR(quaternion_yaw(qx, qy, qz, qw), yaw, 1e-12);
}

TEST(CoverageTrajectory, ReadsTumWithCommentsAndCommas) {
  const double s = std::sin(0.25), c = std::cos(0.25);
  TempFile f("a.tum", "# t x y z qx qy qz qw\n\n1.0 1 2 0 0 0 0 1\n2.0,3,4,1.5,0,0," +
                          std::to_string(s) + "," + std::to_string(c) + "  # half a radian\n");
  const Trajectory t = read_coverage_trajectory(f.str(), {});
  ASSERT_EQ(t.poses.size(), 2u);
  EXPECT_DOUBLE_EQ(t.poses[1].t_s, 2.0);
  EXPECT_DOUBLE_EQ(t.poses[1].position.x(), 3.0);
  EXPECT_NEAR(t.poses[1].yaw_rad, 0.5, 1e-6);
}

TEST(CoverageTrajectory, BadTumFilesAreInputErrors) {
  EXPECT_THROW(read_tum_trajectory("/nonexistent/x.tum"), geometry::InputError);
  for (const char* text : {"1 2 3\n", "1 2 3 4 5 6 7 x\n", "1 0 0 0 0 0 0 1\n1 0 0 0 0 0 0 1\n",
                           "# only\n", "1 0 0 0 0 0 0 0\n", "1 0 0 0 0 0 0 1 9\n"}) {
    TempFile f("bad.tum", text);
    EXPECT_THROW(read_tum_trajectory(f.str()), geometry::InputError) << text;
  }
}

TEST(CoverageTrajectory, RouteHeadingFollowsMotionAndTurnsInPlace) {
  TempFile f("route.json",
             R"({"method": "x", "path": [[0, 0], [2, 0], [2, 0], [2, 3]], "length_m": 5})");
  const Trajectory t = read_coverage_trajectory(f.str(), {2.0, std::numbers::pi / 2.0});
  ASSERT_EQ(t.poses.size(), 4u);  // start, end of leg 1, turned at the corner, end of leg 2
  EXPECT_DOUBLE_EQ(t.poses[0].yaw_rad, 0.0);
  EXPECT_DOUBLE_EQ(t.poses[1].t_s, 1.0);
  EXPECT_NEAR(t.poses[2].yaw_rad, std::numbers::pi / 2.0, 1e-12);
  EXPECT_NEAR(t.poses[2].t_s, 2.0, 1e-12);  // 90 deg at 90 deg/s
  EXPECT_NEAR(t.poses[3].t_s, 3.5, 1e-12);
  EXPECT_TRUE(t.poses[2].position.isApprox(t.poses[1].position));
}

TEST(CoverageTrajectory, BadRoutesAreInputErrors) {
  for (const char* text : {"{", R"({"points": []})", R"({"path": []})", R"({"path": [[1]]})",
                           R"({"path": [["a", 1]]})"}) {
    TempFile f("bad.json", text);
    EXPECT_THROW(read_coverage_trajectory(f.str(), {}), geometry::InputError) << text;
  }
}

TEST(CoverageSampling, StepsByDistanceOrAngleWhicheverComesFirst) {
  Trajectory t;
  t.poses = {{0.0, {0, 0}, 0.0}, {1.0, {1, 0}, 0.0}, {2.0, {1, 0}, std::numbers::pi / 2.0}};
  SamplingConfig config;
  const auto samples = sample_trajectory(t, config);
  // 1 m at 0.25 m: 4 parts; 90 deg at 10 deg: 9 parts; plus the first pose.
  ASSERT_EQ(samples.size(), 14u);
  EXPECT_DOUBLE_EQ(samples[2].position.x(), 0.5);
  EXPECT_DOUBLE_EQ(samples[2].t_s, 0.5);
  EXPECT_DOUBLE_EQ(samples[4].distance_m, 1.0);
  EXPECT_NEAR(samples[5].yaw_rad, std::numbers::pi / 18.0, 1e-12);
  EXPECT_NEAR(samples.back().yaw_rad, std::numbers::pi / 2.0, 1e-12);
  // Yaw goes the short way round across +-pi.
  t.poses = {{0.0, {0, 0}, 3.0}, {1.0, {0, 0}, -3.0}};
  const auto wrap = sample_trajectory(t, config);
  // 2 pi - 6 = 0.283 rad = 16.2 deg: two parts of 8.1 deg, counter-clockwise.
  ASSERT_EQ(wrap.size(), 3u);
  EXPECT_NEAR(wrap[1].yaw_rad, 3.0 + 0.5 * (2.0 * std::numbers::pi - 6.0), 1e-12);
  EXPECT_NEAR(wrap[2].yaw_rad, 3.0 + (2.0 * std::numbers::pi - 6.0), 1e-12);
}

}  // namespace
}  // namespace fpx::coverage
