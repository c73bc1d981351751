#pragma once
// The ground-truth world of a simulation: the environment's plan extruded to a
// mesh, its Embree scene, and the landmarks sampled on its surfaces. Only the
// simulator and the evaluator read it; agents get their own estimate, map and
// (where allowed) the 2D plan.

#include <cstdint>
#include <memory>

#include "fpx/explorer/landmarks.hpp"
#include "fpx/floorplan/import.hpp"
#include "fpx/geometry/triangle_mesh.hpp"
#include "fpx/render/scene.hpp"

namespace fpx::explorer {

/// Where the true world comes from.
enum class TrueWorld : std::uint8_t {
  kPlan,         ///< the plan extruded: the world is the plan (the ideal fidelity)
  kEnvironment,  ///< the environment's `world:` section when it has one, else the plan
};

struct WorldConfig {
  TrueWorld truth = TrueWorld::kEnvironment;
  LandmarkConfig landmarks;           ///< densities per texture class
  AppearanceConfig appearance;        ///< appearance words of the landmarks
  double landmark_grid_cell_m = 1.0;  ///< bucket size of the landmark grid [m]
  render::SceneConfig scene;          ///< BVH build options
};

class World {
 public:
  /// Extrudes the plan with the environment's wall height and textures,
  /// builds the scene and samples the landmarks from `landmark_seed`.
  World(floorplan::EnvironmentPlan environment, const WorldConfig& config,
        std::uint64_t landmark_seed);

  const floorplan::Environment& environment() const { return environment_.environment; }
  const floorplan::Plan& plan() const { return environment_.plan; }
  const geometry::TriangleMesh& mesh() const { return mesh_; }
  const render::Scene& scene() const { return *scene_; }
  const LandmarkGrid& landmarks() const { return *landmarks_; }
  const floorplan::StartPose& start() const { return start_; }
  const Eigen::AlignedBox3d& flight_bounds() const { return bounds_; }
  std::uint64_t landmark_seed() const { return landmark_seed_; }

 private:
  floorplan::EnvironmentPlan environment_;
  geometry::TriangleMesh mesh_;
  std::unique_ptr<render::Scene> scene_;
  std::unique_ptr<LandmarkGrid> landmarks_;
  floorplan::StartPose start_;
  Eigen::AlignedBox3d bounds_;
  std::uint64_t landmark_seed_ = 0;
};

}  // namespace fpx::explorer
