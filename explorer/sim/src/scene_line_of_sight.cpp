#include "fpx/explorer/sim/scene_line_of_sight.hpp"

#include <stdexcept>

namespace fpx::explorer {

SceneLineOfSight::SceneLineOfSight(const render::Scene& scene,
                                   const render::OcclusionConfig& config)
    : scene_(&scene), config_(config) {}

void SceneLineOfSight::visible(const Eigen::Vector3d& from, std::span<const Eigen::Vector3d> to,
                               std::span<std::uint8_t> out) const {
  if (out.size() != to.size()) throw std::invalid_argument("visible: size mismatch");
  segments_.resize(to.size());
  const Eigen::Vector3f origin = from.cast<float>();
  for (std::size_t i = 0; i < to.size(); ++i) segments_[i] = {origin, to[i].cast<float>()};
  scene_->occluded(segments_, out, config_);
  for (auto& v : out) v = v ? 0 : 1;  // occluded -> not visible
}

}  // namespace fpx::explorer
