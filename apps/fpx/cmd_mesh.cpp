// fpx mesh PLAN -o world.obj|ply: the plan extruded to a 3D triangle mesh;
// with --world, the environment's true world (its `world:` section).

#include <cmath>
#include <iostream>

#include "commands.hpp"
#include "fpx/floorplan/extrude.hpp"
#include "fpx/floorplan/true_world.hpp"
#include "fpx/geometry/input_error.hpp"
#include "import_options.hpp"

namespace fpx::cli {

void add_mesh_command(CLI::App& app) {
  auto options = std::make_shared<ImportOptions>();
  auto output = std::make_shared<std::string>();
  auto wall_height = std::make_shared<double>(0.0);
  auto no_ceiling = std::make_shared<bool>(false);
  auto true_world = std::make_shared<bool>(false);
  auto world_seed = std::make_shared<std::uint64_t>(0);
  CLI::App* c = app.add_subcommand(
      "mesh", "Extrude a plan to a 3D mesh: floor, walls, ceiling, obstacles (OBJ or PLY)");
  add_import_options(*c, *options);
  c->add_option("-o,--output", *output, "Output mesh, .obj or .ply")->required();
  c->add_option("--wall-height", *wall_height,
                "Wall height [m] (default: the environment's, 3 for a plain plan)");
  c->add_flag("--no-ceiling", *no_ceiling, "Leave the ceiling out (to look inside)");
  c->add_flag("--world", *true_world,
              "Write the true world (the environment's world: section) instead of the plan");
  c->add_option("--world-seed", *world_seed,
                "Seed of an as_built world (as fpx simulate --world-seed)")
      ->capture_default_str();
  c->callback([options, output, wall_height, no_ceiling, true_world, world_seed] {
    if (*wall_height < 0.0 || !std::isfinite(*wall_height))
      throw geometry::InputError(options->input, "--wall-height must be positive");
    // An environment brings its wall height, textures and obstacles.
    floorplan::EnvironmentPlan env = options->import_environment();
    floorplan::ExtrudeConfig& extrude = env.environment.world;
    if (*wall_height != 0.0) extrude.wall_height_m = *wall_height;
    extrude.ceiling = !*no_ceiling;
    const geometry::TriangleMesh mesh = *true_world
                                            ? floorplan::build_true_world(env, *world_seed).mesh
                                            : floorplan::extrude(env.plan, extrude);
    floorplan::write_mesh(mesh, *output);
    std::cout << "wrote " << *output << ": " << mesh.vertices.size() << " vertices, "
              << mesh.triangles.size() << " triangles, " << mesh.area() << " m^2\n";
  });
}

}  // namespace fpx::cli
