// `fpx simulate` cost: a 30-minute flight through the maze environment, the
// issue's target (>= 60x real time, < 2 GB peak on this 2-core machine). The
// flight is the maze's visibility route for the simulator's 90 deg camera
// (fpx route maze --method visibility --fov 90), flown out and back and cut at
// 1800 s simulated. Results: bench/results/simulate.md.

#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <numbers>

#include "fpx/coverage/route.hpp"
#include "fpx/explorer/sim/flight_plan.hpp"
#include "fpx/explorer/sim/simulation.hpp"

namespace {

using namespace fpx;

const explorer::World& maze() {
  static const explorer::World world(floorplan::import_environment("maze"), {}, 0);
  return world;
}

const std::vector<explorer::Waypoint>& flight() {
  static const std::vector<explorer::Waypoint> waypoints = [] {
    const explorer::World& world = maze();
    coverage::RouteConfig config;
    config.sensor.fov_rad = std::numbers::pi / 2.0;
    const geometry::Point2 start = world.start().position.head<2>();
    const coverage::RouteResult route =
        coverage::plan_visibility_route(world.plan(), start, config);
    std::vector<Eigen::Vector2d> path = route.path;
    path.insert(path.end(), route.path.rbegin() + 1, route.path.rend());  // and back
    return explorer::waypoints_along(path, world.start().position.z());
  }();
  return waypoints;
}

double peak_rss_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

void BM_SimulateMaze30Min(benchmark::State& state) {
  const explorer::World& world = maze();
  const auto& waypoints = flight();
  explorer::SimulationConfig config;
  config.max_duration_s = 1800.0;
  config.mapping.background_insertion = state.range(0) != 0;
  double simulated = 0.0;
  explorer::SimulationResult result;
  for (auto _ : state) {
    result = explorer::simulate_flight(world, waypoints, config, 1);
    simulated += result.stats.duration_s;
  }
  const double seconds_per_iteration = simulated / static_cast<double>(state.iterations());
  state.counters["simulated_s"] = seconds_per_iteration;
  // Real-time factor = simulated seconds per wall second.
  state.counters["rtf"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["distance_m"] = result.stats.distance_m;
  state.counters["keyframes"] = static_cast<double>(result.keyframes.size());
  state.counters["scans"] = static_cast<double>(result.stats.scans);
  state.counters["map_mb"] = static_cast<double>(result.map->memory_bytes()) / 1e6;
  state.counters["peak_rss_mb"] = peak_rss_mb();
  state.SetLabel(config.mapping.background_insertion ? "map on a 2nd thread" : "one thread");
}
BENCHMARK(BM_SimulateMaze30Min)
    ->Arg(1)
    ->Arg(0)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
