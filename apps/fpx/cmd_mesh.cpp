// fpx mesh PLAN -o world.obj|ply: the plan extruded to a 3D triangle mesh.

#include <iostream>

#include "commands.hpp"
#include "fpx/floorplan/extrude.hpp"
#include "fpx/geometry/input_error.hpp"
#include "import_options.hpp"

namespace fpx::cli {

void add_mesh_command(CLI::App& app) {
  auto options = std::make_shared<ImportOptions>();
  auto output = std::make_shared<std::string>();
  auto extrude = std::make_shared<floorplan::ExtrudeConfig>();
  auto no_ceiling = std::make_shared<bool>(false);
  CLI::App* c = app.add_subcommand(
      "mesh", "Extrude a plan to a 3D mesh: floor, walls, ceiling, obstacles (OBJ or PLY)");
  add_import_options(*c, *options);
  c->add_option("-o,--output", *output, "Output mesh, .obj or .ply")->required();
  c->add_option("--wall-height", extrude->wall_height_m, "Wall height [m] (default 3)");
  c->add_flag("--no-ceiling", *no_ceiling, "Leave the ceiling out (to look inside)");
  c->callback([options, output, extrude, no_ceiling] {
    if (!(extrude->wall_height_m > 0.0))
      throw geometry::InputError(options->input, "--wall-height must be positive");
    extrude->ceiling = !*no_ceiling;
    const floorplan::Plan plan = options->import();
    const geometry::TriangleMesh mesh = floorplan::extrude(plan, *extrude);
    floorplan::write_mesh(mesh, *output);
    std::cout << "wrote " << *output << ": " << mesh.vertices.size() << " vertices, "
              << mesh.triangles.size() << " triangles, " << mesh.area() << " m^2\n";
  });
}

}  // namespace fpx::cli
