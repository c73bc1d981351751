#include "fpx/explorer/keyframes.hpp"

#include "fpx/geometry/portable_random.hpp"

namespace fpx::explorer {

bool keyframe_due(const geometry::SE3& last, const geometry::SE3& current,
                  const KeyframeConfig& config) {
  const geometry::SE3 rel = last.inverse() * current;
  return rel.translation.norm() >= config.min_translation ||
         geometry::rotation_angle(rel.rotation) >= config.min_rotation;
}

std::vector<LandmarkMeasurement> measure_landmarks(std::span<const ObservedLandmark> observed,
                                                   const KeyframeConfig& config,
                                                   std::mt19937_64& rng) {
  std::vector<LandmarkMeasurement> out;
  out.reserve(observed.size());
  for (const ObservedLandmark& o : observed) {
    const double sigma = config.measurement_sigma_0 + config.measurement_sigma_per_m * o.distance;
    const bool outlier = geometry::uniform01(rng) < config.outlier_probability;
    const double s = outlier ? config.outlier_sigma : sigma;
    const Eigen::Vector3d n(geometry::normal01(rng), geometry::normal01(rng),
                            geometry::normal01(rng));
    out.push_back({o.id, o.p_B + s * n, sigma});
  }
  return out;
}

}  // namespace fpx::explorer
