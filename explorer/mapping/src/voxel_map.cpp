#include "fpx/explorer/mapping/voxel_map.hpp"

#include <octomap/OcTree.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "fpx/geometry/atomic_write.hpp"
#include "fpx/geometry/stderr_capture.hpp"

namespace fpx::explorer {

struct VoxelMap::Impl {
  explicit Impl(double resolution) : tree(resolution) {}
  octomap::OcTree tree;
  std::size_t scans = 0;
  // Dense mirror: VoxelState per key in [lo, lo + dims).
  octomap::OcTreeKey lo;
  int nx = 0, ny = 0, nz = 0;
  std::vector<std::uint8_t> dense;

  // A key's offset from the mirror's corner lo.
  struct Offset {
    int x, y, z;
  };
  Offset offset(const octomap::OcTreeKey& k) const {
    return {int(k[0]) - int(lo[0]), int(k[1]) - int(lo[1]), int(k[2]) - int(lo[2])};
  }
  // Inside the mirror and off its faces: the six neighbours are inside too.
  bool interior(const Offset& o) const {
    return o.x > 0 && o.y > 0 && o.z > 0 && o.x + 1 < nx && o.y + 1 < ny && o.z + 1 < nz;
  }
  // The mirror's index of an offset or a key, or kOutside.
  static constexpr std::size_t kOutside = ~std::size_t{0};
  std::size_t index(const Offset& o) const {
    if (dense.empty() || o.x < 0 || o.y < 0 || o.z < 0 || o.x >= nx || o.y >= ny || o.z >= nz)
      return kOutside;
    return (static_cast<std::size_t>(o.z) * ny + o.y) * nx + o.x;
  }
  std::size_t index(const octomap::OcTreeKey& k) const { return index(offset(k)); }
  std::uint8_t* cell(const octomap::OcTreeKey& k) {
    const std::size_t i = index(k);
    return i == kOutside ? nullptr : &dense[i];
  }
  // The state of a key: the mirror when it covers the key, else the octree.
  // Whether any voxel outside the mirror was ever updated. A pruned node
  // stands for a cube whose every voxel was updated, so while none outside
  // was, the octree has no node there and a key outside is unknown.
  bool updated_outside = false;

  VoxelState state(const octomap::OcTreeKey& k) const {
    const std::uint8_t* c = const_cast<Impl*>(this)->cell(k);
    if (c != nullptr) return static_cast<VoxelState>(*c & kStateBits);
    if (!updated_outside && !dense.empty()) return VoxelState::kUnknown;
    const octomap::OcTreeNode* n = tree.search(k);
    if (n == nullptr) return VoxelState::kUnknown;
    return tree.isNodeOccupied(n) ? VoxelState::kOccupied : VoxelState::kFree;
  }
  // A mirror byte: the VoxelState in the low bits, and whether the voxel's
  // log-odds sit at a clamping bound.
  static constexpr std::uint8_t kStateBits = 3, kAtMax = 4, kAtMin = 8;
  std::uint8_t mirror_byte(const octomap::OcTreeNode* n) const {
    const float l = n->getLogOdds();
    return static_cast<std::uint8_t>(static_cast<std::uint8_t>(tree.isNodeOccupied(n)
                                                                   ? VoxelState::kOccupied
                                                                   : VoxelState::kFree) |
                                     (l >= tree.getClampingThresMaxLog() ? kAtMax : 0) |
                                     (l <= tree.getClampingThresMinLog() ? kAtMin : 0));
  }
  void update(const octomap::OcTreeKey& k, bool occupied) {
    std::uint8_t* c = cell(k);
    // The update OctoMap's updateNode would abort (a raise at the upper
    // bound, a lowering at the lower one), without its search.
    const float u = occupied ? tree.getProbHitLog() : tree.getProbMissLog();
    if (c != nullptr && ((u >= 0 && (*c & kAtMax)) || (u <= 0 && (*c & kAtMin)))) return;
    const octomap::OcTreeNode* n = tree.updateNode(k, occupied, false);
    if (c != nullptr)
      *c = mirror_byte(n);
    else
      updated_outside = true;
  }

  // One scan's insertion scratch, reused so that no scan allocates. What
  // OctoMap's computeUpdate collects in hash sets is collected here in
  // first-seen order, each key marked once: in `marks` (a byte per dense
  // voxel, cleared after the scan) or, outside the dense box, in `outside`.
  enum Mark : std::uint8_t { kEndpoint = 1, kFreeKey = 2, kOccupiedKey = 4 };
  std::vector<std::uint8_t> marks;
  octomap::KeySet outside[3];
  octomap::Pointcloud ends;
  std::vector<octomap::OcTreeKey> endpoint_keys, free_keys, occupied_keys;

