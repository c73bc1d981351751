#include "fpx/explorer/world.hpp"

#include <random>

#include "fpx/floorplan/extrude.hpp"
#include "fpx/geometry/portable_random.hpp"

namespace fpx::explorer {

World::World(floorplan::EnvironmentPlan environment, const WorldConfig& config,
             std::uint64_t landmark_seed)
    : environment_(std::move(environment)), landmark_seed_(landmark_seed) {
  mesh_ = floorplan::extrude(environment_.plan, environment_.environment.world);
  scene_ = std::make_unique<render::Scene>(mesh_, config.scene);
  std::mt19937_64 rng(landmark_seed);
  std::vector<Landmark> landmarks = sample_landmarks(mesh_, config.landmarks, rng);
  // Words from a stream of their own: the positions stay those of a world without.
  std::uint64_t words_seed = landmark_seed ^ 0xA5A5A5A55A5A5A5AULL;
  std::mt19937_64 words_rng(geometry::splitmix64(words_seed));
  assign_words(landmarks, config.appearance, words_rng);
  add_wallpaper(mesh_, config.appearance, landmarks);
  landmarks_ = std::make_unique<LandmarkGrid>(std::move(landmarks), config.landmark_grid_cell_m);
  start_ = floorplan::start_pose(environment_.environment, environment_.plan);
  bounds_ = floorplan::flight_bounds(environment_.environment, environment_.plan);
}

}  // namespace fpx::explorer
