#include "single_thread_kdtree.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace fpx::floorplan::detail {

void SingleThreadKdTree::setInputCloud(const PointCloudConstPtr& cloud,
                                       const IndicesConstPtr& indices) {
  pcl::search::KdTree<pcl::PointXYZ>::setInputCloud(cloud, indices);
  index_.reset();
  xyz_.clear();
  if (!cloud || cloud->empty() || indices) return;
  xyz_.reserve(3 * cloud->size());
  for (const pcl::PointXYZ& p : *cloud) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      xyz_.clear();
      return;
    }
    xyz_.insert(xyz_.end(), {p.x, p.y, p.z});
  }
  // As pcl::KdTreeFLANN::setInputCloud builds it.
  index_ = std::make_unique<Index>(flann::Matrix<float>(xyz_.data(), cloud->size(), 3),
                                   flann::KDTreeSingleIndexParams(15));
  index_->buildIndex();
}

int SingleThreadKdTree::nearestKSearch(const pcl::PointXYZ& point, int k, pcl::Indices& k_indices,
                                       std::vector<float>& k_sqr_distances) const {
  if (!index_ || k > KNN_HEAP_THRESHOLD)  // FLANN would use its heap result set
    return pcl::search::KdTree<pcl::PointXYZ>::nearestKSearch(point, k, k_indices, k_sqr_distances);
  // pcl::KdTreeFLANN::nearestKSearch: k clamped to the cloud, outputs sized k.
  const auto n = static_cast<int>(xyz_.size() / 3);
  k = std::clamp(k, 0, n);
  k_indices.resize(static_cast<std::size_t>(k));
  k_sqr_distances.resize(static_cast<std::size_t>(k));
  if (k == 0) return 0;
  // flann::NNIndex::knnSearch for one query (k <= KNN_HEAP_THRESHOLD: the
  // simple result set), with PCL's parameters: unlimited checks, eps 0, sorted.
  const float query[3] = {point.x, point.y, point.z};
  const flann::SearchParams params(-1, 0.0f, true);
  flann::KNNSimpleResultSet<float> result(static_cast<std::size_t>(k));
  result.clear();
  index_->findNeighbors(result, query, params);
  const std::size_t found = std::min(result.size(), static_cast<std::size_t>(k));
  std::array<std::size_t, KNN_HEAP_THRESHOLD> ids;  // k <= the threshold: no allocation per query
  result.copy(ids.data(), k_sqr_distances.data(), found, true);
  for (std::size_t i = 0; i < found; ++i) k_indices[i] = static_cast<pcl::index_t>(ids[i]);
  return static_cast<int>(found);
}

}  // namespace fpx::floorplan::detail
