// TUM-style greedy timestamp association and index association on hand-made
// stamps whose correct pairing is worked out by hand in the comments.

#include "fpx/evaluation/metrics/association.hpp"

#include <gtest/gtest.h>

namespace fpx::evaluation {
namespace {

geometry::Trajectory stamps_only(std::initializer_list<double> stamps) {
  geometry::Trajectory t;
  for (double s : stamps) t.push_back(s, geometry::SE3::identity());
  return t;
}

TEST(AssociateByTime, GreedyBySmallestDifference) {
  // Candidates (|dt| < 0.02): (a0,b0) 0.005, (a0,b1) 0.011, (a2,b2) 0.010,
  // (a3,b3) 0.003, (a4,b3) 0.012. Greedy: a3-b3, a0-b0, a2-b2; (a0,b1) and
  // (a4,b3) lose their partners. b4 = 0.9 is far from everything.
  const geometry::Trajectory a = stamps_only({0.000, 0.100, 0.200, 0.300, 0.315});
  const geometry::Trajectory b = stamps_only({0.005, 0.011, 0.190, 0.303, 0.900});
  const Association m = associate_by_time(a, b);
  const Association expected = {{0, 0}, {2, 2}, {3, 3}};
  EXPECT_EQ(m, expected);
}

TEST(AssociateByTime, PrefersTheCloserPartnerNotTheEarlierOne) {
  // b0 = 1.010 is 0.010 from a0 and 0.005 from a1: a1 wins, a0 stays unpaired
  // (a nearest-neighbour search from a0 would have taken it).
  const geometry::Trajectory a = stamps_only({1.000, 1.015});
  const geometry::Trajectory b = stamps_only({1.010});
  const Association expected = {{1, 0}};
  EXPECT_EQ(associate_by_time(a, b), expected);
}

TEST(AssociateByTime, StrictThresholdAndOffset) {
  // Differences of exactly max_dt are rejected (exact binary fractions).
  const geometry::Trajectory a = stamps_only({1.0, 2.0});
  const geometry::Trajectory b = stamps_only({1.25, 2.125});
  const Association none_ok = associate_by_time(a, b, {.max_dt = 0.125, .offset = 0.0});
  const Association one = {{1, 1}};
  EXPECT_TRUE(associate_by_time(a, b, {.max_dt = 0.25, .offset = 0.0}) == one);
  EXPECT_TRUE(none_ok.empty());
  // With the offset -0.25 added to b: b' = {1.0, 1.875}: a0-b0 exact, a1-b1 0.125 < 0.2.
  const Association both = {{0, 0}, {1, 1}};
  EXPECT_EQ(associate_by_time(a, b, {.max_dt = 0.2, .offset = -0.25}), both);
}

TEST(AssociateByTime, ResultSortedByFirstStampAndUnsortedInputWorks) {
  geometry::Trajectory a = stamps_only({3.0, 1.0, 2.0});
  geometry::Trajectory b = stamps_only({2.001, 0.999, 3.002});
  const Association expected = {{1, 1}, {2, 0}, {0, 2}};
  EXPECT_EQ(associate_by_time(a, b), expected);
}

TEST(AssociateByTime, RejectsNonPositiveMaxDt) {
  const geometry::Trajectory a = stamps_only({1.0});
  EXPECT_THROW(associate_by_time(a, a, {.max_dt = 0.0, .offset = 0.0}), std::invalid_argument);
}

TEST(AssociateByIndex, PairsEqualIndicesAndRejectsLengthMismatch) {
  const geometry::Trajectory a = stamps_only({0, 1, 2});
  const Association expected = {{0, 0}, {1, 1}, {2, 2}};
  EXPECT_EQ(associate_by_index(a, stamps_only({5, 6, 7})), expected);
  EXPECT_THROW(associate_by_index(a, stamps_only({0, 1})), std::invalid_argument);
}

TEST(Synchronize, PicksTheAssociatedPoses) {
  geometry::Trajectory a = stamps_only({0.0, 1.0});
  a.poses[1].translation = {1, 2, 3};
  const geometry::Trajectory b = stamps_only({0.99});
  const SynchronizedPair s = synchronize(a, b, associate_by_time(a, b));
  ASSERT_EQ(s.a.size(), 1u);
  EXPECT_EQ(s.a.stamps[0], 1.0);
  EXPECT_EQ(s.b.stamps[0], 0.99);
  EXPECT_EQ(s.a.poses[0].translation, Eigen::Vector3d(1, 2, 3));
}

}  // namespace
}  // namespace fpx::evaluation
