#include "fpx/explorer/planning/floorplan_reference.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "fpx/explorer/sim/pose_graph.hpp"
#include "fpx/explorer/sim/world.hpp"
#include "fpx/floorplan/import.hpp"
#include "fpx/render/depth_camera.hpp"

namespace fpx::explorer {
namespace {

geometry::SE3 pose(double x, double y, double yaw) {
  return geometry::SE3(Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())),
                       Eigen::Vector3d(x, y, 1.5));
}

// A 6 m x 4 m room with a 1 m pillar: the walls in view fix x, y and yaw.
World room() {
  floorplan::EnvironmentPlan env;
  env.plan.free.outer = {{{0, 0}, {6, 0}, {6, 4}, {0, 4}}};
  env.plan.free.holes = {{{{4.5, 1}, {4.5, 2}, {5.5, 2}, {5.5, 1}}}};
  return World(std::move(env), {}, 3);
}

// The simulator's mapping camera: 96 x 72 px over 90 deg.
render::DepthCamera mapping_camera() {
  render::DepthCameraConfig cc;
  cc.width = 96;
  cc.height = 72;
  return render::DepthCamera(cc);
}

// Flies back and forth looking along +x; from scan `jump` on, the odometry
// frame is rotated 30 deg (beyond the 20 deg plausibility gate), so matches
// from the carried correction fail. Returns the planar error of the
// reference at the end.
double fly(const World& world, FloorPlanReference& reference, int scans, int jump) {
  const render::DepthCamera camera = mapping_camera();
  const geometry::SE3 T_B_C = camera.config().T_B_C;
  const geometry::SE3 T_O_W(Eigen::Quaterniond(Eigen::AngleAxisd(0.52, Eigen::Vector3d::UnitZ())),
                            Eigen::Vector3d(0.4, -0.3, 0.0));
  geometry::SE3 truth;
  for (int k = 0; k < scans; ++k) {
    const double x = 1.2 + 0.5 * (k % 4);
    const double y = 1.6 + 0.2 * ((k / 4) % 3);
    truth = pose(x, y, 0.05 * ((k % 3) - 1));
    const geometry::SE3 T_O_B = k < jump ? truth : T_O_W * truth;
    reference.add_scan(T_O_B, truth, T_B_C, camera.render(world.scene(), truth * T_B_C), camera);
    reference.set_pose(T_O_B, truth);
  }
  const Waypoint now = reference.now();
  return (now.position - truth.translation).head<2>().norm();
}

TEST(FloorPlanReference, ALostCorrectionIsRecoveredFromTheSlamEstimate) {
  const World world = room();
  // 40 scans 0.5 m apart: the jump at scan 6 leaves > 10 m of travel to recover in.
  FloorPlanReference recovering(world.plan());
  const double error = fly(world, recovering, 40, 6);
  EXPECT_GT(recovering.stats().by_status[0], 0u);  // matches were accepted before the jump
  EXPECT_GE(recovering.stats().recoveries, 1u);
  EXPECT_LT(error, 0.1);
  // Without the retry the carried correction stays 30 deg off.
  FloorPlanReference stuck(world.plan(), {}, {}, 1e9);
  EXPECT_GT(fly(world, stuck, 40, 6), 0.5);
  EXPECT_EQ(stuck.stats().recoveries, 0u);
}

// The furnished office: the agent is given the empty plan and flies through
// the furnished map. From the corridor through the first south room's door
// into the room, turning about in it at 1.2 m: desks and cabinets hide part
// of the plan's walls, and the localizer, started 0.5 m and 3 deg off,
// still converges on the plan.
TEST(FloorPlanReference, AFurnishedWorldOccludesThePlansWallsAndTheLocalizerConverges) {
  WorldConfig furnished;  // kEnvironment: the office's furnished world
  WorldConfig bare;
  bare.truth = TrueWorld::kPlan;
  const World world(floorplan::import_environment("office"), furnished, 0);
  const World plan_only(floorplan::import_environment("office"), bare, 0);
  ASSERT_FALSE(world.world_is_plan());
  const render::DepthCamera camera = mapping_camera();
  const geometry::SE3 T_B_C = camera.config().T_B_C;
  const geometry::SE3 T_O_W(Eigen::Quaterniond(Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitZ())),
                            Eigen::Vector3d(0.4, 0.3, 0.0));
  FloorPlanReference reference(world.plan());
  std::vector<geometry::SE3> path;
  for (double y = 10.0; y >= 5.0; y -= 0.25) path.push_back(pose(2.0, y, -M_PI / 2));
  for (double a = -M_PI / 2; a < 1.5 * M_PI; a += 0.2) path.push_back(pose(2.0, 5.0, a));
  for (double x = 2.0; x <= 6.0; x += 0.25) path.push_back(pose(x, 5.0, 0.3 * std::sin(x)));
  std::size_t pixels = 0, occluded = 0;
  geometry::SE3 truth;
  for (geometry::SE3 T : path) {
    truth = T;
    truth.translation.z() = 1.2;
    const render::DepthImage seen = camera.render(world.scene(), truth * T_B_C);
    const render::DepthImage drawn = camera.render(plan_only.scene(), truth * T_B_C);
    for (std::size_t i = 0; i < seen.depth.size(); ++i) {
      pixels += drawn.depth[i] > 0.0f;
      occluded += drawn.depth[i] > 0.0f && seen.depth[i] < drawn.depth[i] - 0.05f;
    }
    const geometry::SE3 T_O_B = T_O_W * truth;
    reference.add_scan(T_O_B, T_O_B, T_B_C, seen, camera);
    reference.set_pose(T_O_B, T_O_B);
  }
  // What the camera sees is not the plan: furniture in front of its walls.
  EXPECT_GT(double(occluded) / double(pixels), 0.05);
  // Most scans see one wall (degenerate) or furniture before it (poor fits);
  // the accepted ones suffice.
  EXPECT_GE(reference.stats().by_status[0], 2u);
  const Waypoint now = reference.now();
  EXPECT_LT((now.position - truth.translation).head<2>().norm(), 0.15);
  // ... where the odometry alone stays off by its offset.
  EXPECT_GT(((T_O_W * truth).translation - truth.translation).head<2>().norm(), 0.4);
}

}  // namespace
}  // namespace fpx::explorer
