// render::DepthCamera against analytic truth: walls and planes at known
// distances, frame conventions, range limits, seeded noise, point clouds.

#include "fpx/render/depth_camera.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

namespace {

using Eigen::Vector3d;
using Eigen::Vector3f;
using fpx::geometry::SE3;
using fpx::geometry::TextureClass;
using fpx::geometry::TriangleMesh;
using fpx::render::DepthCamera;
using fpx::render::DepthCameraConfig;
using fpx::render::DepthImage;
using fpx::render::Scene;

// Large square (half-size `half`) with centre c, spanned by unit vectors a, b.
void add_quad(TriangleMesh& m, const Vector3d& c, const Vector3d& a, const Vector3d& b,
              double half) {
  const std::size_t i0 = m.add_vertex(c - half * a - half * b);
  const std::size_t i1 = m.add_vertex(c + half * a - half * b);
  const std::size_t i2 = m.add_vertex(c + half * a + half * b);
  const std::size_t i3 = m.add_vertex(c - half * a + half * b);
  m.add_triangle(i0, i1, i2, TextureClass::kTextured, TriangleMesh::kWall);
  m.add_triangle(i0, i2, i3, TextureClass::kTextured, TriangleMesh::kWall);
}

// Wall x = d facing the origin.
TriangleMesh wall_at(double d) {
  TriangleMesh m;
  add_quad(m, {d, 0, 0}, Vector3d::UnitY(), Vector3d::UnitZ(), 50.0);
  return m;
}

TEST(DepthCamera, IntrinsicsFromFieldOfView) {
  const DepthCamera camera;               // 640 x 480, 90 deg
  EXPECT_NEAR(camera.fx(), 320.0, 1e-9);  // (w/2) / tan(45 deg)
  EXPECT_NEAR(camera.fy(), 320.0, 1e-9);
  EXPECT_DOUBLE_EQ(camera.cx(), 320.0);
  EXPECT_DOUBLE_EQ(camera.cy(), 240.0);
  DepthCameraConfig config;
  config.focal_length_px = 500.0;
  EXPECT_DOUBLE_EQ(DepthCamera(config).fx(), 500.0);
}

TEST(DepthCamera, OpticalFrameInBody) {
  const Eigen::Matrix3d r = fpx::render::optical_in_body().rotation_matrix();
  EXPECT_TRUE(r.col(2).isApprox(Vector3d::UnitX()));   // optical axis = body forward
  EXPECT_TRUE(r.col(0).isApprox(-Vector3d::UnitY()));  // image right = body right
  EXPECT_TRUE(r.col(1).isApprox(-Vector3d::UnitZ()));  // image down = body down
}

TEST(DepthCamera, WallAtKnownDistanceGivesConstantDepthAndPlanarCloud) {
  const double d = 3.0;
  const Scene scene(wall_at(d));
  const DepthCamera camera;
  // Body at the origin looking along world +x.
  const DepthImage image = camera.render_from_body(scene, SE3::identity());
  ASSERT_EQ(image.width, 640);
  ASSERT_EQ(image.height, 480);
  ASSERT_EQ(image.valid_count(), 640u * 480u);
  for (float z : image.depth) ASSERT_NEAR(z, d, 2e-6);

  const SE3 T_W_C = SE3::identity() * camera.config().T_B_C;
  const auto world = camera.to_points(image, T_W_C);
  ASSERT_EQ(world.size(), 640u * 480u);
  float y_min = 1e9f, y_max = -1e9f;
  for (const Vector3f& p : world) {
    ASSERT_NEAR(p.x(), d, 2e-6);
    y_min = std::min(y_min, p.y());
    y_max = std::max(y_max, p.y());
  }
  // 90 deg horizontal FOV at 3 m: |y| reaches 3 m minus half a pixel.
  EXPECT_NEAR(y_max, d * (319.5 / 320.0), 1e-5);
  EXPECT_NEAR(y_min, -d * (319.5 / 320.0), 1e-5);
  // Camera-frame cloud: z is the depth, stride 4 keeps every 4th column and row.
  const auto cam = camera.to_points(image, 4);
  ASSERT_EQ(cam.size(), 160u * 120u);
  for (const Vector3f& p : cam) ASSERT_NEAR(p.z(), d, 2e-6);
}

TEST(DepthCamera, RobustSplitSceneIsWatertight) {
  // The 100 m wall split into ~1 m pieces: no ray may slip between them.
  fpx::render::SceneConfig config;
  config.robust = true;
  config.max_edge_m = 1.0;
  const Scene scene(wall_at(2.0), config);
  ASSERT_GT(scene.primitive_count(), 10000u);
  const DepthImage image = DepthCamera().render_from_body(scene, SE3::identity());
  ASSERT_EQ(image.valid_count(), 640u * 480u);
  for (float z : image.depth) ASSERT_NEAR(z, 2.0, 2e-6);
}

TEST(DepthCamera, TiltedPlaneMatchesPerPixelIntersection) {
  // Plane n . p = c with a tilted normal; a small odd image so edge tiles are partial.
  const Vector3d n = Vector3d(-1.0, 0.3, 0.2).normalized();
  const double c = -2.0;  // plane passes 2 m in front along -n
  const Vector3d a = n.unitOrthogonal(), b = n.cross(a);
  TriangleMesh m;
  add_quad(m, c * n, a, b, 40.0);
  const Scene scene(m);
  DepthCameraConfig config;
  config.width = 37;
  config.height = 23;
  config.horizontal_fov_rad = 1.2;
  config.max_range_m = 20.0;
  const DepthCamera camera(config);
  const SE3 T_W_C(Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Vector3d::UnitZ())) *
                      fpx::render::optical_in_body().rotation,
                  Vector3d(0.1, -0.2, 0.4));
  const DepthImage image = camera.render(scene, T_W_C);
  const Eigen::Matrix3d R = T_W_C.rotation_matrix();
  int valid = 0;
  for (int v = 0; v < config.height; ++v)
    for (int u = 0; u < config.width; ++u) {
      // p = o + t R d_C on the plane: t = (c - n.o) / (n . R d_C); z-depth = t (d_C.z = 1).
      const Vector3d dw = R * camera.pixel_direction(u, v).cast<double>();
      const double t = (c - n.dot(T_W_C.translation)) / n.dot(dw);
      ASSERT_GT(t, 0.1);
      ASSERT_LT(t, 20.0);
      EXPECT_NEAR(image.at(u, v), t, 1e-5 * t) << u << "," << v;
      valid += image.at(u, v) > 0;
    }
  EXPECT_EQ(valid, 37 * 23);
}

