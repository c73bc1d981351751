#pragma once
// Internal to the floor-plan matching (PCL headers stay out of public ones).

#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>

#include <flann/flann.hpp>
#include <memory>
#include <vector>

namespace fpx::floorplan::detail {

/// PCL's kd-tree search for GICP with the same answers, faster.
/// PCL's KdTreeFLANN passes every single-point query through FLANN's batch
/// knnSearch, which opens an OpenMP parallel region per call (a team, a
/// barrier and a futex wake each time: a fifth of a floor-plan-aided run's
/// CPU). This tree builds the same FLANN index (KDTreeSingleIndex, 15 points
/// per leaf, PCL's float x, y, z) and runs what knnSearch runs for one query
/// (findNeighbors into a KNNSimpleResultSet, exact search, sorted), so the
/// neighbours and distances are bit-identical. Clouds with a non-finite
/// point (PCL then maps indices) fall back to PCL's own search.
class SingleThreadKdTree : public pcl::search::KdTree<pcl::PointXYZ> {
 public:
  using Ptr = std::shared_ptr<SingleThreadKdTree>;

  SingleThreadKdTree() : pcl::search::KdTree<pcl::PointXYZ>(true) {}

  void setInputCloud(const PointCloudConstPtr& cloud,
                     const IndicesConstPtr& indices = IndicesConstPtr()) override;

  int nearestKSearch(const pcl::PointXYZ& point, int k, pcl::Indices& k_indices,
                     std::vector<float>& k_sqr_distances) const override;
  using pcl::search::KdTree<pcl::PointXYZ>::nearestKSearch;

 private:
  using Index = flann::KDTreeSingleIndex<flann::L2_Simple<float>>;
  std::vector<float> xyz_;  // the cloud as FLANN reads it, row-major [m]
  std::unique_ptr<Index> index_;
};

}  // namespace fpx::floorplan::detail
