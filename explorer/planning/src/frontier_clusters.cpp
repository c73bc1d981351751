#include "fpx/explorer/planning/frontier_clusters.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <deque>
#include <numbers>
#include <unordered_set>

namespace fpx::explorer {

namespace {

long voxel_index(double v, double h) { return static_cast<long>(std::floor(v / h)); }
double voxel_centre(long k, double h) { return (static_cast<double>(k) + 0.5) * h; }

std::uint64_t key(long ix, long iy) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(ix)) << 32) |
         static_cast<std::uint32_t>(iy);
}

Eigen::Vector2d cell_centre(const Eigen::Vector2i& c, double h) {
  return {voxel_centre(c.x(), h), voxel_centre(c.y(), h)};
}

// The definition of frontier_cells.hpp: free, an unknown horizontal face neighbour.
bool is_frontier(const VoxelMap& map, long ix, long iy, long iz) {
  const double h = map.config().resolution_m;
  const Eigen::Vector3d p(voxel_centre(ix, h), voxel_centre(iy, h), voxel_centre(iz, h));
  if (map.state(p) != VoxelState::kFree) return false;
  for (const Eigen::Vector3d& step : {Eigen::Vector3d(h, 0, 0), Eigen::Vector3d(-h, 0, 0),
                                      Eigen::Vector3d(0, h, 0), Eigen::Vector3d(0, -h, 0)})
    if (map.state(p + step) == VoxelState::kUnknown) return true;
  return false;
}

// Known free at p, vertical_clearance above and below, and on a disc of the
// clearance plus the path margin.
bool viewpoint_free(const VoxelMap& map, const Eigen::Vector3d& p, const FuelConfig& config) {
  const double h = map.config().resolution_m;
  const Eigen::Vector3d up(0.0, 0.0, config.vertical_clearance_m);
  if (map.state(p + up) != VoxelState::kFree || map.state(p - up) != VoxelState::kFree)
    return false;
  const double clearance = config.clearance_m + config.path_margin_m;  // as the path grid's
  const int r = static_cast<int>(std::ceil(clearance / h));
  for (int dj = -r; dj <= r; ++dj)
    for (int di = -r; di <= r; ++di) {
      const Eigen::Vector3d d(di * h, dj * h, 0.0);
      if (d.squaredNorm() > clearance * clearance) continue;
      if (map.state(p + d) != VoxelState::kFree) return false;
    }
  return true;
}

// No occupied voxel on the slice between a viewpoint and a cell (the cell's own voxel excepted).
bool sees(const VoxelMap& map, const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  const double h = map.config().resolution_m;
  const double length = (to - from).norm();
  const int steps = static_cast<int>(std::ceil(length / (0.5 * h)));
  for (int s = 1; s < steps; ++s) {
    const Eigen::Vector3d q = from + (to - from) * (static_cast<double>(s) / steps);
    if ((to - q).norm() < 0.5 * h) break;
    if (map.state(q) == VoxelState::kOccupied) return false;
  }
  return true;
}

}  // namespace

void summarize(FrontierCluster& cluster, double h) {
  cluster.mean.setZero();
  cluster.box.setEmpty();
  for (const Eigen::Vector2i& c : cluster.cells) {
    const Eigen::Vector2d p = cell_centre(c, h);
    cluster.mean += p;
    cluster.box.extend(p);
  }
  if (!cluster.cells.empty()) cluster.mean /= static_cast<double>(cluster.cells.size());
}

const FrontierCluster* FrontierClusters::find(std::uint64_t id) const {
  for (const FrontierCluster& c : clusters_)
    if (c.id == id) return &c;
  return nullptr;
}

void FrontierClusters::remove(std::uint64_t id) {
  std::erase_if(clusters_, [id](const FrontierCluster& c) { return c.id == id; });
}

bool FrontierClusters::remove_viewpoint(std::uint64_t id, std::size_t viewpoint) {
  for (FrontierCluster& c : clusters_) {
    if (c.id != id) continue;
    if (viewpoint < c.viewpoints.size())
      c.viewpoints.erase(c.viewpoints.begin() + static_cast<std::ptrdiff_t>(viewpoint));
    if (!c.viewpoints.empty()) return true;
    remove(id);
    return false;
  }
  return false;
}

