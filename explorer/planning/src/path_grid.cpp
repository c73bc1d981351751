#include "fpx/explorer/planning/path_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <utility>

namespace fpx::explorer {

namespace {

enum Cell : std::uint8_t { kBlocked = 0, kFree = 1, kUnknown = 2 };
constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr int kSteps[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}};

long voxel_index(double v, double h) { return static_cast<long>(std::floor(v / h)); }

}  // namespace

PathGrid::PathGrid(const VoxelMap& map, const ObstacleMemory* obstacles,
                   const Eigen::AlignedBox2d& bounds, double z_m, const PathGridConfig& config)
    : h_(map.config().resolution_m), z_(z_m), config_(config) {
  ix0_ = voxel_index(bounds.min().x(), h_);
  iy0_ = voxel_index(bounds.min().y(), h_);
  nx_ = static_cast<int>(voxel_index(bounds.max().x(), h_) - ix0_ + 1);
  ny_ = static_cast<int>(voxel_index(bounds.max().y(), h_) - iy0_ + 1);
  mark_passable(map, obstacles);
}

Eigen::Vector2d PathGrid::centre(std::int32_t k) const {
  return {(static_cast<double>(ix0_ + k % nx_) + 0.5) * h_,
          (static_cast<double>(iy0_ + k / nx_) + 0.5) * h_};
}

std::optional<std::int32_t> PathGrid::index(const Eigen::Vector2d& p) const {
  const long i = voxel_index(p.x(), h_) - ix0_, j = voxel_index(p.y(), h_) - iy0_;
  if (i < 0 || j < 0 || i >= nx_ || j >= ny_) return std::nullopt;
  return static_cast<std::int32_t>(j * nx_ + i);
}

void PathGrid::mark_passable(const VoxelMap& map, const ObstacleMemory* obstacles) {
  const std::size_t n = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  std::vector<std::uint8_t> cell(n, kBlocked);
  const Eigen::Vector3d up(0.0, 0.0, config_.vertical_clearance_m);
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector2d c2 = centre(static_cast<std::int32_t>(k));
    const Eigen::Vector3d c(c2.x(), c2.y(), z_);
    const VoxelState s = map.state(c);
    if (s == VoxelState::kUnknown)
      cell[k] = kUnknown;
    else if (s == VoxelState::kFree && map.state(c + up) == VoxelState::kFree &&
             map.state(c - up) == VoxelState::kFree)
      cell[k] = kFree;
  }
  if (obstacles)
    for (const Eigen::Vector3d& p :
         obstacles->points_in_band(z_ - config_.clearance_m, z_ + config_.clearance_m))
      if (const auto k = index(p.head<2>())) cell[static_cast<std::size_t>(*k)] = kBlocked;
  // A free cell is passable unless a non-free cell lies within the clearance:
  // every non-free cell on the border of the free space spreads a disc.
  const int r = static_cast<int>(std::ceil(config_.clearance_m / h_));
  std::vector<std::pair<int, int>> disc;
  for (int dj = -r; dj <= r; ++dj)
    for (int di = -r; di <= r; ++di)
      if ((di * di + dj * dj) * h_ * h_ <= config_.clearance_m * config_.clearance_m)
        disc.emplace_back(di, dj);
  passable_.assign(n, 0);
  for (std::size_t k = 0; k < n; ++k) passable_[k] = cell[k] == kFree;
  const auto inside = [&](int i, int j) { return i >= 0 && j >= 0 && i < nx_ && j < ny_; };
  for (int j = 0; j < ny_; ++j)
    for (int i = 0; i < nx_; ++i) {
      if (cell[static_cast<std::size_t>(j * nx_ + i)] == kFree) continue;
      bool border = false;
      for (int s = 0; s < 4; ++s) {
        const int a = i + kSteps[s][0], b = j + kSteps[s][1];
        if (inside(a, b) && cell[static_cast<std::size_t>(b * nx_ + a)] == kFree) border = true;
      }
      if (!border) continue;
      for (const auto& [di, dj] : disc)
        if (inside(i + di, j + dj))
          passable_[static_cast<std::size_t>((j + dj) * nx_ + i + di)] = 0;
    }
}

bool PathGrid::passable(const Eigen::Vector2d& p) const {
  const auto k = index(p);
  return k && passable_[static_cast<std::size_t>(*k)] != 0;
}

bool PathGrid::line_of_sight(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  const int steps = static_cast<int>(std::ceil((b - a).norm() / (0.5 * h_))) + 1;
  for (int s = 0; s <= steps; ++s)
    if (!passable(a + (b - a) * (static_cast<double>(s) / steps))) return false;
  return true;
}