  // Marks `k` with `flag`; false when it already was (this scan).
  bool mark(const octomap::OcTreeKey& k, Mark flag) {
    const std::size_t i = index(k);
    if (i == kOutside) return outside[flag >> 1].insert(k).second;
    if (marks[i] & flag) return false;
    marks[i] |= flag;
    return true;
  }
  bool marked(const octomap::OcTreeKey& k, Mark flag) const {
    const std::size_t i = index(k);
    if (i == kOutside) return outside[flag >> 1].count(k) > 0;
    return (marks[i] & flag) != 0;
  }
  void unmark(const std::vector<octomap::OcTreeKey>& keys) {
    for (const auto& k : keys)
      if (const std::size_t i = index(k); i != kOutside) marks[i] = 0;
  }
  void collect(const octomap::point3d& origin, double max_range);
  void apply_and_clear();
};

namespace {

std::uint64_t pack(const octomap::OcTreeKey& k) {
  return (std::uint64_t{k[0]} << 32) | (std::uint64_t{k[1]} << 16) | std::uint64_t{k[2]};
}

octomap::point3d point(const Eigen::Vector3d& p) {
  return {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())};
}

// OctoMap's computeRayKeys (the 3D DDA of Amanatides & Woo) with the same
// arithmetic, so the same keys, handed to `visit` as they are walked instead
// of collected: the origin's voxel, then every voxel up to the end's (which
// is excluded), until `visit` returns false. False when an endpoint lies
// outside the tree (computeRayKeys' failure, without its warning).
template <class Visit>
bool walk_ray(const octomap::OcTree& tree, const octomap::point3d& origin,
              const octomap::point3d& end, Visit&& visit) {
  octomap::OcTreeKey key_origin, key_end;
  if (!tree.coordToKeyChecked(origin, key_origin) || !tree.coordToKeyChecked(end, key_end))
    return false;
  if (key_origin == key_end) return true;
  if (!visit(key_origin)) return true;
  octomap::point3d direction = end - origin;
  const float length = static_cast<float>(direction.norm());
  direction /= length;
  const double resolution = tree.getResolution();
  int step[3];
  double t_max[3], t_delta[3];  // ray length to the next voxel border, and per voxel [m]
  octomap::OcTreeKey key = key_origin;
  for (unsigned i = 0; i < 3; ++i) {
    step[i] = direction(i) > 0.0 ? 1 : (direction(i) < 0.0 ? -1 : 0);
    if (step[i] == 0) {
      t_max[i] = t_delta[i] = std::numeric_limits<double>::max();
      continue;
    }
    double border = tree.keyToCoord(key[i]);
    border += static_cast<float>(step[i] * resolution * 0.5);
    t_max[i] = (border - origin(i)) / direction(i);
    t_delta[i] = resolution / std::fabs(direction(i));
  }
  // The axis with the nearest border steps (ties as OctoMap breaks them);
  // scalars rather than the arrays keep the loop in registers.
  double t0 = t_max[0], t1 = t_max[1], t2 = t_max[2];
  const double d0 = t_delta[0], d1 = t_delta[1], d2 = t_delta[2];
  const auto k_step = [](octomap::key_type& k, int s) {
    k = static_cast<octomap::key_type>(k + s);
  };
  for (;;) {
    if (t0 < t1 && t0 < t2) {
      k_step(key[0], step[0]);
      t0 += d0;
    } else if (!(t0 < t1) && t1 < t2) {
      k_step(key[1], step[1]);
      t1 += d1;
    } else {
      k_step(key[2], step[2]);
      t2 += d2;
    }
    if (key == key_end) return true;
    // Past the end without reaching its voxel (rounding): stop, as OctoMap does.
    if (std::min(std::min(t0, t1), t2) > length) return true;
    if (!visit(key)) return true;
  }
}

}  // namespace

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
  if (config.dense_bounds && !config.dense_bounds->isEmpty()) {
    octomap::OcTreeKey a, b;
    const auto& box = *config.dense_bounds;
    if (tree.coordToKeyChecked(box.min().x(), box.min().y(), box.min().z(), a) &&
        tree.coordToKeyChecked(box.max().x(), box.max().y(), box.max().z(), b)) {
      impl_->lo = a;
      impl_->nx = int(b[0]) - int(a[0]) + 1;
      impl_->ny = int(b[1]) - int(a[1]) + 1;
      impl_->nz = int(b[2]) - int(a[2]) + 1;
      const std::size_t cells = static_cast<std::size_t>(impl_->nx) * impl_->ny * impl_->nz;
      if (cells > 400'000'000) throw std::invalid_argument("voxel map: dense bounds too large");
      impl_->dense.assign(cells, static_cast<std::uint8_t>(VoxelState::kUnknown));
      impl_->marks.assign(cells, 0);
    }
  }
  tree.setProbHit(config.prob_hit);
  tree.setProbMiss(config.prob_miss);
  tree.setClampingThresMin(config.clamping_min);
  tree.setClampingThresMax(config.clamping_max);
  tree.setOccupancyThres(config.occupancy_threshold);
}

