#pragma once
// An environment: a floor plan plus what the 3D world needs (wall height,
// texture classes, raised obstacles, start pose, flight bounds). Stored as an
// environment YAML next to the assets; any plan can serve as an environment
// with the defaults below.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "fpx/floorplan/as_built.hpp"
#include "fpx/floorplan/extrude.hpp"
#include "fpx/floorplan/plan.hpp"

namespace fpx::floorplan {

struct StartPose {
  Eigen::Vector3d position{0.0, 0.0, 1.0};  ///< [m]
  double yaw_rad = 0.0;                     ///< [rad]
};

/// `world: {plan: FILE}`: a second plan of the same building; where it is
/// occupied and the plan is free, the true world has a raised obstacle.
struct WorldPlanSource {
  std::string plan_path;               ///< resolved like `plan`
  double obstacle_height_m = 1.0;      ///< height of those obstacles [m]
  std::optional<double> resolution_m;  ///< for a bare image [m/px]
};

/// `world: {mesh: FILE}`: any triangle mesh in the plan's frame (.ply, .obj).
struct WorldMeshSource {
  std::string mesh_path;  ///< resolved like `plan`
};

/// The `world:` section: what the simulator builds instead of the plan.
using WorldSource = std::variant<WorldPlanSource, WorldMeshSource, AsBuiltConfig>;

struct Environment {
  std::string name;                          ///< e.g. "maze"
  std::string plan_path;                     ///< the floor plan file, resolved to a usable path
  ExtrudeConfig world;                       ///< wall height, textures, texture zones
  std::vector<ObstacleFootprint> obstacles;  ///< raised obstacles added to the plan (shelves)
  std::optional<StartPose>
      start;  ///< default: the plan's start at 1 m, else the bbox centre if free with 0.6 m
              ///< clearance, else the free lattice point with the most clearance
  std::optional<Eigen::AlignedBox3d>
      flight_bounds;  ///< default: the plan's bbox, 0.3 m to wall height - 0.3 m
  std::optional<WorldSource> true_world;  ///< default: the world is the plan
  std::string yaml_path;                  ///< the environment YAML, empty for a plain plan
};

/// Parses an environment YAML (keys: name, plan, wall_height_m, wall_texture,
/// floor_texture, ceiling_texture, obstacle_texture, texture_zones, obstacles,
/// start, flight_bounds, world). Unknown keys are errors that list the valid ones.
Environment read_environment(const std::string& yaml_path);

/// True when `yaml_path` is an environment YAML (has a top-level `plan` key)
/// rather than a map_server YAML.
bool is_environment_yaml(const std::string& yaml_path);

/// The path of a built-in environment name ("maze", "warehouse") under the
/// assets folder (assets.hpp), or nullopt.
std::optional<std::string> builtin_environment_path(const std::string& name);

/// The flight bounds and start of `environment`, with defaults filled in from `plan`.
Eigen::AlignedBox3d flight_bounds(const Environment& environment, const Plan& plan);
StartPose start_pose(const Environment& environment, const Plan& plan);

}  // namespace fpx::floorplan
