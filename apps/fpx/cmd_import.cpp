// fpx import PLAN -o OUT: import any floor plan into an fpx plan JSON.

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "fpx/floorplan/extrude.hpp"
#include "fpx/floorplan/plan_json.hpp"
#include "fpx/floorplan/plan_svg.hpp"
#include "fpx/geometry/atomic_write.hpp"
#include "import_options.hpp"
#include "plan_summary_json.hpp"

namespace fpx::cli {

void add_import_command(CLI::App& app) {
  auto options = std::make_shared<ImportOptions>();
  auto output = std::make_shared<std::string>();
  auto svg = std::make_shared<std::string>();
  auto mesh = std::make_shared<std::string>();
  auto wall_height = std::make_shared<double>(3.0);
  CLI::App* c = app.add_subcommand("import",
                                   "Import a floor plan into an fpx plan JSON. With -o DIR (not "
                                   "ending in .json) writes DIR/plan.json, "
                                   "DIR/plan.svg and DIR/summary.json");
  add_import_options(*c, *options);
  c->add_option("-o,--output", *output,
                "Output plan .json, or a directory for plan.json + plan.svg + summary.json")
      ->required();
  c->add_option("--svg", *svg, "Also draw the plan to this SVG");
  c->add_option("--mesh", *mesh, "Also extrude the plan to this mesh (.obj or .ply)");
  c->add_option("--wall-height", *wall_height, "Wall height for --mesh [m] (default 3)");
  c->callback([=] {
    const floorplan::Plan plan = options->import();
    namespace fs = std::filesystem;
    const bool to_directory = fs::path(*output).extension() != ".json";
    const std::string plan_path =
        to_directory ? (fs::path(*output) / "plan.json").string() : *output;
    floorplan::write_plan_file(plan, plan_path);
    std::cout << "wrote " << plan_path << '\n';
    std::string svg_path = *svg;
    if (svg_path.empty() && to_directory) svg_path = (fs::path(*output) / "plan.svg").string();
    if (!svg_path.empty()) {
      floorplan::write_plan_svg(plan, svg_path);
      std::cout << "wrote " << svg_path << '\n';
    }
    if (to_directory) {
      const std::string summary_path = (fs::path(*output) / "summary.json").string();
      geometry::write_file_atomically(summary_path, plan_summary_json(plan).dump(2) + "\n");
      std::cout << "wrote " << summary_path << '\n';
    }
    if (!mesh->empty()) {
      floorplan::ExtrudeConfig extrude;
      extrude.wall_height_m = *wall_height;
      floorplan::write_mesh(floorplan::extrude(plan, extrude), *mesh);
      std::cout << "wrote " << *mesh << '\n';
    }
    const floorplan::PlanSummary s = floorplan::summarize(plan);
    std::printf(
        "free area %.2f m^2, wall length %.2f m, %zu holes, %zu vertices, %zu other regions\n",
        s.reachable_area_m2, s.wall_length_m, s.holes, s.vertices, plan.other_regions.size());
  });
}

}  // namespace fpx::cli
