// The OctoMap wrapper against a room with known geometry: scans rendered
// with Embree from the room's centre must mark its walls occupied, its inside
// free and the space behind the walls unknown; the .bt file must open with
// octomap's own reader and hold the same tree.

#include "fpx/explorer/mapping/voxel_map.hpp"

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <filesystem>
#include <numbers>
#include <sstream>

#include "box_world.hpp"
#include "fpx/geometry/stderr_capture.hpp"
#include "fpx/render/depth_camera.hpp"
#include "temp_path.hpp"

namespace fpx::explorer {
namespace {

// 6 x 4 x 3 m room, walls inward, shifted by half a 0.1 m voxel so that no
// wall lies on a voxel boundary (where float rounding picks the side).
constexpr double kShift = 0.05;
const test::Box kRoom{{kShift, kShift, kShift}, {6 + kShift, 4 + kShift, 3 + kShift}};
Eigen::Vector3d at(double x, double y, double z) { return {x + kShift, y + kShift, z + kShift}; }

render::Scene room_scene() {
  geometry::TriangleMesh mesh;
  test::add_box_faces(mesh, kRoom, true, geometry::TextureClass::kTextured,
                      geometry::TextureClass::kTextured);
  return render::Scene(mesh);
}

render::DepthCameraConfig room_camera(int width, int height) {
  render::DepthCameraConfig cc;
  cc.width = width;
  cc.height = height;
  cc.max_range_m = 8.0;
  return cc;
}

VoxelMap scanned_room(const VoxelMapConfig& config) {
  const render::Scene scene = room_scene();
  const render::DepthCameraConfig cc = room_camera(160, 120);
  const render::DepthCamera camera(cc);
  VoxelMap map(config);
  // Turn on the spot at the centre, 1.5 m up: 16 headings.
  for (int k = 0; k < 16; ++k) {
    const double yaw = k * std::numbers::pi / 8.0;
    const geometry::SE3 T_W_B(Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())),
                              at(3.0, 2.0, 1.5));
    const geometry::SE3 T_W_C = T_W_B * cc.T_B_C;
    const render::DepthImage image = camera.render(scene, T_W_C);
    const auto points = camera.to_points(image, T_W_C);
    map.insert(T_W_C.translation, points);
  }
  return map;
}

class RoomMap : public ::testing::TestWithParam<bool> {};

TEST_P(RoomMap, WallsOccupiedInsideFreeBehindUnknown) {
  VoxelMapConfig config;
  config.resolution_m = 0.1;
  config.max_range_m = 8.0;
  config.discretize = GetParam();
  const VoxelMap map = scanned_room(config);
  EXPECT_EQ(map.scans(), 16u);
  // Points 2 cm inside each wall (in the voxel the wall's surface falls in),
  // at mid height, away from the edges: occupied.
  int walls = 0, occupied = 0;
  for (double s = 0.3; s <= 5.7; s += 0.2) {
    for (const Eigen::Vector3d& p : {at(s, 0.02, 1.5), at(s, 3.98, 1.5)}) {
      ++walls;
      occupied += map.state(p) == VoxelState::kOccupied;
    }
  }
  for (double s = 0.3; s <= 3.7; s += 0.2) {
    for (const Eigen::Vector3d& p : {at(0.02, s, 1.5), at(5.98, s, 1.5)}) {
      ++walls;
      occupied += map.state(p) == VoxelState::kOccupied;
    }
  }
  EXPECT_GE(occupied, walls * 95 / 100) << occupied << " of " << walls;
  // Inside, 0.3 m or more from every surface and within the camera's
  // vertical view: free.
  int inside = 0, free = 0;
  for (double x = 0.35; x < 5.7; x += 0.3)
    for (double y = 0.35; y < 3.7; y += 0.3) {
      ++inside;
      free += map.state(at(x, y, 1.5)) == VoxelState::kFree;
    }
  EXPECT_GE(free, inside * 95 / 100) << free << " of " << inside;
  // Behind the walls: never reached by a ray.
  for (const Eigen::Vector3d& p :
       {at(-0.5, 2, 1.5), at(6.5, 2, 1.5), at(3, -0.5, 1.5), at(3, 4.5, 1.5)})
    EXPECT_EQ(map.state(p), VoxelState::kUnknown) << p.transpose();
  // The free volume cannot exceed the room's (and the walls' shell fits in
  // the occupied count): 6 x 4 x 3 = 72 m^3 of inside.
  const VoxelCounts counts = map.counts();
  EXPECT_LE(counts.free_volume_m3, 72.0 + 1e-9);
  EXPECT_GT(counts.free_volume_m3, 20.0);
}

