#include "fpx/explorer/sim/landmarks.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <set>

#include "box_world.hpp"
#include "fpx/explorer/sim/landmarks_observation.hpp"

namespace fpx::explorer {
namespace {

using geometry::TextureClass;
using geometry::TriangleMesh;

TriangleMesh square(double side, TextureClass t) {
  TriangleMesh m;
  const auto a = m.add_vertex({0, 0, 0}), b = m.add_vertex({side, 0, 0}),
             c = m.add_vertex({side, side, 0}), d = m.add_vertex({0, side, 0});
  m.add_triangle(a, b, c, t, TriangleMesh::kFloor);
  m.add_triangle(a, c, d, t, TriangleMesh::kFloor);
  return m;
}

TEST(SampleLandmarks, CountsFollowDensityPerTextureClass) {
  std::mt19937_64 rng(1);
  LandmarkConfig cfg;
  cfg.fine_density_factor = 0.0;  // the coarse layer alone
  // Each triangle has area 50 m^2: counts are exactly floor(50 rho) per triangle.
  EXPECT_EQ(sample_landmarks(square(10, TextureClass::kTextured), cfg, rng).size(), 300u);
  EXPECT_EQ(sample_landmarks(square(10, TextureClass::kSparse), cfg, rng).size(), 30u);
  EXPECT_EQ(sample_landmarks(square(10, TextureClass::kUntextured), cfg, rng).size(), 0u);
  // Fractional expectation: 2 triangles of 0.5 m^2 at 0.3/m^2, mean 0.3 over seeds.
  cfg.density_textured = 0.3;
  double total = 0;
  for (int s = 0; s < 2000; ++s)
    total += double(sample_landmarks(square(1, TextureClass::kTextured), cfg, rng).size());
  EXPECT_NEAR(total / 2000.0, 0.3, 0.05);
}

TEST(SampleLandmarks, FineLayerHasItsDensityAndRange) {
  std::mt19937_64 rng(4);
  LandmarkConfig cfg;  // 3/m^2 coarse, 8 x 3/m^2 fine within 1.5 m
  const auto lms = sample_landmarks(square(10, TextureClass::kTextured), cfg, rng);
  ASSERT_EQ(lms.size(), 300u + 2400u);
  for (std::size_t i = 0; i < lms.size(); ++i)
    EXPECT_EQ(lms[i].max_range, i < 300 ? std::numeric_limits<double>::infinity() : 1.5);
}

TEST(SampleLandmarks, UniformOnSurfaceWithNormals) {
  std::mt19937_64 rng(2);
  LandmarkConfig one;
  one.density_textured = 1.0;
  one.fine_density_factor = 0.0;
  const auto lms = sample_landmarks(square(100, TextureClass::kTextured), one, rng);
  ASSERT_EQ(lms.size(), 10000u);
  int quadrant[4] = {0, 0, 0, 0};
  for (std::size_t i = 0; i < lms.size(); ++i) {
    const Landmark& l = lms[i];
    EXPECT_EQ(l.id, i);
    EXPECT_DOUBLE_EQ(l.position.z(), 0.0);
    EXPECT_GE(l.position.x(), 0.0);
    EXPECT_LE(l.position.x(), 100.0);
    EXPECT_NEAR((l.normal - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
    ++quadrant[(l.position.x() > 50 ? 1 : 0) + (l.position.y() > 50 ? 2 : 0)];
  }
  // Binomial(10000, 1/4): sd ~ 43; 5 sd bound.
  for (int q : quadrant) EXPECT_NEAR(q, 2500, 220);
}

TEST(LandmarkGrid, BoxQueryIsSupersetOfBruteForce) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-10, 10);
  std::vector<Landmark> lms;
  for (std::uint32_t i = 0; i < 5000; ++i)
    lms.push_back({i, {u(rng), u(rng), 0.2 * u(rng)}, Eigen::Vector3d::UnitZ()});
  const LandmarkGrid grid(lms, 0.7);
  for (int q = 0; q < 200; ++q) {
    Eigen::Vector3d a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng));
    const Eigen::Vector3d lo = a.cwiseMin(b), hi = a.cwiseMax(b);
    std::vector<std::uint32_t> got;
    grid.query_box(lo, hi, got);
    const std::set<std::uint32_t> s(got.begin(), got.end());
    ASSERT_EQ(s.size(), got.size());  // no duplicates
    for (const Landmark& l : lms) {
      const bool inside =
          (l.position.array() >= lo.array()).all() && (l.position.array() <= hi.array()).all();
      if (inside) {
        ASSERT_TRUE(s.count(l.id)) << "query " << q;
      }
    }
  }
}

