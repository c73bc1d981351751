#pragma once
// The simulator's occlusion oracle for landmark observation: batched Embree
// occlusion rays (rtcOccluded1M) against the world scene. Simulator side.

#include <vector>

#include "fpx/explorer/sim/landmarks_observation.hpp"
#include "fpx/render/scene.hpp"

namespace fpx::explorer {

class SceneLineOfSight final : public LineOfSight {
 public:
  /// `scene` must outlive this.
  explicit SceneLineOfSight(const render::Scene& scene, const render::OcclusionConfig& config = {});
  void visible(const Eigen::Vector3d& from, std::span<const Eigen::Vector3d> to,
               std::span<std::uint8_t> out) const override;

 private:
  const render::Scene* scene_;
  render::OcclusionConfig config_;
  mutable std::vector<render::Segment> segments_;  // scratch (single-threaded use)
};

}  // namespace fpx::explorer
