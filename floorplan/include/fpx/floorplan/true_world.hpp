#pragma once
// The true world of an environment: what the simulator extrudes, ray-casts
// and collides with, built from the environment's `world:` section (a second
// plan, a mesh, or as-built deviations of the plan), else the plan itself.

#include <cstdint>
#include <optional>
#include <string>

#include "fpx/floorplan/import.hpp"
#include "fpx/geometry/triangle_mesh.hpp"

namespace fpx::floorplan {

struct TrueWorldModel {
  geometry::TriangleMesh mesh;  ///< the world's surfaces [m]
  std::optional<Plan> plan;     ///< its 2D plan, where one exists (plan, world plan, as built)
  bool is_plan = true;          ///< the world is the environment's plan, unchanged
};

/// The seed of the as-built draws for a world seed: splitmix64(world_seed),
/// a stream apart from the landmarks' std::mt19937_64(world_seed).
std::uint64_t as_built_seed(std::uint64_t world_seed);

/// The plan extruded as the environment says (what the world is without a `world:` section).
geometry::TriangleMesh extrude_environment(const EnvironmentPlan& environment);

/// Builds the true world of `environment`; `use_world_section` false gives
/// the plan's world. Throws InputError when the world plan does not overlap
/// the plan, the world mesh does not contain the start, or the start is not
/// free in the true world.
TrueWorldModel build_true_world(const EnvironmentPlan& environment, std::uint64_t world_seed,
                                bool use_world_section = true);

/// `plan` plus raised obstacles of `height_m` where `world_plan` is occupied
/// and `plan` is free (plan.free minus every free region of world_plan;
/// slivers dropped). `file` names the world plan in errors.
Plan add_world_plan_obstacles(const Plan& plan, const Plan& world_plan, double height_m,
                              const std::string& file);

/// True when the vertical rays up and down from `p` both hit `mesh` and `p`
/// lies in the mesh's bounding box.
bool mesh_contains(const geometry::TriangleMesh& mesh, const Eigen::Vector3d& p);

}  // namespace fpx::floorplan
