// fpx info PLAN [--json]: what a floor plan holds.

#include <cstdio>
#include <iostream>

#include "commands.hpp"
#include "import_options.hpp"
#include "plan_summary_json.hpp"

namespace fpx::cli {

void add_info_command(CLI::App& app) {
  auto options = std::make_shared<ImportOptions>();
  auto json = std::make_shared<bool>(false);
  CLI::App* c = app.add_subcommand(
      "info", "Print the free area, extent, polygons, holes and wall length of a plan");
  add_import_options(*c, *options);
  c->add_flag("--json", *json,
              "Print JSON (keys: free_area_m2 (all free regions), reachable_area_m2, bbox, "
              "polygons, holes, vertices, wall_length_m, ...)");
  c->callback([options, json] {
    const floorplan::Plan plan = options->import();
    const nlohmann::json summary = plan_summary_json(plan);
    if (*json) {
      std::cout << summary.dump(2) << '\n';
      return;
    }
    const auto& bbox = summary["bbox"];
    std::printf("%s (%s)\n", options->input.c_str(), plan.source.format.c_str());
    std::printf("  free area      %.3f m^2 (%.3f m^2 reachable from the start)\n",
                summary["free_area_m2"].get<double>(), summary["reachable_area_m2"].get<double>());
    std::printf("  wall length    %.3f m\n", summary["wall_length_m"].get<double>());
    std::printf("  bbox           [%.3f, %.3f] - [%.3f, %.3f] m\n", bbox["min"][0].get<double>(),
                bbox["min"][1].get<double>(), bbox["max"][0].get<double>(),
                bbox["max"][1].get<double>());
    std::printf("  polygons       %zu (%zu other regions, %.3f m^2)\n",
                summary["polygons"].get<std::size_t>(), plan.other_regions.size(),
                summary["other_regions_area_m2"].get<double>());
    std::printf("  holes          %zu\n  vertices       %zu\n  obstacles      %zu\n",
                summary["holes"].get<std::size_t>(), summary["vertices"].get<std::size_t>(),
                plan.obstacles.size());
    for (const auto& note : plan.source.notes) std::printf("  note: %s\n", note.c_str());
  });
}

}  // namespace fpx::cli
