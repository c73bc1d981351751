#include "fpx/explorer/mapping/obstacle_memory.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fpx::explorer {

namespace {

constexpr std::int64_t kBias = 1 << 20;  // cell indices in [-2^20, 2^20) per axis

std::int64_t pack(std::int64_t x, std::int64_t y, std::int64_t z) {
  return ((x + kBias) << 42) | ((y + kBias) << 21) | (z + kBias);
}

// Whether p blocks the segment a + s (b - a), s in [0, 1]: it comes closer
// than r somewhere, and not only at the start (a segment that leads away from
// a point the agent is already near is the way out, not a collision).
bool blocks(const Eigen::Vector3f& p, const Eigen::Vector3f& a, const Eigen::Vector3f& d, float d2,
            float r2) {
  const float along = (p - a).dot(d);
  if (along <= 0.0f && d2 > 0.0f) return false;
  const float s = d2 > 0.0f ? std::clamp(along / d2, 0.0f, 1.0f) : 0.0f;
  return (a + s * d - p).squaredNorm() < r2;
}

}  // namespace

ObstacleMemory::ObstacleMemory(const ObstacleMemoryConfig& config) : config_(config) {
  if (!(config.horizon_s > 0.0) || !(config.cell_m > 0.0) || !(config.spacing_m >= 0.0) ||
      config.stride < 1)
    throw std::invalid_argument("obstacle memory: horizon, cell and stride must be > 0");
}

std::int64_t ObstacleMemory::key(const Eigen::Vector3f& p) const {
  const double inv = 1.0 / config_.cell_m;
  return pack(static_cast<std::int64_t>(std::floor(p.x() * inv)),
              static_cast<std::int64_t>(std::floor(p.y() * inv)),
              static_cast<std::int64_t>(std::floor(p.z() * inv)));
}

void ObstacleMemory::add_scan(double time_s, const geometry::SE3& T_O_C,
                              const render::DepthImage& image, const render::DepthCamera& camera) {
  now_s_ = std::max(now_s_, time_s);
  const Eigen::Matrix3f R = T_O_C.rotation_matrix().cast<float>();
  const Eigen::Vector3f t = T_O_C.translation.cast<float>();
  const float spacing2 = static_cast<float>(config_.spacing_m * config_.spacing_m);
  const auto stamp = static_cast<float>(time_s);
  // Neighbouring pixels mostly land in the same cell: look it up once
  // (references into the map stay valid when it grows).
  std::int64_t last_key = 0;
  std::vector<Point>* last_cell = nullptr;
  for (int v = 0; v < image.height; v += config_.stride)
    for (int u = 0; u < image.width; u += config_.stride) {
      const float z = image.at(u, v);
      if (!(z > 0.0f)) continue;
      const Eigen::Vector3f p = R * (z * camera.pixel_direction(u, v)) + t;
      const std::int64_t k = key(p);
      if (last_cell == nullptr || k != last_key) {
        last_key = k;
        last_cell = &cells_[k];
      }
      std::vector<Point>& cell = *last_cell;
      auto near = std::find_if(cell.begin(), cell.end(), [&](const Point& q) {
        return (q.p_O - p).squaredNorm() <= spacing2;
      });
      if (near != cell.end())
        *near = {p, stamp};
      else
        cell.push_back({p, stamp});
    }
  if (now_s_ - last_forget_s_ >= 0.25 * config_.horizon_s) forget_old();
}

void ObstacleMemory::forget_old() {
  last_forget_s_ = now_s_;
  const double oldest = now_s_ - config_.horizon_s;
  for (auto it = cells_.begin(); it != cells_.end();) {
    std::erase_if(it->second, [&](const Point& q) { return q.time_s < oldest; });
    it = it->second.empty() ? cells_.erase(it) : std::next(it);
  }
}

void ObstacleMemory::set_correction(const geometry::SE3& T_W_O) { T_O_W_ = T_W_O.inverse(); }

