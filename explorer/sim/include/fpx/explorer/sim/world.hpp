#pragma once
// The ground-truth world of a simulation: the true world (the environment's
// `world:` section, else its plan) as a mesh, its Embree scene, and the
// landmarks sampled on its surfaces. Only the simulator and the evaluator
// read it; agents get their own estimate, map and (where allowed) the 2D
// plan, which is the plan as given, not the true world.

#include <cstdint>
#include <memory>
#include <optional>

#include "fpx/explorer/sim/landmarks.hpp"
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
  /// Builds the true world (see TrueWorld; as-built draws seeded from
  /// floorplan::as_built_seed(landmark_seed)), its scene, and samples the
  /// landmarks from `landmark_seed`. Throws InputError when the true world
  /// does not fit the plan (see floorplan::build_true_world).
  World(floorplan::EnvironmentPlan environment, const WorldConfig& config,
        std::uint64_t landmark_seed);

  const floorplan::Environment& environment() const { return environment_.environment; }
  /// The plan the agent is given.
  const floorplan::Plan& plan() const { return environment_.plan; }
  /// The 2D plan of the true world (the plan itself, the world plan with its
  /// obstacles, or the as-built plan); throws std::logic_error for a mesh world.
  const floorplan::Plan& true_plan() const;
  bool has_true_plan() const { return true_plan_.has_value(); }
  /// True when the true world is the given plan, unchanged.
  bool world_is_plan() const { return world_is_plan_; }
  const geometry::TriangleMesh& mesh() const { return mesh_; }
  const render::Scene& scene() const { return *scene_; }
  const LandmarkGrid& landmarks() const { return *landmarks_; }
  const floorplan::StartPose& start() const { return start_; }
  const Eigen::AlignedBox3d& flight_bounds() const { return bounds_; }
  std::uint64_t landmark_seed() const { return landmark_seed_; }

 private:
  floorplan::EnvironmentPlan environment_;
  std::optional<floorplan::Plan> true_plan_;
  bool world_is_plan_ = true;
  geometry::TriangleMesh mesh_;
  std::unique_ptr<render::Scene> scene_;
  std::unique_ptr<LandmarkGrid> landmarks_;
  floorplan::StartPose start_;
  Eigen::AlignedBox3d bounds_;
  std::uint64_t landmark_seed_ = 0;
};

}  // namespace fpx::explorer
