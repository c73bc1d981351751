// fpx plot PLAN -o plan.svg: an SVG drawing of the plan.

#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "fpx/floorplan/plan_svg.hpp"
#include "fpx/geometry/trajectory_io.hpp"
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
  auto trajectories = std::make_shared<std::vector<std::string>>();
  c->add_option("--trajectory", *trajectories,
                "TUM trajectory drawn over the plan (repeat for several: e.g. a run's gt.tum and "
                "est.tum); listed in a legend");
  c->callback([options, output, style, trajectories] {
    const floorplan::Plan plan = options->import();
    static constexpr const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c",
                                               "#9467bd", "#ff7f0e", "#8c564b"};
    for (std::size_t k = 0; k < trajectories->size(); ++k) {
      const std::string& file = (*trajectories)[k];
      const geometry::Trajectory t = geometry::read_tum(file);
      floorplan::SvgPolyline path;
      path.colour = kColours[k % std::size(kColours)];
      path.label = std::filesystem::path(file).filename().string();
      for (const geometry::SE3& pose : t.poses) path.points.push_back(pose.translation.head<2>());
      style->paths.push_back(std::move(path));
    }
    floorplan::write_plan_svg(plan, *output, *style);
    std::cout << "wrote " << *output << '\n';
  });
}

}  // namespace fpx::cli