struct ObserverFixture : ::testing::Test {
  ObservationConfig cfg;
  ObserverFixture() {
    cfg.detection_probability_max = 1.0;
    cfg.detection_distance_falloff = 0.0;
    cfg.detection_angle_falloff = 0.0;
  }
  std::vector<std::uint32_t> seen(const std::vector<Landmark>& lms, const test::BoxLineOfSight& los,
                                  const geometry::SE3& pose = {}) {
    const LandmarkGrid grid(lms);
    LandmarkObserver obs(cfg, grid, los);
    std::mt19937_64 rng(5);
    std::vector<ObservedLandmark> out;
    obs.observe(pose, rng, out);
    std::vector<std::uint32_t> ids;
    for (const auto& o : out) ids.push_back(o.id);
    return ids;
  }
};

TEST_F(ObserverFixture, FrustumRangeGrazingAndOcclusion) {
  // Camera at the origin looking along +x (body x). Landmarks facing -x.
  const Eigen::Vector3d n(-1, 0, 0);
  const double deg = std::numbers::pi / 180.0;
  std::vector<Landmark> lms = {
      {0, {3, 0, 0}, n},                         // ahead: seen
      {1, {-3, 0, 0}, {1, 0, 0}},                // behind
      {2, {5.2, 0, 0}, n},                       // beyond 5 m
      {3, {3, 3 * std::tan(44 * deg), 0}, n},    // inside 45 deg half fov
      {4, {3, 3 * std::tan(46 * deg), 0}, n},    // outside
      {5, {3, 0, 3 * std::tan(36 * deg)}, n},    // inside 36.85 deg half vfov
      {6, {3, 0, 3 * std::tan(37.5 * deg)}, n},  // outside
      {7,
       {3, 0.1, 0},
       Eigen::Vector3d(-std::cos(80 * deg), std::sin(80 * deg), 0)},  // grazing 80 deg
      {8, {4, 0.0, 1.0}, n},                                          // behind the occluder
  };
  const test::BoxLineOfSight los({{{2.0, -0.2, 0.3}, {2.2, 0.2, 0.7}}});
  EXPECT_EQ(seen(lms, los), (std::vector<std::uint32_t>{0, 3, 5}));
  // Yawing the body by 180 deg turns the camera to -x: only landmark 1.
  const geometry::SE3 yawed(
      Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitZ())),
      Eigen::Vector3d::Zero());
  EXPECT_EQ(seen(lms, los, yawed), (std::vector<std::uint32_t>{1}));
}

TEST_F(ObserverFixture, FineLandmarksOnlyWithinTheirRange) {
  const Eigen::Vector3d n(-1, 0, 0);
  std::vector<Landmark> lms = {
      {0, {1.4, 0, 0}, n, 1.5}, {1, {1.6, 0, 0}, n, 1.5}, {2, {4, 0, 0}, n}};
  const test::BoxLineOfSight los({});
  EXPECT_EQ(seen(lms, los), (std::vector<std::uint32_t>{0, 2}));
}

TEST_F(ObserverFixture, DetectionProbabilityMatchesModel) {
  cfg.detection_probability_max = 0.9;
  cfg.detection_distance_falloff = 0.5;
  std::vector<Landmark> lms;
  for (std::uint32_t i = 0; i < 20000; ++i) lms.push_back({i, {4.0, 0.0, 0.0}, {-1, 0, 0}});
  cfg.max_observations = lms.size();
  const test::BoxLineOfSight los({});
  // p = 0.9 (1 - 0.5 * 4 / 5) = 0.54 at normal incidence.
  const double frac = double(seen(lms, los).size()) / double(lms.size());
  EXPECT_NEAR(frac, 0.54, 0.02);
}

TEST_F(ObserverFixture, CapLimitsOcclusionRays) {
  cfg.max_observations = 30;
  std::vector<Landmark> lms;
  for (std::uint32_t i = 0; i < 500; ++i) lms.push_back({i, {3.0, 0.001 * i, 0.0}, {-1, 0, 0}});
  const test::BoxLineOfSight los({});
  const auto ids = seen(lms, los);
  EXPECT_EQ(ids.size(), 30u);
  EXPECT_TRUE(std::is_sorted(ids.begin(), ids.end()));
  EXPECT_EQ(los.rays, 30u);
}

}  // namespace
}  // namespace fpx::explorer