VoxelMap::~VoxelMap() = default;
VoxelMap::VoxelMap(VoxelMap&&) noexcept = default;
VoxelMap& VoxelMap::operator=(VoxelMap&&) noexcept = default;

VoxelMap VoxelMap::copy() const {
  VoxelMap out;
  out.config_ = config_;
  out.impl_ = std::make_unique<Impl>(*impl_);  // OcTree's copy keeps its parameters
  return out;
}

// computeUpdate's sets, gathered without hashing: the free keys of every ray
// (origin to the endpoint, or to max_range along it) and the endpoints' keys.
// No BBX limit is set on the tree, so its BBX branch does not apply.
void VoxelMap::Impl::collect(const octomap::point3d& origin, double max_range) {
  for (const octomap::point3d& p : ends) {
    const bool in_range = max_range < 0.0 || (p - origin).norm() <= max_range;
    const octomap::point3d end =
        in_range ? p : origin + (p - origin).normalized() * static_cast<float>(max_range);
    walk_ray(tree, origin, end, [&](const octomap::OcTreeKey& k) {
      if (mark(k, kFreeKey)) free_keys.push_back(k);
      return true;
    });
    octomap::OcTreeKey key;
    if (in_range && tree.coordToKeyChecked(p, key) && mark(key, kOccupiedKey))
      occupied_keys.push_back(key);
  }
}

// insertPointCloud's updates: the free keys that are no endpoint, then the
// endpoints. Every key is updated once per scan and a node's pruning and
// inner occupancy are settled by the last update below it, so the tree does
// not depend on the order of the keys within each set (OctoMap's own order is
// its hash sets'; a test checks the bytes against insertPointCloud).
void VoxelMap::Impl::apply_and_clear() {
  for (const auto& k : free_keys)
    if (!marked(k, kOccupiedKey)) update(k, false);
  for (const auto& k : occupied_keys) update(k, true);
  unmark(endpoint_keys);
  unmark(free_keys);
  unmark(occupied_keys);
  for (auto& set : outside)
    if (!set.empty()) set.clear();
  endpoint_keys.clear();
  free_keys.clear();
  occupied_keys.clear();
}

void VoxelMap::insert(const Eigen::Vector3d& origin_W, std::span<const Eigen::Vector3f> points_W) {
  Impl& m = *impl_;
  const octomap::point3d origin(static_cast<float>(origin_W.x()), static_cast<float>(origin_W.y()),
                                static_cast<float>(origin_W.z()));
  // computeDiscreteUpdate: one ray per endpoint voxel, to its centre, in the
  // order the voxels are first hit.
  m.ends.clear();
  m.ends.reserve(points_W.size());
  for (const auto& p : points_W) {
    const octomap::point3d q(p.x(), p.y(), p.z());
    if (!config_.discretize) {
      m.ends.push_back(q);
      continue;
    }
    const octomap::OcTreeKey k = m.tree.coordToKey(q);
    if (m.mark(k, Impl::kEndpoint)) {
      m.endpoint_keys.push_back(k);
      m.ends.push_back(m.tree.keyToCoord(k));
    }
  }
  m.collect(origin, config_.max_range_m);
  m.apply_and_clear();
  ++m.scans;
}

void VoxelMap::mark_free(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  auto& tree = impl_->tree;
  const double r = config_.resolution_m;
  for (double x = std::floor(lo.x() / r) * r + 0.5 * r; x <= hi.x(); x += r)
    for (double y = std::floor(lo.y() / r) * r + 0.5 * r; y <= hi.y(); y += r)
      for (double z = std::floor(lo.z() / r) * r + 0.5 * r; z <= hi.z(); z += r) {
        if (x < lo.x() || y < lo.y() || z < lo.z()) continue;
        octomap::OcTreeKey key;
        if (!tree.coordToKeyChecked(x, y, z, key)) continue;
        const octomap::OcTreeNode* n =
            tree.updateNode(key, static_cast<float>(tree.getClampingThresMinLog() - 1.0), false);
        if (std::uint8_t* c = impl_->cell(key))
          *c = impl_->mirror_byte(n);
        else
          impl_->updated_outside = true;
      }
}

Eigen::AlignedBox3d VoxelMap::known_bounds() const {
  Eigen::AlignedBox3d box;
  const auto& tree = impl_->tree;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    const octomap::point3d c = it.getCoordinate();
    const Eigen::Vector3d half = Eigen::Vector3d::Constant(0.5 * it.getSize());
    const Eigen::Vector3d centre(c.x(), c.y(), c.z());
    box.extend(centre - half);
    box.extend(centre + half);
  }
  return box;
}

