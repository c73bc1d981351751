#include "fpx/explorer/sim/loop_closure.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

namespace fpx::explorer {
namespace {

Keyframe keyframe(std::uint32_t id, double time, std::vector<std::uint32_t> ids) {
  Keyframe kf;
  kf.id = id;
  kf.time = time;
  for (auto i : ids) kf.measurements.push_back({i, Eigen::Vector3d(i, 0, 0), 0.01});
  return kf;
}

TEST(LoopCandidateIndex, PicksMostSharedAmongOldEnoughKeyframes) {
  LoopClosureConfig cfg;
  cfg.min_keyframe_gap = 3;
  cfg.min_time_gap = 2.0;
  cfg.min_shared_landmarks = 3;
  std::vector<Keyframe> kfs = {keyframe(0, 0, {1, 2, 3, 4}), keyframe(1, 1, {1, 2, 3, 4, 5}),
                               keyframe(2, 2, {1, 2, 3, 4, 5, 6}),
                               keyframe(3, 3, {1, 2, 3, 4, 5, 6}),
                               keyframe(4, 4, {1, 2, 3, 4, 5, 6})};
  LoopCandidateIndex index;
  for (const auto& k : kfs) index.add(k);
  // Query 4: gap allows keyframes <= 1, time gap allows time <= 2 -> kf 1 (5 shared).
  EXPECT_EQ(index.best_candidate(kfs[4], kfs, cfg), std::optional<std::uint32_t>(1));
  cfg.min_shared_landmarks = 6;
  EXPECT_EQ(index.best_candidate(kfs[4], kfs, cfg), std::nullopt);
  Eigen::Matrix3Xd a, b;
  shared_measurements(kfs[0], kfs[4], a, b);
  EXPECT_EQ(a.cols(), 4);
  EXPECT_EQ(a, b);
}

}  // namespace
}  // namespace fpx::explorer
