// The simulator's world: Embree line of sight against the exact box oracle,
// and landmark observation in the built-in maze.

#include "fpx/explorer/world.hpp"

#include <gtest/gtest.h>

#include <random>

#include "box_world.hpp"
#include "fpx/explorer/scene_line_of_sight.hpp"

namespace fpx::explorer {
namespace {

TEST(SceneLineOfSight, AgreesWithExactBoxOcclusion) {
  // A 10 x 8 x 3 room with two solid pillars.
  const std::vector<test::Box> pillars{{{3, 2, 0}, {4, 5, 3}}, {{6, 4, 0}, {7.5, 6, 2}}};
  geometry::TriangleMesh mesh;
  test::add_box_faces(mesh, {{0, 0, 0}, {10, 8, 3}}, true, geometry::TextureClass::kTextured,
                      geometry::TextureClass::kSparse);
  for (const auto& p : pillars)
    test::add_box_faces(mesh, p, false, geometry::TextureClass::kTextured,
                        geometry::TextureClass::kTextured);
  const render::Scene scene(mesh);
  const SceneLineOfSight embree(scene);
  const test::BoxLineOfSight exact(pillars);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> x(0.1, 9.9), y(0.1, 7.9), z(0.1, 2.9);
  std::vector<Eigen::Vector3d> to;
  for (int i = 0; i < 2000; ++i) to.emplace_back(x(rng), y(rng), z(rng));
  std::size_t disagree = 0, blocked = 0;
  for (int k = 0; k < 20; ++k) {
    const Eigen::Vector3d from(x(rng), y(rng), z(rng));
    bool inside = false;
    for (const auto& p : pillars)
      inside |= (from.array() >= p.lo.array()).all() && (from.array() <= p.hi.array()).all();
    if (inside) continue;
    std::vector<std::uint8_t> a(to.size()), b(to.size());
    embree.visible(from, to, a);
    exact.visible(from, to, b);
    for (std::size_t i = 0; i < to.size(); ++i) {
      bool target_inside = false;
      for (const auto& p : pillars)
        target_inside |= (to[i].array() > p.lo.array()).all() && (to[i].array() < p.hi.array()).all();
      if (target_inside) continue;
      disagree += a[i] != b[i];
      blocked += b[i] == 0;
    }
  }
  EXPECT_GT(blocked, 1000u);  // the pillars do occlude
  EXPECT_EQ(disagree, 0u);
}

TEST(World, MazeStartPoseSeesTexturedWalls) {
  const World world(floorplan::import_environment("maze"), {}, 0);
  EXPECT_GT(world.landmarks().landmarks().size(), 5000u);
  const auto& s = world.start();
  const geometry::SE3 T_W_B(
      Eigen::Quaterniond(Eigen::AngleAxisd(s.yaw_rad, Eigen::Vector3d::UnitZ())), s.position);
  const SceneLineOfSight los(world.scene());
  ObservationConfig config;
  LandmarkObserver observer(config, world.landmarks(), los);
  std::mt19937_64 rng(1);
  std::size_t best = 0;
  // Turn on the spot: some heading must face a wall within range.
  for (int k = 0; k < 8; ++k) {
    const double yaw = s.yaw_rad + k * std::numbers::pi / 4.0;
    const geometry::SE3 T(Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())),
                          s.position);
    std::vector<ObservedLandmark> seen;
    observer.observe(T, rng, seen);
    best = std::max(best, seen.size());
  }
  EXPECT_GE(best, 10u) << "start " << s.position.transpose();
  (void)T_W_B;
}

}  // namespace
}  // namespace fpx::explorer
