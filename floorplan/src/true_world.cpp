#include "fpx/floorplan/true_world.hpp"

#include <cstdio>
#include <random>

#include "fpx/floorplan/mesh_reader.hpp"
#include "fpx/geometry/input_error.hpp"
#include "fpx/geometry/portable_random.hpp"
#include "fpx/geometry/validate.hpp"

namespace fpx::floorplan {

namespace {

using geometry::InputError;

std::string format_point(const Eigen::Vector3d& p) {
  char text[96];
  std::snprintf(text, sizeof text, "(%.3g, %.3g, %.3g)", p.x(), p.y(), p.z());
  return text;
}

bool ring_contains(const geometry::Ring& ring, const geometry::Point2& p) {
  return geometry::contains({ring, {}}, p);
}

// The start must be in the true free space and outside every raised obstacle.
void check_start(const Plan& truth, const Eigen::Vector3d& start, const std::string& file) {
  const geometry::Point2 p = start.head<2>();
  if (!geometry::contains(truth.free, p))
    throw InputError(file, "the start " + format_point(start) + " is not free in the true world");
  for (const ObstacleFootprint& o : truth.obstacles)
    if (ring_contains(o.footprint, p))
      throw InputError(file, "the start " + format_point(start) + " is inside the " + o.label +
                                 " obstacle of the true world");
}

Plan import_world_plan(const WorldPlanSource& source) {
  ImportConfig config;
  config.image_resolution_m = source.resolution_m;
  return import_plan(source.plan_path, config);
}

TrueWorldModel from_plan(Plan truth, const EnvironmentPlan& env, const std::string& file) {
  check_start(truth, start_pose(env.environment, env.plan).position, file);
  TrueWorldModel world;
  world.mesh = extrude(truth, env.environment.world);
  world.plan = std::move(truth);
  world.is_plan = false;
  return world;
}

TrueWorldModel from_mesh(const WorldMeshSource& source, const EnvironmentPlan& env) {
  TrueWorldModel world;
  world.mesh = read_mesh(source.mesh_path, env.environment.world.wall_texture);
  world.is_plan = false;
  const Eigen::Vector3d start = start_pose(env.environment, env.plan).position;
  if (!mesh_contains(world.mesh, start))
    throw InputError(source.mesh_path,
                     "world mesh does not contain the start " + format_point(start));
  return world;
}

}  // namespace

std::uint64_t as_built_seed(std::uint64_t world_seed) { return geometry::splitmix64(world_seed); }

geometry::TriangleMesh extrude_environment(const EnvironmentPlan& environment) {
  return extrude(environment.plan, environment.environment.world);
}

TrueWorldModel build_true_world(const EnvironmentPlan& env, std::uint64_t world_seed,
                                bool use_world_section) {
  const auto& source = env.environment.true_world;
  if (!use_world_section || !source) return {extrude_environment(env), env.plan, true};
  const std::string& file = env.environment.yaml_path;
  if (const auto* w = std::get_if<WorldPlanSource>(&*source)) {
    const Plan world_plan = import_world_plan(*w);
    return from_plan(
        add_world_plan_obstacles(env.plan, world_plan, w->obstacle_height_m, w->plan_path), env,
        w->plan_path);
  }
  if (const auto* m = std::get_if<WorldMeshSource>(&*source)) return from_mesh(*m, env);
  const auto& config = std::get<AsBuiltConfig>(*source);
  std::mt19937_64 rng(as_built_seed(world_seed));
  const geometry::Point2 start = start_pose(env.environment, env.plan).position.head<2>();
  return from_plan(as_built(env.plan, start, config, rng), env, file);
}

}  // namespace fpx::floorplan