VoxelState VoxelMap::state(const Eigen::Vector3d& p_W) const {
  octomap::OcTreeKey key;
  if (!impl_->tree.coordToKeyChecked(p_W.x(), p_W.y(), p_W.z(), key)) return VoxelState::kUnknown;
  return impl_->state(key);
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

std::size_t VoxelMap::trace_unknown(const Eigen::Vector3d& origin, const Eigen::Vector3d& end,
                                    bool frontier_only, std::vector<std::uint64_t>& out) const {
  const auto& tree = impl_->tree;
  std::size_t visited = 0;
  const Impl& m = *impl_;
  const std::size_t row = static_cast<std::size_t>(m.nx);
  const std::size_t slice = row * static_cast<std::size_t>(m.ny);
  auto occupied_at = [&](std::size_t i) {
    return static_cast<VoxelState>(m.dense[i] & Impl::kStateBits) == VoxelState::kOccupied;
  };
  auto visit = [&](const octomap::OcTreeKey& k) {
    ++visited;
    const Impl::Offset o = m.offset(k);
    const std::size_t i = m.index(o);
    const VoxelState s =
        i != Impl::kOutside ? static_cast<VoxelState>(m.dense[i] & Impl::kStateBits) : m.state(k);
    if (s == VoxelState::kOccupied) return false;  // the view is blocked here
    if (s == VoxelState::kFree) return true;
    if (!frontier_only) {
      out.push_back(pack(k));
      return true;
    }
    // Inside the mirror, away from its faces: the six neighbours by offset.
    if (i != Impl::kOutside && m.interior(o)) {
      if (occupied_at(i - 1) || occupied_at(i + 1) || occupied_at(i - row) ||
          occupied_at(i + row) || occupied_at(i - slice) || occupied_at(i + slice))
        out.push_back(pack(k));
      return true;
    }
    for (int axis = 0; axis < 3; ++axis)
      for (int step : {-1, 1}) {
        octomap::OcTreeKey q = k;
        q[axis] = static_cast<octomap::key_type>(q[axis] + step);
        if (m.state(q) == VoxelState::kOccupied) {
          out.push_back(pack(k));
          return true;
        }
      }
    return true;
  };
  bool walked = false, blocked = false;
  const bool inside = walk_ray(tree, point(origin), point(end), [&](const octomap::OcTreeKey& k) {
    if (!walked) {  // the origin's voxel
      walked = true;
      return true;
    }
    blocked = !visit(k);
    return !blocked;
  });
  if (!inside) return 0;
  // The walk excludes the end voxel; visit it too (when the ray left the
  // origin's voxel and nothing blocked it).
  if (walked && !blocked) visit(tree.coordToKey(point(end)));
  return visited;
}

bool VoxelMap::segment_free(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const {
  const auto& tree = impl_->tree;
  auto free = [&](const octomap::OcTreeKey& k) { return impl_->state(k) == VoxelState::kFree; };
  octomap::OcTreeKey a, b;
  if (!tree.coordToKeyChecked(point(from), a) || !tree.coordToKeyChecked(point(to), b))
    return false;
  if (!free(a) || !free(b)) return false;
  bool all_free = true;
  walk_ray(tree, point(from), point(to), [&](const octomap::OcTreeKey& k) {
    all_free = free(k);
    return all_free;
  });
  return all_free;
}

Eigen::Vector3d VoxelMap::key_centre(std::uint64_t packed) const {
  const auto& tree = impl_->tree;
  const auto k0 = static_cast<octomap::key_type>(packed >> 32);
  const auto k1 = static_cast<octomap::key_type>((packed >> 16) & 0xFFFF);
  const auto k2 = static_cast<octomap::key_type>(packed & 0xFFFF);
  return {tree.keyToCoord(k0), tree.keyToCoord(k1), tree.keyToCoord(k2)};
}

std::size_t VoxelMap::memory_bytes() const { return impl_->tree.memoryUsage(); }
std::size_t VoxelMap::scans() const { return impl_->scans; }

std::string VoxelMap::binary() const {
  std::ostringstream out(std::ios::binary);
  // writeBinaryConst: the const overload writes the ML tree without pruning
  // the caller's copy. Debian's liboctomap reports its progress (" done.") on
  // stderr: keep it off the user's terminal.
  bool written = false;
  {
    const geometry::StderrCapture quiet;
    written = impl_->tree.writeBinaryConst(out);
  }
  if (!written) throw std::runtime_error("octomap writeBinary failed");
  return out.str();
}

void VoxelMap::write_binary(const std::string& path) const {
  geometry::write_file_atomically(path, binary());
}

}  // namespace fpx::explorer
