// Visibility polygons, segment tests and the reflex-vertex visibility graph on
// a synthetic 40 x 40 m maze-like plan: an n x n lattice of wall pieces
// (0.3 m thick, random length and orientation), i.e. n^2 holes with 4 reflex
// corners each. Results: bench/results/visibility.md.

#include <benchmark/benchmark.h>

#include <numbers>
#include <random>

#include "fpx/geometry/validate.hpp"
#include "fpx/geometry/visibility.hpp"
#include "fpx/geometry/visibility_graph.hpp"

namespace {

using fpx::geometry::Point2;
using fpx::geometry::PolygonWithHoles;
using fpx::geometry::Ring;

constexpr double kSize = 40.0;  // plan side [m]

PolygonWithHoles maze(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  PolygonWithHoles plan{Ring{{{0, 0}, {kSize, 0}, {kSize, kSize}, {0, kSize}}}, {}};
  const double pitch = kSize / (n + 1);
  for (int i = 1; i <= n; ++i)
    for (int j = 1; j <= n; ++j) {
      const double cx = i * pitch + 0.1 * pitch * (u(rng) - 0.5);
      const double cy = j * pitch + 0.1 * pitch * (u(rng) - 0.5);
      const double half_len = pitch * (0.25 + 0.15 * u(rng));
      const double half_thick = 0.15;
      const bool horizontal = u(rng) < 0.5;
      const double hx = horizontal ? half_len : half_thick;
      const double hy = horizontal ? half_thick : half_len;
      // Clockwise hole.
      plan.holes.push_back(
          Ring{{{cx - hx, cy - hy}, {cx - hx, cy + hy}, {cx + hx, cy + hy}, {cx + hx, cy - hy}}});
    }
  return plan;
}

std::vector<Point2> free_points(const PolygonWithHoles& plan, std::size_t count,
                                std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, kSize);
  std::vector<Point2> points;
  while (points.size() < count) {
    const Point2 p(u(rng), u(rng));
    if (fpx::geometry::contains(plan, p)) points.push_back(p);
  }
  return points;
}

void BM_VisibilityGraphBuild(benchmark::State& state) {
  const PolygonWithHoles plan = maze(static_cast<int>(state.range(0)), 1);
  std::size_t nodes = 0, edges = 0;
  for (auto _ : state) {
    const fpx::geometry::VisibilityGraph graph(plan);
    nodes = graph.nodes().size();
    edges = graph.edge_count();
  }
  state.counters["nodes"] = static_cast<double>(nodes);
  state.counters["edges"] = static_cast<double>(edges);
}
BENCHMARK(BM_VisibilityGraphBuild)
    ->Arg(8)
    ->Arg(12)
    ->Arg(16)
    ->Arg(22)
    ->Unit(benchmark::kMillisecond);

// The same build with one grid cell, i.e. every segment test scans all edges.
void BM_VisibilityGraphBuildNoGrid(benchmark::State& state) {
  const PolygonWithHoles plan = maze(static_cast<int>(state.range(0)), 1);
  fpx::geometry::VisibilityGraphConfig config;
  config.grid_cell_m = 1e3;
  for (auto _ : state) {
    const fpx::geometry::VisibilityGraph graph(plan, config);
    benchmark::DoNotOptimize(graph.edge_count());
  }
}
BENCHMARK(BM_VisibilityGraphBuildNoGrid)->Arg(8)->Arg(12)->Unit(benchmark::kMillisecond);

void BM_VisibilityComputerBuild(benchmark::State& state) {
  const PolygonWithHoles plan = maze(static_cast<int>(state.range(0)), 1);
  for (auto _ : state) {
    const fpx::geometry::VisibilityComputer vis(plan);
    benchmark::DoNotOptimize(&vis);
  }
}
BENCHMARK(BM_VisibilityComputerBuild)->Arg(16)->Unit(benchmark::kMillisecond);

void BM_VisibilityPolygon(benchmark::State& state) {
  const PolygonWithHoles plan = maze(static_cast<int>(state.range(0)), 1);
  const fpx::geometry::VisibilityComputer vis(plan);
  const auto points = free_points(plan, 256, 2);
  std::size_t k = 0, vertices = 0;
  for (auto _ : state) {
    const Ring r = vis.compute(points[k++ % points.size()]);
    vertices += r.points.size();
  }
  state.counters["queries/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["vertices"] =
      static_cast<double>(vertices) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_VisibilityPolygon)->Arg(16)->Unit(benchmark::kMicrosecond);

void BM_VisibilitySector(benchmark::State& state) {
  const PolygonWithHoles plan = maze(16, 1);
  const fpx::geometry::VisibilityComputer vis(plan);
  const auto points = free_points(plan, 256, 2);
  fpx::geometry::SectorConfig sector;
  sector.range_m = 8.0;
  sector.fov_rad = state.range(0) * std::numbers::pi / 180.0;
  sector.max_chord_error_m = 0.01;
  std::size_t k = 0;
  for (auto _ : state) {
    sector.heading_rad = 0.1 * static_cast<double>(k);
    benchmark::DoNotOptimize(vis.compute(points[k++ % points.size()], sector));
  }
  state.counters["queries/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_VisibilitySector)->Arg(90)->Arg(360)->Unit(benchmark::kMicrosecond);

void BM_SegmentVisible(benchmark::State& state) {
  const PolygonWithHoles plan = maze(16, 1);
  const fpx::geometry::VisibilityComputer vis(plan);
  const auto points = free_points(plan, 1024, 3);
  std::size_t k = 0, seen = 0;
  for (auto _ : state) {
    seen += vis.visible(points[k % points.size()], points[(k * 7 + 1) % points.size()]);
    ++k;
  }
  state.counters["visible_fraction"] =
      static_cast<double>(seen) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_SegmentVisible)->Unit(benchmark::kMicrosecond);

void BM_ShortestPath(benchmark::State& state) {
  const PolygonWithHoles plan = maze(static_cast<int>(state.range(0)), 1);
  const fpx::geometry::VisibilityGraph graph(plan);
  const auto points = free_points(plan, 256, 4);
  std::size_t k = 0;
  double length = 0.0;
  for (auto _ : state) {
    length +=
        graph.shortest_path(points[k % points.size()], points[(k + 128) % points.size()]).length_m;
    ++k;
  }
  state.counters["mean_length_m"] = length / static_cast<double>(state.iterations());
}
BENCHMARK(BM_ShortestPath)->Arg(16)->Unit(benchmark::kMillisecond);

void BM_DistancesFrom(benchmark::State& state) {
  const PolygonWithHoles plan = maze(16, 1);
  const fpx::geometry::VisibilityGraph graph(plan);
  const auto sources = free_points(plan, 16, 5);
  const auto targets = free_points(plan, static_cast<std::size_t>(state.range(0)), 6);
  std::size_t k = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(graph.distances_from(sources[k++ % sources.size()], targets));
}
BENCHMARK(BM_DistancesFrom)->Arg(100)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
