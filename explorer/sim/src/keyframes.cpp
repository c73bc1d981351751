#include "fpx/explorer/sim/keyframes.hpp"

#include <algorithm>
#include <cmath>

#include "fpx/geometry/portable_random.hpp"

namespace fpx::explorer {

bool keyframe_due(const geometry::SE3& last, const geometry::SE3& current,
                  const KeyframeConfig& config) {
  const geometry::SE3 rel = last.inverse() * current;
  return rel.translation.norm() >= config.min_translation ||
         geometry::rotation_angle(rel.rotation) >= config.min_rotation;
}

Eigen::Vector3d stereo_sigmas(double z, const StereoNoiseConfig& c) {
  const double lateral = z * c.pixel_sigma_px / c.focal_px;
  return {lateral, lateral, z * z * c.disparity_sigma_px / (c.focal_px * c.baseline_m)};
}

std::vector<LandmarkMeasurement> measure_landmarks(std::span<const ObservedLandmark> observed,
                                                   const KeyframeConfig& config,
                                                   const geometry::SE3& T_B_C,
                                                   std::mt19937_64& rng) {
  std::vector<LandmarkMeasurement> out;
  out.reserve(observed.size());
  const geometry::SE3 T_C_B = T_B_C.inverse();
  const Eigen::Matrix3d R_B_C = T_B_C.rotation_matrix();
  for (const ObservedLandmark& o : observed) {
    const bool outlier = geometry::uniform01(rng) < config.outlier_probability;
    // One draw per statement (argument order is unspecified); z, y, x as GCC drew them.
    const double n_z = geometry::normal01(rng);
    const double n_y = geometry::normal01(rng);
    const double n_x = geometry::normal01(rng);
    const Eigen::Vector3d n(n_x, n_y, n_z);
    if (config.noise == MeasurementNoise::kIsotropic) {
      const double sigma = config.measurement_sigma_0 + config.measurement_sigma_per_m * o.distance;
      const double s = outlier ? config.outlier_sigma : sigma;
      out.push_back({o.id, o.p_B + s * n, sigma, o.word});
      continue;
    }
    const double z = std::max(1e-3, (T_C_B * o.p_B).z());
    const Eigen::Vector3d s_C = stereo_sigmas(z, config.stereo);
    const double sigma = s_C.norm() / std::sqrt(3.0);  // RMS per axis
    const Eigen::Vector3d offset =
        outlier ? Eigen::Vector3d(config.outlier_sigma * n) : R_B_C * s_C.cwiseProduct(n);
    out.push_back({o.id, o.p_B + offset, sigma, o.word});
  }
  return out;
}

}  // namespace fpx::explorer
