// Import speed: a 2000 x 2000 map_server map (target: under 2 s) and the real
// 5688 x 2248 image from the shared data, read + vectorized + simplified.

#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "fpx/floorplan/import.hpp"

namespace {

namespace fs = std::filesystem;

// A synthetic building: a grid of 8 m rooms with 1 m doors, 0.2 m walls,
// pillars and sensor speckle, at 0.05 m per pixel (100 m x 100 m).
fs::path write_synthetic_map(int size) {
  const fs::path dir = fs::temp_directory_path() / "fpx_import_bench";
  fs::create_directories(dir);
  const fs::path image = dir / ("building_" + std::to_string(size) + ".pgm");
  if (!fs::exists(image)) {
    std::vector<unsigned char> pixels(std::size_t(size) * size, 254);
    std::mt19937_64 rng(42);
    std::bernoulli_distribution speckle(0.002);
    const int room = 160, wall = 4, door = 20;
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) {
        const int rx = x % room, ry = y % room;
        const bool wall_x = rx < wall && (ry < room / 2 - door / 2 || ry > room / 2 + door / 2);
        const bool wall_y = ry < wall && (rx < room / 2 - door / 2 || rx > room / 2 + door / 2);
        const bool border = x < wall || y < wall || x >= size - wall || y >= size - wall;
        const bool pillar = std::abs(rx - room / 2) < 6 && std::abs(ry - room / 2) < 6;
        if (wall_x || wall_y || border || pillar || speckle(rng))
          pixels[std::size_t(y) * size + x] = 0;
      }
    std::ofstream out(image, std::ios::binary);
    out << "P5\n" << size << ' ' << size << "\n255\n";
    out.write(reinterpret_cast<const char*>(pixels.data()), std::streamsize(pixels.size()));
  }
  const fs::path yaml = dir / ("building_" + std::to_string(size) + ".yaml");
  std::ofstream(yaml) << "image: " << image.filename().string()
                      << "\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: "
                         "0.65\nfree_thresh: 0.196\n";
  return yaml;
}

void BM_ImportSyntheticRosMap(benchmark::State& state) {
  const fs::path yaml = write_synthetic_map(int(state.range(0)));
  std::size_t vertices = 0;
  for (auto _ : state) {
    const fpx::floorplan::Plan plan = fpx::floorplan::import_plan(yaml.string());
    vertices = fpx::geometry::vertex_count(plan.free);
    benchmark::DoNotOptimize(vertices);
  }
  state.counters["vertices"] = double(vertices);
  state.counters["Mpixels"] = double(state.range(0) * state.range(0)) / 1e6;
}
BENCHMARK(BM_ImportSyntheticRosMap)
    ->Arg(500)
    ->Arg(1000)
    ->Arg(2000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

void BM_ImportRealLargeImage(benchmark::State& state) {
  const char* env = std::getenv("FPX_DATA_DIR");
  const fs::path image =
      fs::path(env && *env ? env : FPX_DATA_DIR) / "maps/grupp_maps/dummy_map.png";
  if (!fs::exists(image)) {
    state.SkipWithError("shared data not found (set FPX_DATA_DIR)");
    return;
  }
  fpx::floorplan::ImportConfig config;
  config.image_resolution_m = 0.025;
  std::size_t vertices = 0;
  for (auto _ : state) {
    const fpx::floorplan::Plan plan = fpx::floorplan::import_plan(image.string(), config);
    vertices = fpx::geometry::vertex_count(plan.free);
  }
  state.counters["vertices"] = double(vertices);
}
BENCHMARK(BM_ImportRealLargeImage)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
