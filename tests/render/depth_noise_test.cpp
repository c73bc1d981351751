// The depth sensor model against its equations: axial noise (Nguyen et al.
// 2012), dropouts at grazing incidence and towards the end of the range,
// checked as statistics over the pixels of one image of a flat wall.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "fpx/render/depth_camera.hpp"

namespace {

using Eigen::Vector3d;
using fpx::geometry::SE3;
using fpx::geometry::TextureClass;
using fpx::geometry::TriangleMesh;
using fpx::render::DepthCamera;
using fpx::render::DepthCameraConfig;
using fpx::render::DepthImage;
using fpx::render::kDropout;
using fpx::render::Scene;
constexpr double kDeg = std::numbers::pi / 180.0;

// A 100 m x 100 m wall facing the body's x axis at distance d (the default
// camera looks along body x): every pixel hits it.
Scene wall_at(double d) {
  TriangleMesh m;
  const Vector3d c(d, 0, 0), u = Vector3d::UnitY(), v = Vector3d::UnitZ();
  const std::size_t a = m.add_vertex(c - 50 * u - 50 * v), b = m.add_vertex(c + 50 * u - 50 * v),
                    e = m.add_vertex(c + 50 * u + 50 * v), f = m.add_vertex(c - 50 * u + 50 * v);
  m.add_triangle(a, b, e, TextureClass::kTextured, TriangleMesh::kWall);
  m.add_triangle(a, e, f, TextureClass::kTextured, TriangleMesh::kWall);
  return Scene(m);
}

// The incidence angle of pixel (u, v) on a wall perpendicular to the optical
// axis: cos(theta) = 1 / |d_C|, d_C = (x, y, 1).
double incidence(const DepthCamera& camera, int u, int v) {
  return std::acos(1.0 / camera.pixel_direction(u, v).cast<double>().norm());
}

TEST(DepthNoise, NguyenAxialNoiseHasItsStdAtEveryDepthAndAngle) {
  DepthCameraConfig config;  // 640 x 480, 90 deg: incidence 0 to 50 deg
  config.noise_stddev_m = 0.0012;
  config.noise_stddev_per_m2 = 0.0019;
  config.noise_z0_m = 0.4;
  config.noise_angle_m = 0.0001;
  const DepthCamera camera(config);
  for (const double d : {1.0, 2.5, 4.0}) {
    std::mt19937_64 rng(11);
    const DepthImage image = camera.render(wall_at(d), config.T_B_C, rng);
    // Whitened residuals (z - d) / sigma(d, theta) are N(0, 1) whatever the pixel.
    double sum = 0.0, sum2 = 0.0;
    std::size_t n = 0;
    for (int v = 0; v < image.height; ++v)
      for (int u = 0; u < image.width; ++u) {
        const float z = image.at(u, v);
        if (z <= 0.0f) continue;
        const double theta = incidence(camera, u, v);
        const double sigma = 0.0012 + 0.0019 * (d - 0.4) * (d - 0.4) +
                             0.0001 / std::sqrt(d) * std::pow(theta / (0.5 * M_PI - theta), 2);
        const double r = (z - d) / sigma;
        sum += r;
        sum2 += r * r;
        ++n;
      }
    ASSERT_GT(n, 300000u) << d;
    const double mean = sum / double(n), var = sum2 / double(n) - mean * mean;
    // n > 3e5: standard errors of the mean and of the std are below 0.002.
    EXPECT_NEAR(mean, 0.0, 0.01) << d;
    EXPECT_NEAR(std::sqrt(var), 1.0, 0.01) << d;
  }
}

TEST(DepthNoise, GrazingDropoutsRiseLinearlyBetweenTheirAngles) {
  DepthCameraConfig config;
  config.dropout_angle_start_rad = 20.0 * kDeg;
  config.dropout_angle_full_rad = 40.0 * kDeg;
  const DepthCamera camera(config);
  std::mt19937_64 rng(3);
  const DepthImage image = camera.render(wall_at(2.0), config.T_B_C, rng);
  // Per 5 deg band of incidence: the share of dropouts against the model.
  std::array<double, 10> dropped{}, total{}, expected{};
  for (int v = 0; v < image.height; ++v)
    for (int u = 0; u < image.width; ++u) {
      const double theta = incidence(camera, u, v);
      const auto band = static_cast<std::size_t>(theta / (5.0 * kDeg));
      if (band >= dropped.size()) continue;
      total[band] += 1.0;
      dropped[band] += image.at(u, v) == kDropout;
      expected[band] += std::clamp((theta - 20.0 * kDeg) / (20.0 * kDeg), 0.0, 1.0);
    }
  for (std::size_t b = 0; b < dropped.size(); ++b) {
    if (total[b] < 2000.0) continue;
    const double p = expected[b] / total[b];
    // Binomial standard error sqrt(p (1 - p) / n): 5 of them.
    const double tolerance = 5.0 * std::sqrt(p * (1.0 - p) / total[b]) + 1e-9;
    EXPECT_NEAR(dropped[b] / total[b], p, tolerance) << "band " << b * 5 << " deg";
  }
  EXPECT_EQ(dropped[0], 0.0);       // below 20 deg: none
  EXPECT_EQ(dropped[8], total[8]);  // 40-45 deg: all
  // Dropouts are not "no return": they stay apart from 0.
  EXPECT_EQ(image.valid_count() +
                std::size_t(std::count(image.depth.begin(), image.depth.end(), kDropout)),
            image.depth.size());
}

TEST(DepthNoise, RangeDropoutsRiseTowardsTheMaximumRange) {
  DepthCameraConfig config;
  config.width = 320;
  config.height = 240;
  config.dropout_range_start_m = 4.0;  // max range 5 m: p = (z - 4) / 1
  const DepthCamera camera(config);
  for (const double d : {3.5, 4.25, 4.5, 4.75}) {
    std::mt19937_64 rng(8);
    const DepthImage image = camera.render(wall_at(d), config.T_B_C, rng);
    const double n = double(image.depth.size());
    const double p = std::max(0.0, d - 4.0);
    const double share = double(std::count(image.depth.begin(), image.depth.end(), kDropout)) / n;
    EXPECT_NEAR(share, p, 5.0 * std::sqrt(p * (1.0 - p) / n) + 1e-9) << d;
    EXPECT_DOUBLE_EQ(camera.dropout_probability(d, 0.0), p);
  }
}

TEST(DepthNoise, ExactUnlessConfiguredAndRejectsBadDropoutAngles) {
  const DepthCamera exact;
  EXPECT_FALSE(exact.noisy());
  std::mt19937_64 rng(1);
  EXPECT_EQ(exact.render(wall_at(2.0), exact.config().T_B_C, rng).depth,
            exact.render(wall_at(2.0), exact.config().T_B_C).depth);
  DepthCameraConfig bad;
  bad.dropout_angle_start_rad = 50.0 * kDeg;
  bad.dropout_angle_full_rad = 40.0 * kDeg;
  EXPECT_THROW(DepthCamera{bad}, std::invalid_argument);
}

}  // namespace
