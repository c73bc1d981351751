// The scans kept for re-integration: their corrected poses follow their
// keyframes (T_W_C = T_W_K T_O_K^-1 T_O_C), the shift is measured against
// where they were integrated, scans of keyframes out of the window leave in
// order, and the depth survives storage to the millimetre.

#include "fpx/explorer/sim/scan_archive.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace fpx::explorer {
namespace {

geometry::SE3 pose(double x, double y, double yaw) {
  return {Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())), {x, y, 1.0}};
}

Keyframe keyframe(std::uint32_t id, const geometry::SE3& T_O_B, const geometry::SE3& T_W_B) {
  Keyframe k;
  k.id = id;
  k.T_O_B = T_O_B;
  k.T_W_B = T_W_B;
  return k;
}

render::DepthImage image(std::vector<float> depth) {
  render::DepthImage im;
  im.width = static_cast<int>(depth.size());
  im.height = 1;
  im.depth = std::move(depth);
  return im;
}

TEST(ScanArchive, CorrectedPoseFollowsTheKeyframe) {
  // Keyframe 1 at odometry (2, 0, 0 rad), estimated there; a scan 1 m ahead.
  std::vector<Keyframe> kfs{keyframe(0, pose(0, 0, 0), pose(0, 0, 0)),
                            keyframe(1, pose(2, 0, 0), pose(2, 0, 0))};
  ScanArchive archive;
  const geometry::SE3 T_O_C = pose(3, 0, 0);
  archive.add(kfs[1], T_O_C, T_O_C, image({1.0f}));
  EXPECT_NEAR(archive.max_shift(kfs), 0.0, 1e-12);
  // A loop closure turns keyframe 1 by 90 deg about its position and moves
  // it 0.5 m in y: the scan's camera lies 1 m ahead of it along +y now.
  kfs[1].T_W_B = pose(2, 0.5, std::numbers::pi / 2);
  const Eigen::Vector3d expected(2.0, 1.5, 1.0);
  EXPECT_NEAR(archive.max_shift(kfs), (expected - T_O_C.translation).norm(), 1e-12);
  const std::vector<PlacedScan> placed = archive.place(kfs);
  ASSERT_EQ(placed.size(), 1u);
  EXPECT_LT((placed[0].T_W_C.translation - expected).norm(), 1e-12);
  EXPECT_NEAR(archive.max_shift(kfs), 0.0, 1e-12);  // integrated there from now on
}

TEST(ScanArchive, ScansOfSettledKeyframesLeaveInOrder) {
  std::vector<Keyframe> kfs;
  for (std::uint32_t k = 0; k < 4; ++k)
    kfs.push_back(keyframe(k, pose(k, 0, 0), pose(k, 0.1 * k, 0)));
  ScanArchive archive;
  for (std::uint32_t k = 0; k < 4; ++k)
    for (int n = 0; n < 2; ++n) archive.add(kfs[k], pose(k, 0, 0), pose(k, 0, 0), image({1.0f}));
  EXPECT_EQ(archive.settled(2), 4u);
  EXPECT_TRUE(archive.has_settled(4, 2));
  EXPECT_FALSE(archive.has_settled(5, 2));
  const std::vector<PlacedScan> settled = archive.take_settled(kfs, 2);
  ASSERT_EQ(settled.size(), 4u);
  for (std::size_t n = 0; n < settled.size(); ++n) {
    EXPECT_EQ(settled[n].scan->index, n);
    EXPECT_NEAR(settled[n].T_W_C.translation.y(), 0.1 * settled[n].scan->keyframe, 1e-12);
  }
  EXPECT_EQ(archive.size(), 4u);
  EXPECT_EQ(archive.next_index(), 8u);
  EXPECT_EQ(archive.settled(2), 0u);
  // The kept scans' shift is keyframe 3's 0.3 m.
  EXPECT_NEAR(archive.max_shift(kfs), 0.3, 1e-12);
}

TEST(ScanArchive, DepthSurvivesToTheMillimetre) {
  ScanArchive archive;
  const Keyframe kf = keyframe(0, pose(0, 0, 0), pose(0, 0, 0));
  archive.add(kf, pose(0, 0, 0), pose(0, 0, 0), image({0.0f, render::kDropout, 1.2344f, 4.9996f}));
  const std::vector<PlacedScan> placed = archive.place(std::vector<Keyframe>{kf});
  const render::DepthImage back = placed.at(0).scan->image();
  ASSERT_EQ(back.depth.size(), 4u);
  EXPECT_EQ(back.depth[0], 0.0f);  // no return stays no return
  EXPECT_EQ(back.depth[1], render::kDropout);
  EXPECT_NEAR(back.depth[2], 1.234f, 1e-6);
  EXPECT_NEAR(back.depth[3], 5.0f, 1e-6);
}

TEST(ScanArchive, RejectsBadConfig) {
  MapReintegrationConfig c;
  c.min_shift_m = 0.0;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = {};
  c.min_interval_s = -1.0;
  EXPECT_THROW(c.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace fpx::explorer
