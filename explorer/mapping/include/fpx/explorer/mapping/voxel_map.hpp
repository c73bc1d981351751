#pragma once
// The agent's voxel map: an OctoMap occupancy octree fed with depth points
// placed at the agent's *estimated* camera pose (so drift bends the map, as it
// does on a real robot). OctoMap stays behind a pimpl: this header does not
// include it.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace fpx::explorer {

struct VoxelMapConfig {
  double resolution_m = 0.15;  ///< leaf voxel edge [m]
  /// Rays are integrated up to this length; a point farther away only clears
  /// the free space up to it (how no-return pixels are inserted) [m].
  double max_range_m = 5.0;
  double prob_hit = 0.7;             ///< occupancy probability of an endpoint update [-]
  double prob_miss = 0.4;            ///< occupancy probability of a traversed-voxel update [-]
  double clamping_min = 0.1192;      ///< lower clamping threshold (OctoMap's default) [-]
  double clamping_max = 0.971;       ///< upper clamping threshold (OctoMap's default) [-]
  double occupancy_threshold = 0.5;  ///< above: occupied, below: free [-]
  /// OctoMap's discretized insertion (one ray per endpoint voxel): 5-10x
  /// faster at the cost of sub-voxel endpoint accuracy.
  bool discretize = true;
  /// Queries inside this box read a dense voxel-state mirror (one byte per
  /// voxel, kept in step with every octree update) instead of searching the
  /// octree: the gain evaluation's ray casts are mostly such lookups. Outside
  /// it (or without it) the octree is searched. [m, world]
  std::optional<Eigen::AlignedBox3d> dense_bounds;
};

enum class VoxelState : std::uint8_t { kUnknown = 0, kFree = 1, kOccupied = 2 };

struct VoxelCounts {
  std::size_t occupied = 0;  ///< leaf voxels (at map resolution) above the threshold [-]
  std::size_t free = 0;      ///< leaf voxels below it [-]
  double occupied_volume_m3 = 0.0;
  double free_volume_m3 = 0.0;
};

class VoxelMap {
 public:
  /// Throws std::invalid_argument for a non-positive resolution or range, or
  /// probabilities outside (0, 1).
  explicit VoxelMap(const VoxelMapConfig& config = {});
  ~VoxelMap();
  VoxelMap(VoxelMap&&) noexcept;
  VoxelMap& operator=(VoxelMap&&) noexcept;
  /// A deep copy: the octree, the dense mirror and the scan count.
  VoxelMap copy() const;

  /// Integrates one scan: rays from `origin_W` to every point (world frame).
  void insert(const Eigen::Vector3d& origin_W, std::span<const Eigen::Vector3f> points_W);

  /// Marks every voxel whose centre lies in the axis-aligned box free (as a
  /// miss-saturated update): the space the MAV's own body occupies at the
  /// start, which its camera cannot look into but which is known empty.
  void mark_free(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);

  VoxelState state(const Eigen::Vector3d& p_W) const;
  /// Occupancy probability at p_W, or -1 when the voxel is unknown.
  double probability(const Eigen::Vector3d& p_W) const;
  VoxelCounts counts() const;
  /// The box around every known (free or occupied) voxel; empty for an empty
  /// map. Walks the octree's leaves [m].
  Eigen::AlignedBox3d known_bounds() const;

  /// Walks the voxels on the segment origin -> end (the origin's voxel
  /// excluded) and appends the packed keys (see pack) of the unknown voxels to
  /// `out`, stopping after the first occupied voxel (the view is blocked
  /// there). With `frontier_only`, only unknown voxels that have an occupied
  /// face neighbour count (unseen space next to a seen surface). Returns the
  /// number of voxels visited.
  std::size_t trace_unknown(const Eigen::Vector3d& origin, const Eigen::Vector3d& end,
                            bool frontier_only, std::vector<std::uint64_t>& out) const;
  /// True when every voxel touched by the segment is known free (the
  /// endpoints' voxels included). Unknown counts as blocked.
  bool segment_free(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const;
  /// The centre of the voxel of a packed key [m].
  Eigen::Vector3d key_centre(std::uint64_t packed) const;
  std::size_t memory_bytes() const;  ///< OctoMap's own estimate [bytes]
  std::size_t scans() const;         ///< scans inserted so far [-]
  const VoxelMapConfig& config() const { return config_; }

  /// Writes the maximum-likelihood octree in OctoMap's binary format (.bt),
  /// atomically (temporary file, then rename). Throws std::runtime_error.
  void write_binary(const std::string& path) const;
  /// The .bt bytes (as octomap's writeBinary produces them).
  std::string binary() const;

 private:
  struct Impl;
  VoxelMapConfig config_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fpx::explorer
