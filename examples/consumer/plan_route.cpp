// plan_route PLAN: imports a floor plan (any format fpx reads) and prints its
// free area and the length of a 90-degree visibility route through it.

#include <cstdio>
#include <exception>

#include "fpx/coverage/route.hpp"
#include "fpx/floorplan/import.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: plan_route PLAN\n");
    return 2;
  }
  try {
    const fpx::floorplan::Plan plan = fpx::floorplan::import_plan(argv[1]);
    const fpx::floorplan::PlanSummary summary = fpx::floorplan::summarize(plan);
    fpx::coverage::RouteConfig config;  // 90-degree, 5 m sensor
    const auto start =
        fpx::coverage::resolve_route_start(plan, std::nullopt, config.robot_radius_m);
    if (!start.point) {
      std::fprintf(stderr, "plan_route: %s\n", start.problem.c_str());
      return 1;
    }
    const fpx::coverage::RouteResult route =
        fpx::coverage::plan_visibility_route(plan, *start.point, config);
    std::printf("free area %.2f m^2, route %.2f m through %zu viewpoints\n",
                summary.reachable_area_m2, route.length_m, route.viewpoints.size());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "plan_route: %s\n", e.what());
    return 1;
  }
  return 0;
}