TEST(DepthCamera, FloorSeenOnlyInTheLowerHalf) {
  // Camera 1 m above a floor, looking horizontally: image down = world down.
  TriangleMesh m;
  add_quad(m, {0, 0, 0}, Vector3d::UnitX(), Vector3d::UnitY(), 50.0);
  const Scene scene(m);
  const DepthCamera camera;
  const SE3 T_W_B(Eigen::Quaterniond::Identity(), Vector3d(0, 0, 1.0));
  const DepthImage image = camera.render_from_body(scene, T_W_B);
  for (int v = 0; v < image.height; ++v) {
    // Ray of row v descends by y_C per metre of z-depth: floor at z = 1 / y_C.
    const double y = (v + 0.5 - camera.cy()) / camera.fy();
    const double z = y > 0 ? 1.0 / y : INFINITY;
    for (int u = 0; u < image.width; u += 37) {
      if (z <= 5.0 && z >= 0.1) {
        EXPECT_NEAR(image.at(u, v), z, 1e-5 * z) << v;
      } else if (std::abs(z - 5.0) > 1e-3) {
        EXPECT_EQ(image.at(u, v), 0.0f) << v;
      }
    }
  }
  EXPECT_EQ(image.at(320, 10), 0.0f);  // sky
}

TEST(DepthCamera, YawedBodyLooksAlongWorldY) {
  TriangleMesh m;
  add_quad(m, {0, 2.5, 0}, Vector3d::UnitX(), Vector3d::UnitZ(), 50.0);
  const Scene scene(m);
  const DepthCamera camera;
  const SE3 T_W_B(Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 2, Vector3d::UnitZ())),
                  Vector3d::Zero());
  const DepthImage image = camera.render_from_body(scene, T_W_B);
  EXPECT_EQ(image.valid_count(), 640u * 480u);
  for (float z : image.depth) ASSERT_NEAR(z, 2.5, 2e-6);
}

TEST(DepthCamera, RangeLimitsCut) {
  const DepthCamera camera;  // 0.1 .. 5 m
  EXPECT_EQ(camera.render_from_body(Scene(wall_at(6.0)), SE3::identity()).valid_count(), 0u);
  EXPECT_EQ(camera.render_from_body(Scene(wall_at(4.9)), SE3::identity()).valid_count(),
            640u * 480u);
  EXPECT_EQ(camera.render_from_body(Scene(wall_at(0.12)), SE3::identity()).valid_count(),
            640u * 480u);
  // Too close: invalid, and it hides the wall behind it (no see-through).
  TriangleMesh both = wall_at(0.05);
  TriangleMesh far = wall_at(2.0);
  const std::size_t offset = both.vertices.size();
  for (const auto& v : far.vertices) both.add_vertex(v);
  both.add_triangle(offset, offset + 1, offset + 2, TextureClass::kTextured, TriangleMesh::kWall);
  both.add_triangle(offset, offset + 2, offset + 3, TextureClass::kTextured, TriangleMesh::kWall);
  EXPECT_EQ(camera.render_from_body(Scene(both), SE3::identity()).valid_count(), 0u);
  // The cut is on z-depth, not range: a wall at z = 4.9 is valid in the image
  // corners although the corner rays travel 4.9 * sqrt(1 + 1 + 0.75^2) = 7.8 m.
  const DepthImage image = camera.render_from_body(Scene(wall_at(4.9)), SE3::identity());
  EXPECT_NEAR(image.at(0, 0), 4.9, 1e-5);
}

