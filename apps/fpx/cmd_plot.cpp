// fpx plot PLAN -o plan.svg: an SVG drawing of the plan.

#include <iostream>

#include "commands.hpp"
#include "fpx/floorplan/plan_svg.hpp"
#include "import_options.hpp"

namespace fpx::cli {

void add_plot_command(CLI::App& app) {
  auto options = std::make_shared<ImportOptions>();
  auto output = std::make_shared<std::string>();
  auto style = std::make_shared<floorplan::SvgStyle>();
  CLI::App* c = app.add_subcommand(
      "plot", "Draw a plan as SVG (free space, walls, holes, obstacles, start, scale bar)");
  add_import_options(*c, *options);
  c->add_option("-o,--output", *output, "Output SVG file")->required();
  c->add_option("--scale", style->pixels_per_metre, "Pixels per metre of the SVG (default 20)");
  c->add_option("--title", style->title, "Title (default: the input file name)");
  c->callback([options, output, style] {
    const floorplan::Plan plan = options->import();
    floorplan::write_plan_svg(plan, *output, *style);
    std::cout << "wrote " << *output << '\n';
  });
}

}  // namespace fpx::cli