bool FrontierClusters::near_visited(const Eigen::Vector2d& p) const {
  const double r2 = config_.visited_radius_m * config_.visited_radius_m;
  return std::any_of(visited_.begin(), visited_.end(),
                     [&](const Eigen::Vector2d& v) { return (v - p).squaredNorm() < r2; });
}

FrontierUpdateStats FrontierClusters::update(const VoxelMap& map,
                                             const Eigen::AlignedBox2d& changed, double z_m) {
  FrontierUpdateStats stats;
  const double h = map.config().resolution_m;
  const long iz = voxel_index(z_m, h);
  const double z = voxel_centre(iz, h);
  Eigen::AlignedBox2d region = changed;
  std::vector<FrontierCluster> kept;
  for (FrontierCluster& c : clusters_) {
    const Eigen::AlignedBox2d reach(c.box.min().array() - h, c.box.max().array() + h);
    const bool changed_cell =
        reach.intersects(changed) &&
        std::any_of(c.cells.begin(), c.cells.end(), [&](const Eigen::Vector2i& cell) {
          return !is_frontier(map, cell.x(), cell.y(), iz);
        });
    if (changed_cell) {
      ++stats.removed;
      region.extend(c.box);
    } else {
      kept.push_back(std::move(c));
    }
  }
  clusters_ = std::move(kept);
  for (FrontierCluster& grown : grow(map, region, iz)) {
    if (static_cast<int>(grown.cells.size()) < config_.min_cluster_cells) continue;
    for (FrontierCluster& part : split(std::move(grown), h)) {
      part.viewpoints =
          near_visited(part.mean) ? std::vector<FuelViewpoint>{} : viewpoints(map, part, z);
      if (part.viewpoints.empty()) {
        ++stats.dropped;
        continue;
      }
      part.id = next_id_++;
      clusters_.push_back(std::move(part));
      ++stats.added;
    }
  }
  return stats;
}

std::vector<FrontierCluster> FrontierClusters::grow(const VoxelMap& map,
                                                    const Eigen::AlignedBox2d& region,
                                                    long iz) const {
  const double h = map.config().resolution_m;
  std::unordered_set<std::uint64_t> taken;  // cells of kept clusters and of grown ones
  for (const FrontierCluster& c : clusters_)
    for (const Eigen::Vector2i& cell : c.cells) taken.insert(key(cell.x(), cell.y()));
  std::vector<FrontierCluster> out;
  if (region.isEmpty()) return out;
  const long x0 = voxel_index(region.min().x(), h), x1 = voxel_index(region.max().x(), h);
  const long y0 = voxel_index(region.min().y(), h), y1 = voxel_index(region.max().y(), h);
  for (long iy = y0; iy <= y1; ++iy)
    for (long ix = x0; ix <= x1; ++ix) {
      if (taken.count(key(ix, iy)) != 0 || !is_frontier(map, ix, iy, iz)) continue;
      // Region growing over 8-connected frontier cells, beyond the region too.
      FrontierCluster cluster;
      std::deque<Eigen::Vector2i> open{Eigen::Vector2i(static_cast<int>(ix), static_cast<int>(iy))};
      taken.insert(key(ix, iy));
      while (!open.empty()) {
        const Eigen::Vector2i c = open.front();
        open.pop_front();
        cluster.cells.push_back(c);
        for (int dj = -1; dj <= 1; ++dj)
          for (int di = -1; di <= 1; ++di) {
            const long a = c.x() + di, b = c.y() + dj;
            if ((di == 0 && dj == 0) || taken.count(key(a, b)) != 0 || !is_frontier(map, a, b, iz))
              continue;
            taken.insert(key(a, b));
            open.emplace_back(static_cast<int>(a), static_cast<int>(b));
          }
      }
      summarize(cluster, h);
      out.push_back(std::move(cluster));
    }
  // The structure stays in the grid's cell order: sort each cluster's cells.
  for (FrontierCluster& c : out)
    std::sort(c.cells.begin(), c.cells.end(),
              [](const Eigen::Vector2i& a, const Eigen::Vector2i& b) {
                return a.y() != b.y() ? a.y() < b.y() : a.x() < b.x();
              });
  return out;
}

