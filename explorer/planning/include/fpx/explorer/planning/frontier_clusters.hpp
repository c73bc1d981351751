#pragma once
// FUEL's frontier information structure (Zhou et al. 2021, Sec. IV), on a
// slice of the agent's voxel map at the flight height: frontier cells (free,
// an unknown voxel among the four horizontal neighbours, as frontier_cells.hpp)
// grouped by region growing (8-connected) into clusters, a cluster with a cell
// farther than cluster_max_extent_m from its mean split in two along its main
// axis (PCA) until none is; each cluster keeps its cells, mean, bounding box
// and a few candidate viewpoints, best first. Updated incrementally: only the
// clusters whose box meets the region the map changed in are examined, and
// only those with a cell that is no longer a frontier are removed and grown
// again; every other cluster keeps its id and viewpoints.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "fpx/explorer/mapping/voxel_map.hpp"
#include "fpx/explorer/planning/fuel_config.hpp"
#include "fpx/explorer/sim/kinematics.hpp"

namespace fpx::explorer {

struct FuelViewpoint {
  Waypoint pose;          ///< at the flight height, facing the cluster (agent frame)
  int visible_cells = 0;  ///< of the cluster's evaluated cells [-]
};

struct FrontierCluster {
  std::uint64_t id = 0;                            ///< unique within the structure's life [-]
  std::vector<Eigen::Vector2i> cells;              ///< voxel indices (x, y) of the slice
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();  ///< of the cell centres [m]
  Eigen::AlignedBox2d box;                         ///< of the cell centres [m]
  std::vector<FuelViewpoint> viewpoints;           ///< best first, never empty
};

struct FrontierUpdateStats {
  std::size_t removed = 0;  ///< clusters removed because a cell changed [-]
  std::size_t added = 0;    ///< clusters grown (with a viewpoint) [-]
  std::size_t dropped = 0;  ///< grown clusters without a usable viewpoint [-]
};

class FrontierClusters {
 public:
  explicit FrontierClusters(const FuelConfig& config) : config_(config) {}

  /// Re-examines the clusters whose box meets `changed` [m, agent frame] on the
  /// slice through z_m, grows new clusters from the frontier cells there that
  /// no kept cluster owns, and scores their viewpoints in `map`.
  FrontierUpdateStats update(const VoxelMap& map, const Eigen::AlignedBox2d& changed, double z_m);
  const std::vector<FrontierCluster>& clusters() const { return clusters_; }
  const FrontierCluster* find(std::uint64_t id) const;
  /// Removes a viewpoint (it was tried and the cluster survived, or its leg
  /// was blocked); a cluster without viewpoints is removed. Returns whether
  /// the cluster is still there.
  bool remove_viewpoint(std::uint64_t id, std::size_t viewpoint);
  void remove(std::uint64_t id);
  /// New clusters whose mean lies within visited_radius_m of `p` are dropped.
  void add_visited(const Eigen::Vector2d& p) { visited_.push_back(p); }

 private:
  std::vector<FrontierCluster> grow(const VoxelMap& map, const Eigen::AlignedBox2d& region,
                                    long iz) const;
  std::vector<FrontierCluster> split(FrontierCluster cluster, double h) const;
  std::vector<FuelViewpoint> viewpoints(const VoxelMap& map, const FrontierCluster& c,
                                        double z) const;
  bool near_visited(const Eigen::Vector2d& p) const;

  FuelConfig config_;
  std::vector<FrontierCluster> clusters_;
  std::vector<Eigen::Vector2d> visited_;
  std::uint64_t next_id_ = 1;
};

/// Fills mean and box from the cells (voxel size h [m]).
void summarize(FrontierCluster& cluster, double h);

}  // namespace fpx::explorer
