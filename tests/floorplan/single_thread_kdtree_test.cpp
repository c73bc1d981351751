// The GICP search tree against PCL's own kd-tree (the same neighbours in the
// same order, bit for bit) and against brute-force distances.

#include "single_thread_kdtree.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

namespace fpx::floorplan::detail {
namespace {

// Two wall layers sampled every 0.1 m (many equidistant neighbours, as in the
// floor-plan matching) plus scattered points.
pcl::PointCloud<pcl::PointXYZ>::Ptr cloud() {
  auto c = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (const float z : {-0.05f, 0.05f})
    for (int i = 0; i < 120; ++i) {
      c->push_back({0.1f * static_cast<float>(i), 0.0f, z});
      c->push_back({0.0f, 0.1f * static_cast<float>(i), z});
    }
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.0f, 12.0f);
  for (int i = 0; i < 300; ++i) c->push_back({u(rng), u(rng), 0.0f});
  return c;
}

TEST(SingleThreadKdTree, SameNeighboursAsPclsKdTreeAndTheBruteForceDistances) {
  const auto points = cloud();
  SingleThreadKdTree fast;
  pcl::search::KdTree<pcl::PointXYZ> pcl_tree(true);
  fast.setInputCloud(points);
  pcl_tree.setInputCloud(points);
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-2.0f, 13.0f);
  std::vector<pcl::PointXYZ> queries(points->begin(), points->begin() + 240);  // on the grid
  for (int i = 0; i < 400; ++i) queries.push_back({u(rng), u(rng), 0.05f * (i % 3)});
  for (int i = 0; i < 120; ++i) queries.push_back({0.05f + 0.1f * i, 0.05f, 0.0f});  // ties
  for (const int k : {1, 5, 20}) {
    for (const pcl::PointXYZ& q : queries) {
      pcl::Indices a, b;
      std::vector<float> da, db;
      ASSERT_EQ(fast.nearestKSearch(q, k, a, da), pcl_tree.nearestKSearch(q, k, b, db));
      ASSERT_EQ(a, b);
      ASSERT_EQ(da, db);
      std::vector<float> brute;
      for (const pcl::PointXYZ& p : *points) {
        const float dx = p.x - q.x, dy = p.y - q.y, dz = p.z - q.z;
        brute.push_back(dx * dx + dy * dy + dz * dz);
      }
      std::partial_sort(brute.begin(), brute.begin() + k, brute.end());
      for (int i = 0; i < k; ++i) EXPECT_NEAR(da[i], brute[i], 1e-5f);
    }
  }
}

TEST(SingleThreadKdTree, KBeyondTheCloudIsClampedAsPclDoes) {
  auto few = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  few->push_back({0, 0, 0});
  few->push_back({1, 0, 0});
  SingleThreadKdTree fast;
  fast.setInputCloud(few);
  pcl::Indices idx;
  std::vector<float> d;
  EXPECT_EQ(fast.nearestKSearch(pcl::PointXYZ(0.9f, 0, 0), 5, idx, d), 2);
  ASSERT_EQ(idx.size(), 2u);
  EXPECT_EQ(idx[0], 1);
  EXPECT_EQ(idx[1], 0);
}

}  // namespace
}  // namespace fpx::floorplan::detail