TEST(DepthCamera, SeededNoiseIsDeterministicAndHasTheConfiguredSpread) {
  const Scene scene(wall_at(3.0));
  DepthCameraConfig config;
  config.noise_stddev_m = 0.01;
  const DepthCamera camera(config);
  const SE3 T_W_C = SE3::identity() * config.T_B_C;
  std::mt19937_64 a(42), b(42), c(43);
  const DepthImage ia = camera.render(scene, T_W_C, a);
  const DepthImage ib = camera.render(scene, T_W_C, b);
  const DepthImage ic = camera.render(scene, T_W_C, c);
  EXPECT_EQ(ia.depth, ib.depth);
  EXPECT_NE(ia.depth, ic.depth);
  double sum = 0, sum2 = 0;
  for (float z : ia.depth) {
    sum += z - 3.0;
    sum2 += (z - 3.0) * (z - 3.0);
  }
  const double n = double(ia.depth.size());
  const double mean = sum / n, stddev = std::sqrt(sum2 / n - mean * mean);
  // 307200 samples: the standard error of the mean is 1.8e-5, of the stddev 1.3e-5.
  EXPECT_NEAR(mean, 0.0, 1e-4);
  EXPECT_NEAR(stddev, 0.01, 1e-4);
  // Noise-free configuration: the rng path returns the exact image.
  const DepthCamera clean;
  std::mt19937_64 d(1);
  EXPECT_EQ(clean.render(scene, T_W_C, d).depth, clean.render(scene, T_W_C).depth);
}

TEST(DepthCamera, QuadraticNoiseGrowsWithDepth) {
  DepthCameraConfig config;
  config.noise_stddev_per_m2 = 0.004;  // sigma = 0.004 z^2: 0.0036 at 0.95 m, 0.064 at 4 m
  const DepthCamera camera(config);
  auto spread = [&](double d) {
    std::mt19937_64 rng(5);
    const DepthImage image = camera.render(Scene(wall_at(d)), SE3::identity() * config.T_B_C, rng);
    double s2 = 0;
    for (float z : image.depth) s2 += (z - d) * (z - d);
    return std::sqrt(s2 / double(image.depth.size()));
  };
  EXPECT_NEAR(spread(0.95), 0.004 * 0.95 * 0.95, 1e-4);
  // At 4 m some samples leave the 5 m range and become 0; compare at 2 m instead.
  EXPECT_NEAR(spread(2.0), 0.016, 3e-4);
}

TEST(DepthCamera, RejectsBadConfig) {
  DepthCameraConfig config;
  config.width = 0;
  EXPECT_THROW(DepthCamera{config}, std::invalid_argument);
  config = {};
  config.horizontal_fov_rad = std::numbers::pi;
  EXPECT_THROW(DepthCamera{config}, std::invalid_argument);
  config = {};
  config.min_range_m = 6.0;
  EXPECT_THROW(DepthCamera{config}, std::invalid_argument);
  config = {};
  config.focal_length_px = -1.0;
  EXPECT_THROW(DepthCamera{config}, std::invalid_argument);
  const DepthCamera camera;
  EXPECT_THROW(camera.to_points(DepthImage{640, 480, std::vector<float>(640 * 480)}, 0),
               std::invalid_argument);
  EXPECT_THROW(camera.to_points(DepthImage{10, 10, std::vector<float>(100)}),
               std::invalid_argument);
}

// The depth sensor model against its equations: axial noise (Nguyen et al.
// 2012), dropouts at grazing incidence and towards the end of the range,
// statistics over the pixels of one image of a flat wall.

constexpr double kDeg = std::numbers::pi / 180.0;
using fpx::render::kDropout;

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
    const DepthImage image = camera.render(Scene(wall_at(d)), config.T_B_C, rng);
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
  const DepthImage image = camera.render(Scene(wall_at(2.0)), config.T_B_C, rng);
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
    const DepthImage image = camera.render(Scene(wall_at(d)), config.T_B_C, rng);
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
  EXPECT_EQ(exact.render(Scene(wall_at(2.0)), exact.config().T_B_C, rng).depth,
            exact.render(Scene(wall_at(2.0)), exact.config().T_B_C).depth);
  DepthCameraConfig bad;
  bad.dropout_angle_start_rad = 50.0 * kDeg;
  bad.dropout_angle_full_rad = 40.0 * kDeg;
  EXPECT_THROW(DepthCamera{bad}, std::invalid_argument);
}

}  // namespace