// The insertion against OctoMap's own insertPointCloud on the same scans: the
// same .bt bytes and the same occupancy at every voxel of the room. Rays
// longer than max_range (which only clear space) and keys outside the dense
// mirror (which take the hash-set path) both occur.
TEST_P(RoomMap, InsertionMatchesOctomapsInsertPointCloud) {
  VoxelMapConfig config;
  config.resolution_m = 0.1;
  config.max_range_m = 3.0;
  config.discretize = GetParam();
  config.dense_bounds = Eigen::AlignedBox3d(at(1, 1, 0), at(4, 3, 2));
  VoxelMap map(config);
  octomap::OcTree reference(config.resolution_m);
  reference.setProbHit(config.prob_hit);
  reference.setProbMiss(config.prob_miss);
  reference.setClampingThresMin(config.clamping_min);
  reference.setClampingThresMax(config.clamping_max);
  reference.setOccupancyThres(config.occupancy_threshold);

  const render::Scene scene = room_scene();
  const render::DepthCameraConfig cc = room_camera(96, 72);
  const render::DepthCamera camera(cc);
  for (int k = 0; k < 12; ++k) {
    const double yaw = 0.7 * k;
    const geometry::SE3 T_W_B(Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())),
                              at(1.0 + 0.35 * k, 1.0 + 0.15 * k, 1.2 + 0.05 * k));
    const geometry::SE3 T_W_C = T_W_B * cc.T_B_C;
    const auto points = camera.to_points(camera.render(scene, T_W_C), T_W_C);
    map.insert(T_W_C.translation, points);
    octomap::Pointcloud cloud;
    for (const auto& p : points) cloud.push_back(p.x(), p.y(), p.z());
    const Eigen::Vector3d& o = T_W_C.translation;
    reference.insertPointCloud(cloud, octomap::point3d(o.x(), o.y(), o.z()), config.max_range_m,
                               false, config.discretize);
  }
  std::ostringstream expected(std::ios::binary);
  {
    const geometry::StderrCapture quiet;  // octomap reports " done." on stderr
    ASSERT_TRUE(reference.writeBinaryConst(expected));
  }
  EXPECT_TRUE(map.binary() == expected.str());
  int compared = 0;
  for (double x = -0.25; x < 6.4; x += 0.1)
    for (double y = -0.25; y < 4.4; y += 0.1)
      for (double z = -0.25; z < 3.4; z += 0.1) {
        const Eigen::Vector3d p = at(x, y, z);
        const octomap::OcTreeNode* node = reference.search(p.x(), p.y(), p.z());
        ASSERT_EQ(map.probability(p), node == nullptr ? -1.0 : node->getOccupancy())
            << p.transpose();
        compared += node != nullptr;
      }
  EXPECT_GT(compared, 10000);
}

INSTANTIATE_TEST_SUITE_P(Insertion, RoomMap, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "discretized" : "exact"; });

TEST(VoxelMap, BinaryFileOpensWithOctomapsReader) {
  VoxelMapConfig config;
  config.max_range_m = 8.0;
  const VoxelMap map = scanned_room(config);
  const auto path = fpx::test::temp_path("voxel_map_test.bt");
  map.write_binary(path.string());
  octomap::OcTree tree(0.1);
  ASSERT_TRUE(tree.readBinary(path.string()));
  EXPECT_DOUBLE_EQ(tree.getResolution(), config.resolution_m);
  // Binary files keep the maximum-likelihood state: compare leaf counts and
  // a few lookups.
  std::size_t occupied = 0, free = 0;
  const unsigned depth = tree.getTreeDepth();
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) {
    const std::size_t n = std::size_t{1} << (3 * (depth - it.getDepth()));
    (tree.isNodeOccupied(*it) ? occupied : free) += n;
  }
  const VoxelCounts counts = map.counts();
  EXPECT_EQ(occupied, counts.occupied);
  EXPECT_EQ(free, counts.free);
  for (const Eigen::Vector3d& p : {at(3, 0.02, 1.5), at(3, 2, 1.5)}) {
    const octomap::OcTreeNode* node = tree.search(p.x(), p.y(), p.z());
    ASSERT_NE(node, nullptr);
    EXPECT_EQ(tree.isNodeOccupied(node), map.state(p) == VoxelState::kOccupied);
  }
  std::filesystem::remove(path);
}

TEST(VoxelMap, CopyIsDeep) {
  VoxelMapConfig config;
  config.max_range_m = 8.0;
  const VoxelMap map = scanned_room(config);
  VoxelMap copy = map.copy();
  EXPECT_EQ(copy.binary(), map.binary());
  EXPECT_EQ(copy.scans(), map.scans());
  // A scan into the copy (a ray up at the ceiling the camera never saw)
  // leaves the original as it was.
  const Eigen::Vector3d ceiling = at(3, 2, 2.95);
  ASSERT_EQ(map.state(ceiling), VoxelState::kUnknown);
  const std::vector<Eigen::Vector3f> up{ceiling.cast<float>()};
  copy.insert(at(3, 2, 1.5), up);
  EXPECT_NE(copy.binary(), map.binary());
  EXPECT_EQ(map.state(ceiling), VoxelState::kUnknown);
  EXPECT_EQ(copy.state(ceiling), VoxelState::kOccupied);
  EXPECT_EQ(copy.scans(), map.scans() + 1);
}

TEST(VoxelMap, KnownBoundsHoldTheScannedRoom) {
  EXPECT_TRUE(VoxelMap{}.known_bounds().isEmpty());
  VoxelMapConfig config;
  config.max_range_m = 8.0;
  const Eigen::AlignedBox3d box = scanned_room(config).known_bounds();
  // The closed room stops every ray: what is known lies within a voxel of it
  // (pruned nodes may round it out to their cubes' edges).
  const Eigen::Vector3d margin = Eigen::Vector3d::Constant(2.0 * config.resolution_m);
  const Eigen::AlignedBox3d room(kRoom.lo - margin, kRoom.hi + margin);
  EXPECT_TRUE(room.contains(box)) << box.min().transpose() << " / " << box.max().transpose();
  EXPECT_TRUE(box.contains(at(0.3, 0.3, 1.5)));
  EXPECT_TRUE(box.contains(at(5.7, 3.7, 1.5)));
}

TEST(VoxelMap, RejectsBadConfig) {
  VoxelMapConfig c;
  c.resolution_m = 0.0;
  EXPECT_THROW(VoxelMap{c}, std::invalid_argument);
  c = {};
  c.prob_hit = 1.0;
  EXPECT_THROW(VoxelMap{c}, std::invalid_argument);
}

}  // namespace
}  // namespace fpx::explorer
