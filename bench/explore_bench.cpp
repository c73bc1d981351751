// `fpx explore` cost: a 30-minute rcp exploration of the maze under the ideal
// and the realistic fidelity (target: >= 30x real time on a 2-core machine;
// realistic within 1.25x of ideal's wall time), and the same run of uap and
// fuel next to rcp (target >= 30x real time on one core), and rcp and fuel
// with the map re-integration. Results:
// bench/results/explore.md.

#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include "fpx/explorer/explore.hpp"
#include "fpx/explorer/sim/fidelity.hpp"

namespace {

using namespace fpx;

// The 30-minute maze run of one preset under one fidelity profile (ideal and
// realistic side by side: the cost of the honest world and sensors).
void BM_ExploreMaze30Min(benchmark::State& state, const char* preset, const char* fidelity,
                         bool map_reintegration = false) {
  explorer::ExploreConfig config;
  explorer::WorldConfig world_config;
  explorer::apply_fidelity(explorer::read_fidelity(fidelity), world_config, config.simulation);
  const explorer::World world(floorplan::import_environment("maze"), world_config, 0);
  config.planner = explorer::load_planner_preset(preset);
  config.simulation.follow = explorer::FollowMode::kEstimate;
  config.simulation.mapping.reintegration.enabled = map_reintegration;
  config.duration_s = 1800.0;
  explorer::ExploreResult result;
  double simulated = 0.0;
  for (auto _ : state) {
    result = explorer::explore(world, config, 1);
    simulated += result.simulation.stats.duration_s;
  }
  state.counters["rtf"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["coverage"] = result.observed_fraction.back();
  state.counters["distance_m"] = result.simulation.stats.distance_m;
  state.counters["collisions"] = static_cast<double>(result.simulation.collisions.size());
  state.counters["gain_evals"] = static_cast<double>(result.planner.gain_evaluations);
  state.counters["map_rebuilds"] = static_cast<double>(result.simulation.stats.map_rebuilds);
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  state.counters["peak_rss_mb"] = static_cast<double>(usage.ru_maxrss) / 1024.0;
}
BENCHMARK_CAPTURE(BM_ExploreMaze30Min, rcp_ideal, "rcp", "ideal")
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_ExploreMaze30Min, rcp_realistic, "rcp", "realistic")
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();
// The uncertainty-aware planner next to rcp (target: >= 30x real time on one core).
BENCHMARK_CAPTURE(BM_ExploreMaze30Min, uap_realistic, "uap", "realistic")
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

BENCHMARK_CAPTURE(BM_ExploreMaze30Min, fuel_ideal, "fuel", "ideal")
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_ExploreMaze30Min, fuel_realistic, "fuel", "realistic")
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

// The map built again after loop closures (--map-reintegration): its cost.
BENCHMARK_CAPTURE(BM_ExploreMaze30Min, rcp_realistic_reintegrated, "rcp", "realistic", true)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_ExploreMaze30Min, fuel_realistic_reintegrated, "fuel", "realistic", true)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
