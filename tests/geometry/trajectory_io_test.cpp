// Trajectory readers: valid files of each format, the TUM writer round trip,
// and malformed input reported as InputError with the line number.

#include "fpx/geometry/trajectory_io.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "fpx/geometry/input_error.hpp"
#include "temp_path.hpp"

namespace fpx::geometry {
namespace {

// Expects an InputError naming `name` whose message contains `needle`.
template <typename F>
void expect_input_error(F&& f, const std::string& name, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "no InputError, expected one containing '" << needle << "'";
  } catch (const geometry::InputError& e) {
    EXPECT_EQ(e.file(), name);
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

Trajectory tum(const std::string& text) {
  std::istringstream in(text);
  return parse_tum(in, "est.txt");
}

TEST(TumReader, ParsesCommentsBlankLinesAndQuaternionOrder) {
  const Trajectory t =
      tum("# timestamp tx ty tz qx qy qz qw\n"
          "\n"
          "1.5 1 2 3 0 0 0 1\n"
          "   # indented comment\n"
          "2.5\t4,5 6 0 0 0.7071067811865476 0.7071067811865476\r\n");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t.stamps[1], 2.5);
  EXPECT_EQ(t.poses[1].translation, Eigen::Vector3d(4, 5, 6));
  // qz = qw = sqrt(1/2): 90 deg about z, so x maps to y.
  EXPECT_TRUE((t.poses[1].rotation * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY()));
}

TEST(TumReader, NormalizesQuaternions) {
  const Trajectory t = tum("0 0 0 0 0 0 0 2\n");
  EXPECT_NEAR(t.poses[0].rotation.norm(), 1.0, 1e-15);
}

TEST(TumReader, MalformedLinesNameTheLine) {
  expect_input_error([] { tum("# c\n1 2 3 4 5 6 7\n"); }, "est.txt", "line 2: expected 8 numbers");
  expect_input_error([] { tum("1 2 3 4 5 6 7 8 9\n"); }, "est.txt", "line 1: expected 8");
  expect_input_error([] { tum("1 2 3 x 0 0 0 1\n"); }, "est.txt", "line 1: 'x' is not a number");
  expect_input_error([] { tum("1 2 3 nan 0 0 0 1\n"); }, "est.txt", "not a finite number");
  expect_input_error([] { tum("1 2 3 4 0 0 0 0\n"); }, "est.txt",
                     "line 1: quaternion has zero norm");
  expect_input_error([] { tum("2 0 0 0 0 0 0 1\n\n1 0 0 0 0 0 0 1\n"); }, "est.txt",
                     "line 3: timestamp 1 is not after the previous one (2)");
  expect_input_error([] { tum("1 0 0 0 0 0 0 1\n1 0 0 0 0 0 0 1\n"); }, "est.txt", "line 2:");
}

TEST(TumWriter, RoundTripsExactly) {
  Trajectory t;
  t.push_back(1305031102.160407, geometry::SE3(Eigen::Quaterniond(0.3, -0.2, 0.9, 0.1),
                                               Eigen::Vector3d(0.1, -2.0, 1e-7)));
  t.push_back(1305031102.194330, geometry::SE3());
  const Trajectory back = tum(format_tum(t));
  ASSERT_EQ(back.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(back.stamps[i], t.stamps[i]);
    EXPECT_EQ(back.poses[i].translation, t.poses[i].translation);
    EXPECT_NEAR((back.poses[i].rotation.coeffs() - t.poses[i].rotation.coeffs()).norm(), 0.0,
                1e-15);
  }
  EXPECT_NE(format_tum(t).find("1305031102.160407 0.1 -2 1e-07 "), std::string::npos);

  const auto path = fpx::test::temp_path("tum_writer_test.txt");
  write_tum(path.string(), t);
  EXPECT_EQ(read_tum(path.string()).size(), 2u);
  std::filesystem::remove(path);
}

TEST(KittiReader, ReadsRowMajorPosesWithIndexTime) {
  const double c = std::cos(0.5), s = std::sin(0.5);
  std::ostringstream text;
  text << "1 0 0 0 0 1 0 0 0 0 1 0\n";
  text.precision(17);
  text << c << " " << -s << " 0 1.5 " << s << " " << c << " 0 -2 0 0 1 3\n";
  std::istringstream in(text.str());
  const Trajectory t = parse_kitti(in, "poses.txt");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t.stamps[0], 0.0);
  EXPECT_EQ(t.stamps[1], 1.0);
  EXPECT_EQ(t.poses[1].translation, Eigen::Vector3d(1.5, -2, 3));
  EXPECT_NEAR(geometry::rotation_angle(t.poses[1].rotation), 0.5, 1e-15);
  EXPECT_TRUE((t.poses[1].rotation * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d(c, s, 0)));
}

TEST(KittiReader, MalformedLines) {
  const auto kitti = [](const std::string& text) {
    std::istringstream in(text);
    return parse_kitti(in, "poses.txt");
  };
  expect_input_error([&] { kitti("1 0 0 0 0 1 0 0 0 0 1\n"); }, "poses.txt",
                     "line 1: expected 12 numbers");
  expect_input_error([&] { kitti("1 0 0 0 0 1 0 0 0 0 1 0\n2 0 0 0 0 1 0 0 0 0 1 0\n"); },
                     "poses.txt", "line 2: the 3x3 block is not a rotation");
  expect_input_error([&] { kitti("-1 0 0 0 0 1 0 0 0 0 1 0\n"); }, "poses.txt",
                     "line 1: the 3x3 block is not a rotation");
}

TEST(EurocReader, ReadsNanosecondsAndWxyzQuaternions) {
  std::istringstream in(
      "#timestamp, p_RS_R_x [m], p_RS_R_y [m], p_RS_R_z [m], q_RS_w [], q_RS_x [], q_RS_y [], "
      "q_RS_z [], v_RS_R_x [m s^-1]\n"
      "1403636579758555392,4.688319,-1.786938,0.783338,0.534108,-0.153029,-0.827383,-0.082152,"
      "-0.027876\n"
      "1403636579763555584, 4.688177, -1.786770, 0.787350, 0.534640, -0.152990, -0.826976, "
      "-0.082863, -0.029272\n");
  const Trajectory t = parse_euroc(in, "data.csv");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_DOUBLE_EQ(t.stamps[0], 1403636579.758555392);
  EXPECT_EQ(t.poses[1].translation, Eigen::Vector3d(4.688177, -1.786770, 0.787350));
  const Eigen::Quaterniond q =
      Eigen::Quaterniond(0.534108, -0.153029, -0.827383, -0.082152).normalized();
  EXPECT_NEAR((t.poses[0].rotation.coeffs() - q.coeffs()).norm(), 0.0, 1e-15);
}

TEST(EurocReader, MalformedLines) {
  const auto euroc = [](const std::string& text) {
    std::istringstream in(text);
    return parse_euroc(in, "data.csv");
  };
  EXPECT_EQ(euroc("timestamp,x,y,z,qw,qx,qy,qz\n1,0,0,0,1,0,0,0\n").size(), 1u);
  expect_input_error([&] { euroc("#h\n1,0,0,0,1,0,0\n"); }, "data.csv",
                     "line 2: expected at least 8");
  expect_input_error([&] { euroc("#h\n1,0,,0,1,0,0,0\n"); }, "data.csv",
                     "line 2: '' is not a number");
  expect_input_error([&] { euroc("1,0,0,0,1,0,0,0\nfoo,0,0,0,1,0,0,0\n"); }, "data.csv",
                     "line 2: 'foo' is not a number");
}

TEST(ReadTrajectory, MissingAndEmptyFiles) {
  expect_input_error([] { read_tum("/nonexistent/fpx/traj.txt"); }, "/nonexistent/fpx/traj.txt",
                     "cannot open");
  const auto path = (fpx::test::temp_path("empty_traj.txt")).string();
  std::ofstream(path) << "# only a comment\n";
  expect_input_error([&] { read_tum(path); }, path, "no poses");
  std::filesystem::remove(path);
  EXPECT_EQ(parse_trajectory_format("kitti"), TrajectoryFormat::kitti);
  EXPECT_THROW(parse_trajectory_format("bag"), std::invalid_argument);
}

}  // namespace
}  // namespace fpx::geometry