bool ObstacleMemory::clear(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W,
                           double clearance_m) const {
  const Eigen::Vector3f a = (T_O_W_ * a_W).cast<float>();
  const Eigen::Vector3f b = (T_O_W_ * b_W).cast<float>();
  const Eigen::Vector3f d = b - a;
  const float d2 = d.squaredNorm();
  const auto r = static_cast<float>(clearance_m);
  const float r2 = r * r;
  const auto oldest = static_cast<float>(now_s_ - config_.horizon_s);
  const double inv = 1.0 / config_.cell_m;
  const Eigen::Vector3f lo = a.cwiseMin(b).array() - r, hi = a.cwiseMax(b).array() + r;
  const auto i0 = static_cast<std::int64_t>(std::floor(lo.x() * inv));
  const auto i1 = static_cast<std::int64_t>(std::floor(hi.x() * inv));
  const auto j0 = static_cast<std::int64_t>(std::floor(lo.y() * inv));
  const auto j1 = static_cast<std::int64_t>(std::floor(hi.y() * inv));
  const auto k0 = static_cast<std::int64_t>(std::floor(lo.z() * inv));
  const auto k1 = static_cast<std::int64_t>(std::floor(hi.z() * inv));
  for (std::int64_t i = i0; i <= i1; ++i)
    for (std::int64_t j = j0; j <= j1; ++j)
      for (std::int64_t k = k0; k <= k1; ++k) {
        const auto it = cells_.find(pack(i, j, k));
        if (it == cells_.end()) continue;
        for (const Point& q : it->second)
          if (q.time_s >= oldest && blocks(q.p_O, a, d, d2, r2)) return false;
      }
  return true;
}

std::size_t ObstacleMemory::points() const {
  const auto oldest = static_cast<float>(now_s_ - config_.horizon_s);
  std::size_t n = 0;
  for (const auto& [k, cell] : cells_)
    n += static_cast<std::size_t>(std::count_if(
        cell.begin(), cell.end(), [&](const Point& q) { return q.time_s >= oldest; }));
  return n;
}

std::vector<Eigen::Vector3d> ObstacleMemory::points_in_band(double z_min, double z_max) const {
  const auto oldest = static_cast<float>(now_s_ - config_.horizon_s);
  const geometry::SE3 T_W_O = T_O_W_.inverse();
  std::vector<Eigen::Vector3d> out;
  for (const auto& [k, cell] : cells_)
    for (const Point& q : cell) {
      if (q.time_s < oldest) continue;
      const Eigen::Vector3d p_W = T_W_O * q.p_O.cast<double>();
      if (p_W.z() >= z_min && p_W.z() <= z_max) out.push_back(p_W);
    }
  return out;
}

std::optional<double> floor_height(const ObstacleMemory& memory, const Eigen::Vector3d& p_W,
                                   const FloorQuery& query) {
  if (!(query.radius_m > 0.0) || !(query.min_depth_m >= 0.0) ||
      !(query.max_depth_m > query.min_depth_m) || !(query.quantile >= 0.0 && query.quantile <= 1.0))
    throw std::invalid_argument(
        "floor query: radius_m > 0, 0 <= min_depth_m < max_depth_m, "
        "quantile in [0, 1]");
  std::vector<double> heights;
  for (const Eigen::Vector3d& q :
       memory.points_in_band(p_W.z() - query.max_depth_m, p_W.z() - query.min_depth_m))
    if ((q - p_W).head<2>().norm() <= query.radius_m) heights.push_back(q.z());
  if (heights.empty() || heights.size() < query.min_points) return std::nullopt;
  const auto k = static_cast<std::size_t>(query.quantile * static_cast<double>(heights.size() - 1));
  std::nth_element(heights.begin(), heights.begin() + static_cast<std::ptrdiff_t>(k),
                   heights.end());
  return heights[k];
}

}  // namespace fpx::explorer
