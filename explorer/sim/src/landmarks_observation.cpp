#include "fpx/explorer/sim/landmarks_observation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "fpx/geometry/portable_random.hpp"

namespace fpx::explorer {

geometry::SE3 default_camera_in_body() {
  Eigen::Matrix3d r;
  // Columns: camera x, y, z axes expressed in the body frame.
  r << 0.0, 0.0, 1.0,  //
      -1.0, 0.0, 0.0,  //
      0.0, -1.0, 0.0;
  return geometry::SE3(r, Eigen::Vector3d::Zero());
}

LandmarkObserver::LandmarkObserver(const ObservationConfig& config, const LandmarkGrid& grid,
                                   const LineOfSight& los)
    : config_(config), grid_(&grid), los_(&los) {
  const CameraConfig& c = config.camera;
  if (!(c.horizontal_fov > 0.0 && c.horizontal_fov < std::numbers::pi) ||
      !(c.vertical_fov > 0.0 && c.vertical_fov < std::numbers::pi))
    throw std::invalid_argument("CameraConfig: fields of view must be in (0, pi)");
  if (!(c.max_range > c.min_range) || c.min_range < 0.0)
    throw std::invalid_argument("CameraConfig: need 0 <= min_range < max_range");
  tan_half_h_ = std::tan(0.5 * c.horizontal_fov);
  tan_half_v_ = std::tan(0.5 * c.vertical_fov);
  cos_max_grazing_ = std::cos(config.max_grazing_angle);
}

void LandmarkObserver::observe(const geometry::SE3& T_W_B, std::mt19937_64& rng,
                               std::vector<ObservedLandmark>& out) {
  out.clear();
  const CameraConfig& cam = config_.camera;
  const geometry::SE3 T_W_C = T_W_B * cam.T_B_C;
  const Eigen::Matrix3d R_C_W = T_W_C.rotation_matrix().transpose();
  const Eigen::Vector3d c_W = T_W_C.translation;
  const geometry::SE3 T_B_W = T_W_B.inverse();

  // Conservative box: the pyramid apex plus its far-plane corners at depth
  // max_range contain every point of the frustum within range.
  Eigen::Vector3d lo = c_W, hi = c_W;
  const double r = cam.max_range;
  for (int sx = -1; sx <= 1; sx += 2)
    for (int sy = -1; sy <= 1; sy += 2) {
      const Eigen::Vector3d corner =
          T_W_C * Eigen::Vector3d(sx * r * tan_half_h_, sy * r * tan_half_v_, r);
      lo = lo.cwiseMin(corner);
      hi = hi.cwiseMax(corner);
    }
  cells_.clear();
  grid_->query_box(lo, hi, cells_);

  const std::vector<Landmark>& landmarks = grid_->landmarks();
  candidates_.clear();
  const double r2max = cam.max_range * cam.max_range, r2min = cam.min_range * cam.min_range;
  for (const std::uint32_t i : cells_) {
    const Landmark& lm = landmarks[i];
    const Eigen::Vector3d d_W = lm.position - c_W;
    const double d2 = d_W.squaredNorm();
    if (d2 > r2max || d2 < r2min || d2 > lm.max_range * lm.max_range) continue;
    const Eigen::Vector3d p_C = R_C_W * d_W;
    if (p_C.z() <= 0.0 || std::abs(p_C.x()) > tan_half_h_ * p_C.z() ||
        std::abs(p_C.y()) > tan_half_v_ * p_C.z())
      continue;
    const double dist = std::sqrt(d2);
    // Grazing angle alpha between the normal and the direction to the camera.
    const double cos_alpha = -lm.normal.dot(d_W) / dist;
    if (cos_alpha < cos_max_grazing_) continue;
    const double alpha = std::acos(std::min(1.0, cos_alpha));
    const double p =
        config_.detection_probability_max *
        (1.0 - config_.detection_distance_falloff * dist / std::min(cam.max_range, lm.max_range)) *
        (1.0 - config_.detection_angle_falloff * alpha / config_.max_grazing_angle);
    if (!(geometry::uniform01(rng) < p)) continue;
    std::uint32_t word = lm.word;
    if (config_.view_bin_rad > 0.0 && word != 0) {
      const double angle = viewing_angle(lm, c_W) + 0.5 * std::numbers::pi;
      word = observed_word(word, static_cast<int>(std::floor(angle / config_.view_bin_rad)));
    }
    candidates_.push_back({lm.id, T_B_W * lm.position, dist, word});
  }
  // Cells are visited in a fixed order; sort by id so the order does not
  // depend on the grid layout either.
  std::sort(candidates_.begin(), candidates_.end(),
            [](const ObservedLandmark& a, const ObservedLandmark& b) { return a.id < b.id; });
  if (candidates_.size() > config_.max_observations) {
    // Partial Fisher-Yates: a uniform random subset of max_observations.
    for (std::size_t k = 0; k < config_.max_observations; ++k) {
      const std::size_t j = k + geometry::uniform_index(rng, candidates_.size() - k);
      std::swap(candidates_[k], candidates_[j]);
    }
    candidates_.resize(config_.max_observations);
    std::sort(candidates_.begin(), candidates_.end(),
              [](const ObservedLandmark& a, const ObservedLandmark& b) { return a.id < b.id; });
  }
  if (candidates_.empty()) return;
  targets_.resize(candidates_.size());
  for (std::size_t k = 0; k < candidates_.size(); ++k) {
    const Landmark& lm = landmarks[candidates_[k].id];
    targets_[k] = lm.position + config_.surface_offset * lm.normal;
  }
  visible_.assign(candidates_.size(), 0);
  los_->visible(c_W, targets_, visible_);
  for (std::size_t k = 0; k < candidates_.size(); ++k)
    if (visible_[k]) out.push_back(candidates_[k]);
}

}  // namespace fpx::explorer
