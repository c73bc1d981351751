// View gain against a hand count on a hand-built map, against an independent
// brute-force ray march, and the yaw choice in a half-explored room.

#include "fpx/explorer/mapping/view_gain.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <set>
#include <tuple>

namespace fpx::explorer {
namespace {

// An empty map that integrates every ray exactly (no discretized insertion).
VoxelMap exact_map(double resolution_m) {
  VoxelMapConfig c;
  c.resolution_m = resolution_m;
  c.max_range_m = 20.0;
  c.discretize = false;
  return VoxelMap(c);
}

// A map at 0.5 m: a scan from (0.25, 0.25, 1.25) towards +x makes a free
// corridor with an occupied voxel at its end; everything else is unknown.
VoxelMap corridor_map() {
  VoxelMap map = exact_map(0.5);
  std::vector<Eigen::Vector3f> points;
  for (float dy = -0.2f; dy <= 0.2f; dy += 0.1f) points.emplace_back(3.1f, 0.25f + dy, 1.25f);
  map.insert({0.25, 0.25, 1.25}, points);
  return map;
}

// Brute force: march every ray in 0.5 mm steps, voxel = floor(p / res).
std::size_t brute_force_section(const VoxelMap& map, const Eigen::Vector3d& origin,
                                const std::vector<Eigen::Vector3d>& dirs, double range,
                                bool frontier) {
  const double r = map.config().resolution_m;
  auto key = [&](const Eigen::Vector3d& p) {
    return std::make_tuple(int(std::floor(p.x() / r)), int(std::floor(p.y() / r)),
                           int(std::floor(p.z() / r)));
  };
  auto centre = [&](std::tuple<int, int, int> k) {
    return Eigen::Vector3d((std::get<0>(k) + 0.5) * r, (std::get<1>(k) + 0.5) * r,
                           (std::get<2>(k) + 0.5) * r);
  };
  std::set<std::tuple<int, int, int>> seen;
  for (const auto& d : dirs) {
    const auto start = key(origin);
    for (double t = 0.0; t <= range; t += 0.0005) {
      const auto k = key(origin + t * d);
      if (k == start) continue;
      const VoxelState s = map.state(centre(k));
      if (s == VoxelState::kOccupied) break;
      if (s == VoxelState::kFree) continue;
      bool counts = !frontier;
      for (int axis = 0; axis < 3 && !counts; ++axis)
        for (int step : {-1, 1}) {
          auto q = k;
          if (axis == 0) std::get<0>(q) += step;
          if (axis == 1) std::get<1>(q) += step;
          if (axis == 2) std::get<2>(q) += step;
          if (map.state(centre(q)) == VoxelState::kOccupied) counts = true;
        }
      if (counts) seen.insert(k);
    }
  }
  return seen.size();
}

// A hand-built map at 1 m: each scan is one ray along an axis, so the
// voxels it clears and the one it hits are known by hand (voxel (i, j, k)
// spans [i, i + 1) x [j, j + 1) x [k, k + 1)). All on the row z = 0:
//   from (3.5, 1.5): free (3, 1), (2, 1); occupied (1, 1)     a wall beside x = 0
//   from (0.5, 7.5): free (0, 7), (0, 6); occupied (0, 5)     a wall across x = 0
//   from (-3.5, -1.5): free (-4..-2, -2); occupied (-1, -2)   a wall beside x = 0
// The view at (0.4, 0.3, 0.6) casts one ray along +y and one along -y.
// +y: (0,1) unknown, beside (1,1): frontier; (0,2) and (0,3) unknown, no
//     occupied face neighbour; (0,4) unknown, beside (0,5): frontier;
//     (0,5) occupied: the ray ends. Naive 4, frontier 2.
// -y (5.5 m, to y = -5.2): (0,-1) .. (0,-6) unknown: naive 6; only (0,-2),
//     beside (-1,-2), is frontier: 1.
VoxelMap hand_built_map() {
  VoxelMap map = exact_map(1.0);
  const auto scan = [&](Eigen::Vector3d from, Eigen::Vector3f to) {
    const std::vector<Eigen::Vector3f> points{to};
    map.insert(from, points);
  };
  scan({3.5, 1.5, 0.5}, {1.5f, 1.5f, 0.5f});
  scan({0.5, 7.5, 0.5}, {0.5f, 5.5f, 0.5f});
  scan({-3.5, -1.5, 0.5}, {-0.5f, -1.5f, 0.5f});
  return map;
}

struct HandCount {
  GainKind kind;
  int sections_per_view;
  std::size_t voxels;  // hand count of the best window
  double yaw_rad;      // its centre
};

// Readable in gtest's failure messages (instead of a byte dump).
void PrintTo(const HandCount& c, std::ostream* os) {
  *os << "gain kind " << static_cast<int>(c.kind) << ", " << c.sections_per_view
      << " sections per view";
}

class ViewGainHandCount : public ::testing::TestWithParam<HandCount> {};

TEST_P(ViewGainHandCount, EqualsTheCountByHand) {
  const VoxelMap map = hand_built_map();
  // The hand count's premises: the states the three scans leave.
  EXPECT_EQ(map.state({1.5, 1.5, 0.5}), VoxelState::kOccupied);
  EXPECT_EQ(map.state({0.5, 5.5, 0.5}), VoxelState::kOccupied);
  EXPECT_EQ(map.state({-0.5, -1.5, 0.5}), VoxelState::kOccupied);
  EXPECT_EQ(map.state({0.5, 6.5, 0.5}), VoxelState::kFree);
  EXPECT_EQ(map.state({0.5, 2.5, 0.5}), VoxelState::kUnknown);
  ViewGainConfig c;
  c.kind = GetParam().kind;
  c.yaw_sections = 2;  // sections centred on +y and -y
  c.sections_per_view = GetParam().sections_per_view;
  c.ray_spacing_rad = std::numbers::pi;  // one ray per section
  c.vertical_fov_rad = 0.1;              // one row, at elevation 0
  c.max_range_m = 5.5;
  const ViewGain g = ViewGainEvaluator(map, c).evaluate({0.4, 0.3, 0.6});
  EXPECT_EQ(g.voxels, GetParam().voxels);
  EXPECT_DOUBLE_EQ(g.gain_m3, double(GetParam().voxels));  // 1 m^3 voxels
  EXPECT_NEAR(std::remainder(g.yaw_rad - GetParam().yaw_rad, 2.0 * std::numbers::pi), 0.0, 1e-12);
  // Both rays are walked to their end or their wall: 5 voxels along +y
  // ((0,1) .. (0,5)), 6 along -y.
  EXPECT_EQ(g.visited, 11u);
}

INSTANTIATE_TEST_SUITE_P(
    KnownView, ViewGainHandCount,
    ::testing::Values(HandCount{GainKind::kNaive, 1, 6, -0.5 * std::numbers::pi},
                      HandCount{GainKind::kFrontier, 1, 2, 0.5 * std::numbers::pi},
                      // both sections in one view: the sums, centred at pi
                      HandCount{GainKind::kNaive, 2, 10, std::numbers::pi},
                      HandCount{GainKind::kFrontier, 2, 3, std::numbers::pi}));

TEST(ViewGain, MatchesABruteForceRayMarch) {
  const VoxelMap map = corridor_map();
  for (const GainKind kind : {GainKind::kNaive, GainKind::kFrontier}) {
    ViewGainConfig c;
    c.kind = kind;
    c.yaw_sections = 4;
    c.sections_per_view = 1;
    c.max_range_m = 4.0;
    c.ray_spacing_rad = 0.1;
    c.vertical_fov_rad = 0.2;  // two rows, +-0.05 rad
    const ViewGainEvaluator gain(map, c);
    const Eigen::Vector3d at(0.3, 0.2, 1.3);  // off the voxel centre: no ray along a voxel edge
    const ViewGain g = gain.evaluate(at);
    // Rebuild the same rays per section and take the best one by brute force.
    std::size_t best = 0;
    const double width = 2.0 * std::numbers::pi / 4;
    const int per = int(std::lround(width / c.ray_spacing_rad));
    for (int s = 0; s < 4; ++s) {
      std::vector<Eigen::Vector3d> dirs;
      for (int i = 0; i < per; ++i)
        for (int j = 0; j < 2; ++j) {
          const double az = (s + (i + 0.5) / per) * width, el = ((j + 0.5) / 2 - 0.5) * 0.2;
          dirs.emplace_back(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
        }
      best = std::max(best, brute_force_section(map, at, dirs, 4.0, kind == GainKind::kFrontier));
    }
    // OctoMap's DDA runs in float: where a ray passes within float rounding
    // of a voxel edge it may take the other neighbour than the double march.
    EXPECT_NEAR(double(g.voxels), double(best), 0.05 * double(best) + 1.0)
        << (kind == GainKind::kNaive ? "naive" : "frontier");
    EXPECT_GT(best, kind == GainKind::kNaive ? 50u : 0u);
    EXPECT_NEAR(g.gain_m3, double(g.voxels) * 0.125, 1e-12);
  }
}

TEST(ViewGain, BestYawFacesTheUnexploredSide) {
  // Scan the +x half-space all around it from the origin: the best view then
  // looks towards -x.
  VoxelMapConfig c;
  c.resolution_m = 0.25;
  VoxelMap map(c);
  std::vector<Eigen::Vector3f> points;
  for (int i = -40; i <= 40; ++i)
    for (int j = -10; j <= 10; ++j) {
      const double az = i * std::numbers::pi / 180.0, el = j * std::numbers::pi / 90.0;
      points.emplace_back(float(4.0 * std::cos(el) * std::cos(az)),
                          float(4.0 * std::cos(el) * std::sin(az)), float(4.0 * std::sin(el)));
    }
  map.insert(Eigen::Vector3d::Zero(), points);
  const ViewGainEvaluator gain(map, {});
  const ViewGain g = gain.evaluate({0.1, 0.1, 0.1});
  EXPECT_GT(std::abs(g.yaw_rad), 0.5 * std::numbers::pi) << g.yaw_rad;
  EXPECT_GT(g.voxels, 100u);
}

}  // namespace
}  // namespace fpx::explorer