std::optional<Eigen::Vector2d> PathGrid::nearest_passable(const Eigen::Vector2d& p,
                                                          double radius_m) const {
  const int r = static_cast<int>(std::ceil(radius_m / h_));
  std::optional<Eigen::Vector2d> best;
  double best_d2 = radius_m * radius_m;
  for (int dj = -r; dj <= r; ++dj)
    for (int di = -r; di <= r; ++di) {
      const Eigen::Vector2d q = p + h_ * Eigen::Vector2d(di, dj);
      const auto k = index(q);
      if (!k || passable_[static_cast<std::size_t>(*k)] == 0) continue;
      const Eigen::Vector2d c = centre(*k);
      if ((c - p).squaredNorm() <= best_d2) {
        best_d2 = (c - p).squaredNorm();
        best = c;
      }
    }
  return best;
}

DistanceField PathGrid::distances_from(const Eigen::Vector2d& p) const {
  const std::size_t n = passable_.size();
  DistanceField field{std::vector<float>(n, kInf), std::vector<std::int32_t>(n, -1)};
  const auto source = index(p);
  if (!source || passable_[static_cast<std::size_t>(*source)] == 0) return field;
  using Entry = std::pair<float, std::int32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  field.distance_m[static_cast<std::size_t>(*source)] = 0.0f;
  field.parent[static_cast<std::size_t>(*source)] = *source;
  open.push({0.0f, *source});
  const float diagonal = static_cast<float>(std::sqrt(2.0) * h_), straight = static_cast<float>(h_);
  while (!open.empty()) {
    const auto [d, k] = open.top();
    open.pop();
    if (d > field.distance_m[static_cast<std::size_t>(k)]) continue;
    const int i = k % nx_, j = k / nx_;
    for (int s = 0; s < 8; ++s) {
      const int a = i + kSteps[s][0], b = j + kSteps[s][1];
      if (a < 0 || b < 0 || a >= nx_ || b >= ny_) continue;
      const auto m = static_cast<std::size_t>(b * nx_ + a);
      if (passable_[m] == 0) continue;
      const float nd = d + (s < 4 ? straight : diagonal);
      if (nd >= field.distance_m[m]) continue;
      field.distance_m[m] = nd;
      field.parent[m] = k;
      open.push({nd, static_cast<std::int32_t>(m)});
    }
  }
  return field;
}

double PathGrid::distance(const DistanceField& field, const Eigen::Vector2d& p) const {
  const auto k = index(p);
  if (!k) return std::numeric_limits<double>::infinity();
  return field.distance_m[static_cast<std::size_t>(*k)];
}

std::vector<Eigen::Vector2d> PathGrid::path(const DistanceField& field,
                                            const Eigen::Vector2d& p) const {
  std::vector<Eigen::Vector2d> out;
  const auto target = index(p);
  if (!target || field.parent[static_cast<std::size_t>(*target)] < 0) return out;
  for (std::int32_t k = *target;; k = field.parent[static_cast<std::size_t>(k)]) {
    out.push_back(centre(k));
    if (field.parent[static_cast<std::size_t>(k)] == k) break;
  }
  std::reverse(out.begin(), out.end());
  return out;
}

double PathGrid::path_length(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  if (line_of_sight(a, b)) return (b - a).norm();
  const auto source = index(a), target = index(b);
  constexpr double kNone = std::numeric_limits<double>::infinity();
  if (!source || !target || passable_[static_cast<std::size_t>(*source)] == 0 ||
      passable_[static_cast<std::size_t>(*target)] == 0)
    return kNone;
  // A* with the octile distance as the heuristic.
  const int ti = *target % nx_, tj = *target / nx_;
  const auto heuristic = [&](std::int32_t k) {
    const double dx = std::abs(k % nx_ - ti), dy = std::abs(k / nx_ - tj);
    return h_ * (std::max(dx, dy) + (std::sqrt(2.0) - 1.0) * std::min(dx, dy));
  };
  std::vector<double> g(passable_.size(), kNone);
  using Entry = std::pair<double, std::int32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  g[static_cast<std::size_t>(*source)] = 0.0;
  open.push({heuristic(*source), *source});
  while (!open.empty()) {
    const auto [f, k] = open.top();
    open.pop();
    if (k == *target) return g[static_cast<std::size_t>(k)];
    if (f > g[static_cast<std::size_t>(k)] + heuristic(k) + 1e-9) continue;
    const int i = k % nx_, j = k / nx_;
    for (int s = 0; s < 8; ++s) {
      const int u = i + kSteps[s][0], v = j + kSteps[s][1];
      if (u < 0 || v < 0 || u >= nx_ || v >= ny_) continue;
      const auto m = static_cast<std::int32_t>(v * nx_ + u);
      if (passable_[static_cast<std::size_t>(m)] == 0) continue;
      const double ng = g[static_cast<std::size_t>(k)] + (s < 4 ? h_ : std::sqrt(2.0) * h_);
      if (ng >= g[static_cast<std::size_t>(m)]) continue;
      g[static_cast<std::size_t>(m)] = ng;
      open.push({ng + heuristic(m), m});
    }
  }
  return kNone;
}

}  // namespace fpx::explorer
