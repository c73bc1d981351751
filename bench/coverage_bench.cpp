// Exact coverage throughput (pose samples per second) on a synthetic ~400 m^2
// office: a 25 x 16 m floor with two rows of rooms off a corridor and pillars,
// walked as a loop through every room; and the grid method on the same input
// for comparison. Results: bench/results/coverage.md.

#include <benchmark/benchmark.h>

#include <numbers>

#include "fpx/coverage/coverage_exact.hpp"
#include "fpx/coverage/coverage_grid.hpp"
#include "fpx/geometry/validate.hpp"
#include "fpx/geometry/visibility.hpp"

namespace {

using fpx::geometry::Point2;
using fpx::geometry::Ring;

Ring cw_box(double x0, double y0, double x1, double y1) {
  return Ring{{{x0, y0}, {x0, y1}, {x1, y1}, {x1, y0}}};
}

// 25 x 16 m: rooms 5 m wide along the bottom (y 0..6) and top (y 10..16),
// corridor y 6..10. Walls are 0.2 m thick holes with 1 m doors; pillars in
// the corridor. The outer boundary carries the room dividers as notches so
// the free region stays one polygon with holes.
fpx::floorplan::Plan office() {
  fpx::floorplan::Plan plan;
  plan.free.outer = Ring{{{0, 0}, {25, 0}, {25, 16}, {0, 16}}};
  for (int k = 1; k < 5; ++k) {
    const double x = 5.0 * k;
    plan.free.holes.push_back(
        cw_box(x - 0.1, 0.3, x + 0.1, 5.9));  // bottom dividers (gap at the wall: no)
    plan.free.holes.push_back(cw_box(x - 0.1, 10.1, x + 0.1, 15.7));  // top dividers
  }
  for (int k = 0; k < 5; ++k) {
    const double x = 5.0 * k;
    // Corridor walls with a 1 m door per room.
    plan.free.holes.push_back(cw_box(x + 0.3, 5.9, x + 2.0, 6.1));
    plan.free.holes.push_back(cw_box(x + 3.0, 5.9, x + 4.7, 6.1));
    plan.free.holes.push_back(cw_box(x + 0.3, 9.9, x + 2.0, 10.1));
    plan.free.holes.push_back(cw_box(x + 3.0, 9.9, x + 4.7, 10.1));
    // A desk block in every room.
    plan.free.holes.push_back(cw_box(x + 1.5, 2.0, x + 3.5, 3.0));
    plan.free.holes.push_back(cw_box(x + 1.5, 13.0, x + 3.5, 14.0));
  }
  for (int k = 1; k < 5; ++k)
    plan.free.holes.push_back(cw_box(5.0 * k - 0.2, 7.8, 5.0 * k + 0.2, 8.2));
  if (const auto problem = fpx::geometry::find_polygon_problem(plan.free))
    throw std::runtime_error(*problem);
  return plan;
}

// Corridor walk with a visit to every room (in through the door, round the desk, out).
fpx::coverage::Trajectory tour() {
  fpx::coverage::Trajectory t;
  double time = 0.0;
  Point2 last(0.8, 8.5);
  auto go = [&](double x, double y) {
    const Point2 p(x, y);
    const Point2 d = p - last;
    const double yaw = d.norm() > 0 ? std::atan2(d.y(), d.x()) : 0.0;
    time += std::max(d.norm(), 0.1);
    t.poses.push_back({time, p, yaw});
    last = p;
  };
  t.poses.push_back({0.0, last, 0.0});
  for (int k = 0; k < 5; ++k) {
    const double x = 5.0 * k + 2.5;
    go(x, 8.5);
    go(x, 4.5), go(x - 1.6, 4.0), go(x - 1.6, 1.0), go(x + 1.6, 1.0), go(x + 1.6, 4.0), go(x, 4.5),
        go(x, 8.0);
    go(x, 11.5), go(x + 1.6, 12.0), go(x + 1.6, 15.0), go(x - 1.6, 15.0), go(x - 1.6, 12.0),
        go(x, 11.5), go(x, 8.5);
  }
  return t;
}

void BM_ExactCoverage(benchmark::State& state) {
  const auto plan = office();
  const auto samples = fpx::coverage::sample_trajectory(tour(), {});
  fpx::coverage::CoverageConfig config;
  config.sensor.fov_rad = state.range(0) * std::numbers::pi / 180.0;
  config.sensor.range_m = static_cast<double>(state.range(1));
  config.tile_m = static_cast<double>(state.range(2));
  fpx::coverage::CoverageResult result;
  for (auto _ : state) {
    result = fpx::coverage::compute_coverage(plan, samples, config);
    benchmark::DoNotOptimize(result.seen_area_m2);
  }
  state.counters["poses"] = static_cast<double>(samples.size());
  state.counters["poses_per_s"] = benchmark::Counter(static_cast<double>(samples.size()),
                                                     benchmark::Counter::kIsIterationInvariantRate);
  state.counters["area_pct"] = 100.0 * result.area_fraction;
  state.counters["wall_pct"] = 100.0 * result.wall_fraction;
  state.counters["free_m2"] = result.free_area_m2;
}
// fov [deg], range [m], tile [m]
BENCHMARK(BM_ExactCoverage)
    ->Args({90, 5, 4})
    ->Args({360, 5, 4})
    ->Args({90, 10, 4})
    ->Args({90, 5, 2})
    ->Args({90, 5, 8})
    ->Args({90, 5, 1000})
    ->Unit(benchmark::kMillisecond);

// Only the clipped visibility polygons (geometry's VisibilityComputer), to
// separate their cost from the union, wall and heat-map bookkeeping.
void BM_VisibilityOnly(benchmark::State& state) {
  const auto plan = office();
  const auto samples = fpx::coverage::sample_trajectory(tour(), {});
  const fpx::geometry::VisibilityComputer visibility(plan.free);
  fpx::geometry::SectorConfig sector;
  sector.range_m = static_cast<double>(state.range(1));
  sector.fov_rad = state.range(0) * std::numbers::pi / 180.0;
  for (auto _ : state)
    for (const auto& s : samples) {
      sector.heading_rad = s.yaw_rad;
      benchmark::DoNotOptimize(visibility.compute(s.position, sector));
    }
  state.counters["poses_per_s"] = benchmark::Counter(static_cast<double>(samples.size()),
                                                     benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_VisibilityOnly)->Args({90, 5})->Args({360, 5})->Unit(benchmark::kMillisecond);

void BM_GridCoverage(benchmark::State& state) {
  const auto plan = office();
  const auto samples = fpx::coverage::sample_trajectory(tour(), {});
  fpx::coverage::GridCoverageConfig config;
  config.sensor.fov_rad = state.range(0) * std::numbers::pi / 180.0;
  config.cell_m = 0.05;
  fpx::coverage::GridCoverageResult result;
  for (auto _ : state) {
    result = fpx::coverage::compute_grid_coverage(plan, samples, config);
    benchmark::DoNotOptimize(result.seen_cells);
  }
  state.counters["poses_per_s"] = benchmark::Counter(static_cast<double>(samples.size()),
                                                     benchmark::Counter::kIsIterationInvariantRate);
  state.counters["area_pct"] = 100.0 * result.area_fraction;
  state.counters["wall_pct"] = 100.0 * result.wall_fraction;
}
BENCHMARK(BM_GridCoverage)->Arg(90)->Arg(360)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