std::vector<FrontierCluster> FrontierClusters::split(FrontierCluster cluster, double h) const {
  const double extent2 = config_.cluster_max_extent_m * config_.cluster_max_extent_m;
  const bool too_large =
      std::any_of(cluster.cells.begin(), cluster.cells.end(), [&](const Eigen::Vector2i& c) {
        return (cell_centre(c, h) - cluster.mean).squaredNorm() > extent2;
      });
  if (!too_large || cluster.cells.size() < 2) return {std::move(cluster)};
  // The main axis: the eigenvector of the largest eigenvalue of the covariance.
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
  for (const Eigen::Vector2i& c : cluster.cells) {
    const Eigen::Vector2d d = cell_centre(c, h) - cluster.mean;
    covariance += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(covariance);
  const Eigen::Vector2d axis = solver.eigenvectors().col(1);
  FrontierCluster halves[2];
  for (const Eigen::Vector2i& c : cluster.cells)
    halves[(cell_centre(c, h) - cluster.mean).dot(axis) >= 0.0 ? 1 : 0].cells.push_back(c);
  if (halves[0].cells.empty() || halves[1].cells.empty()) return {std::move(cluster)};
  std::vector<FrontierCluster> out;
  for (FrontierCluster& half : halves) {
    summarize(half, h);
    for (FrontierCluster& part : split(std::move(half), h)) out.push_back(std::move(part));
  }
  return out;
}

std::vector<FuelViewpoint> FrontierClusters::viewpoints(const VoxelMap& map,
                                                        const FrontierCluster& c, double z) const {
  const double h = map.config().resolution_m;
  // The cells a viewpoint is scored on: every stride-th, at most max_evaluated_cells.
  const std::size_t stride =
      (c.cells.size() + static_cast<std::size_t>(config_.max_evaluated_cells) - 1) /
      static_cast<std::size_t>(config_.max_evaluated_cells);
  std::vector<Eigen::Vector3d> evaluated;
  for (std::size_t k = 0; k < c.cells.size(); k += stride) {
    const Eigen::Vector2d p = cell_centre(c.cells[k], h);
    evaluated.emplace_back(p.x(), p.y(), z);
  }
  const Eigen::Vector2d mean = (c.mean / h).array().floor() * h + 0.5 * h;  // a voxel centre
  std::vector<FuelViewpoint> out;
  const double range2 = config_.sensor_range_m * config_.sensor_range_m;
  for (double r = config_.viewpoint_radius_min_m; r <= config_.viewpoint_radius_max_m + 1e-9;
       r += config_.viewpoint_radius_step_m)
    for (double a = 0.0; a < 2.0 * std::numbers::pi - 1e-9; a += config_.viewpoint_angle_step_rad) {
      const Eigen::Vector3d p(c.mean.x() + r * std::cos(a), c.mean.y() + r * std::sin(a), z);
      if (!viewpoint_free(map, p, config_)) continue;
      const double yaw = std::atan2(mean.y() - p.y(), mean.x() - p.x());
      int visible = 0;
      for (const Eigen::Vector3d& q : evaluated) {
        const Eigen::Vector3d d = q - p;
        if (d.squaredNorm() > range2) continue;
        if (std::abs(std::remainder(std::atan2(d.y(), d.x()) - yaw, 2.0 * std::numbers::pi)) >
            config_.camera_half_fov_rad)
          continue;
        visible += sees(map, p, q) ? 1 : 0;
      }
      if (visible >= config_.min_visible_cells) out.push_back({{p, yaw}, visible});
    }
  std::stable_sort(out.begin(), out.end(), [](const FuelViewpoint& a, const FuelViewpoint& b) {
    return a.visible_cells > b.visible_cells;
  });
  if (out.size() > static_cast<std::size_t>(config_.viewpoints_per_cluster))
    out.resize(static_cast<std::size_t>(config_.viewpoints_per_cluster));
  return out;
}

}  // namespace fpx::explorer
