#include "fpx/explorer/sim/observed_area.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "fpx/geometry/grid_ray.hpp"
#include "fpx/geometry/polygon.hpp"

namespace fpx::explorer {

ObservedArea::ObservedArea(const floorplan::Plan& plan, double cell_m, int stride)
    : cell_(cell_m), stride_(stride) {
  if (!(cell_m > 0.0) || stride < 1)
    throw std::invalid_argument("observed area: bad cell or stride");
  const Eigen::AlignedBox2d box = geometry::bounding_box(plan.free);
  // One blocked cell of margin on every side, so the outer walls have cells.
  origin_ = box.min() - Eigen::Vector2d::Constant(cell_m);
  cols_ = static_cast<int>(std::ceil(box.sizes().x() / cell_m)) + 3;
  rows_ = static_cast<int>(std::ceil(box.sizes().y() / cell_m)) + 3;
  state_.assign(static_cast<std::size_t>(cols_) * rows_, kBlocked);
  // Scanline fill of the cell centres (even-odd over all rings: outer and
  // holes alike), O(rows x edges) instead of a point test per cell.
  const auto walls = geometry::boundary_segments(plan.free);
  std::vector<double> xs;
  for (int r = 0; r < rows_; ++r) {
    const double y = origin_.y() + cell_m * (r + 0.5);
    xs.clear();
    for (const auto& w : walls)
      if ((w.a.y() <= y) != (w.b.y() <= y))
        xs.push_back(w.a.x() + (y - w.a.y()) / (w.b.y() - w.a.y()) * (w.b.x() - w.a.x()));
    std::sort(xs.begin(), xs.end());
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
      const int c0 = std::max(0, static_cast<int>(std::ceil((xs[k] - origin_.x()) / cell_m - 0.5)));
      const int c1 = std::min(
          cols_ - 1, static_cast<int>(std::floor((xs[k + 1] - origin_.x()) / cell_m - 0.5)));
      for (int c = c0; c <= c1; ++c) {
        state_[static_cast<std::size_t>(r) * cols_ + c] = kFreeUnseen;
        ++free_cells_;
      }
    }
  }
  // Wall cells: blocked cells with a free 4-neighbour (the plan's boundary,
  // outer walls and obstacles alike, rasterized at the same cell size).
  for (int r = 0; r < rows_; ++r)
    for (int c = 0; c < cols_; ++c) {
      std::uint8_t& s = state_[static_cast<std::size_t>(r) * cols_ + c];
      if (s != kBlocked) continue;
      const auto free_at = [&](int rr, int cc) {
        return rr >= 0 && cc >= 0 && rr < rows_ && cc < cols_ &&
               (state_[static_cast<std::size_t>(rr) * cols_ + cc] == kFreeUnseen);
      };
      if (free_at(r - 1, c) || free_at(r + 1, c) || free_at(r, c - 1) || free_at(r, c + 1)) {
        s = kWallUnseen;
        ++wall_cells_;
      }
    }
}

void ObservedArea::add_scan(const geometry::SE3& T_W_C, const render::DepthImage& image,
                            const render::DepthCamera& camera) {
  const Eigen::Matrix3d R = T_W_C.rotation_matrix();
  const Eigen::Vector2d o = T_W_C.translation.head<2>();
  const double max_range = camera.config().max_range_m;
  for (int v = 0; v < image.height; v += stride_)
    for (int u = 0; u < image.width; u += stride_) {
      const Eigen::Vector3d d_C = camera.pixel_direction(u, v).cast<double>();
      const float z = image.at(u, v);
      if (z < 0.0f) continue;  // a dropout: the pixel says nothing
      // World point of the hit (z-depth along the optical axis), or the ray
      // cut at the range.
      const Eigen::Vector3d d_W = R * d_C;
      const Eigen::Vector3d end =
          T_W_C.translation + (z > 0.0f ? double(z) : max_range / d_C.norm()) * d_W;
      const Eigen::Vector2d e = end.head<2>();
      geometry::walk_grid_segment(o, e, origin_, cell_, [&](int c, int r) {
        if (c < 0 || r < 0 || c >= cols_ || r >= rows_) return false;
        std::uint8_t& s = state_[static_cast<std::size_t>(r) * cols_ + c];
        if (s == kFreeUnseen) {
          s = kFreeSeen;
          ++seen_cells_;
        }
        return true;
      });
      // A return above the floor marks the wall cell it lies in, or the one
      // just behind it along the ray (the hit sits on the cell boundary).
      if (z > 0.0f && end.z() > kFloorBand) {
        const Eigen::Vector2d dir = (e - o).normalized();
        for (const double ahead : {0.0, 0.5 * cell_}) {
          const Eigen::Vector2d p = e + ahead * dir;
          const int c = static_cast<int>(std::floor((p.x() - origin_.x()) / cell_));
          const int r = static_cast<int>(std::floor((p.y() - origin_.y()) / cell_));
          if (c < 0 || r < 0 || c >= cols_ || r >= rows_) break;
          std::uint8_t& s = state_[static_cast<std::size_t>(r) * cols_ + c];
          if (s == kWallUnseen) {
            s = kWallSeen;
            ++seen_wall_cells_;
            break;
          }
          if (s == kWallSeen) break;
        }
      }
    }
}

double ObservedArea::wall_fraction() const {
  return wall_cells_ ? static_cast<double>(seen_wall_cells_) / static_cast<double>(wall_cells_)
                     : 0.0;
}

double ObservedArea::fraction() const {
  return free_cells_ ? static_cast<double>(seen_cells_) / static_cast<double>(free_cells_) : 0.0;
}

}  // namespace fpx::explorer
