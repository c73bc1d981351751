#include "fpx/explorer/voxel_map.hpp"

#include <octomap/OcTree.h>

#include <sstream>
#include <stdexcept>

#include "fpx/geometry/atomic_write.hpp"

namespace fpx::explorer {

struct VoxelMap::Impl {
  explicit Impl(double resolution) : tree(resolution) {}
  octomap::OcTree tree;
  octomap::Pointcloud scratch;
  std::size_t scans = 0;
};

VoxelMap::VoxelMap(const VoxelMapConfig& config) : config_(config) {
  auto probability = [](double p) { return p > 0.0 && p < 1.0; };
  if (!(config.resolution_m > 0.0)) throw std::invalid_argument("voxel resolution must be > 0");
  if (!(config.max_range_m > 0.0)) throw std::invalid_argument("voxel max range must be > 0");
  if (!probability(config.prob_hit) || !probability(config.prob_miss) ||
      !probability(config.clamping_min) || !probability(config.clamping_max) ||
      !probability(config.occupancy_threshold))
    throw std::invalid_argument("voxel map probabilities must lie in (0, 1)");
  impl_ = std::make_unique<Impl>(config.resolution_m);
  auto& tree = impl_->tree;
  tree.setProbHit(config.prob_hit);
  tree.setProbMiss(config.prob_miss);
  tree.setClampingThresMin(config.clamping_min);
  tree.setClampingThresMax(config.clamping_max);
  tree.setOccupancyThres(config.occupancy_threshold);
}

VoxelMap::~VoxelMap() = default;
VoxelMap::VoxelMap(VoxelMap&&) noexcept = default;
VoxelMap& VoxelMap::operator=(VoxelMap&&) noexcept = default;

void VoxelMap::insert(const Eigen::Vector3d& origin_W, std::span<const Eigen::Vector3f> points_W) {
  octomap::Pointcloud& cloud = impl_->scratch;
  cloud.clear();
  cloud.reserve(points_W.size());
  for (const auto& p : points_W) cloud.push_back(p.x(), p.y(), p.z());
  const octomap::point3d origin(static_cast<float>(origin_W.x()), static_cast<float>(origin_W.y()),
                                static_cast<float>(origin_W.z()));
  impl_->tree.insertPointCloud(cloud, origin, config_.max_range_m, /*lazy_eval=*/false,
                               config_.discretize);
  ++impl_->scans;
}

VoxelState VoxelMap::state(const Eigen::Vector3d& p_W) const {
  const octomap::OcTreeNode* node = impl_->tree.search(p_W.x(), p_W.y(), p_W.z());
  if (node == nullptr) return VoxelState::kUnknown;
  return impl_->tree.isNodeOccupied(node) ? VoxelState::kOccupied : VoxelState::kFree;
}

double VoxelMap::probability(const Eigen::Vector3d& p_W) const {
  const octomap::OcTreeNode* node = impl_->tree.search(p_W.x(), p_W.y(), p_W.z());
  return node == nullptr ? -1.0 : node->getOccupancy();
}

VoxelCounts VoxelMap::counts() const {
  VoxelCounts c;
  const auto& tree = impl_->tree;
  const double leaf = config_.resolution_m * config_.resolution_m * config_.resolution_m;
  // Pruned inner nodes stand for 8^(max_depth - depth) leaves.
  const unsigned max_depth = tree.getTreeDepth();
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    const std::size_t n = std::size_t{1} << (3 * (max_depth - it.getDepth()));
    if (tree.isNodeOccupied(*it)) {
      c.occupied += n;
    } else {
      c.free += n;
    }
  }
  c.occupied_volume_m3 = static_cast<double>(c.occupied) * leaf;
  c.free_volume_m3 = static_cast<double>(c.free) * leaf;
  return c;
}

std::size_t VoxelMap::memory_bytes() const { return impl_->tree.memoryUsage(); }
std::size_t VoxelMap::scans() const { return impl_->scans; }

std::string VoxelMap::binary() const {
  std::ostringstream out(std::ios::binary);
  // writeBinaryConst: the const overload writes the ML tree without pruning
  // the caller's copy.
  if (!impl_->tree.writeBinaryConst(out)) throw std::runtime_error("octomap writeBinary failed");
  return out.str();
}

void VoxelMap::write_binary(const std::string& path) const {
  geometry::write_file_atomically(path, binary());
}

}  // namespace fpx::explorer
