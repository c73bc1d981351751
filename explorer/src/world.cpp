#include "fpx/explorer/world.hpp"

#include <random>

#include "fpx/floorplan/extrude.hpp"

namespace fpx::explorer {

World::World(floorplan::EnvironmentPlan environment, const WorldConfig& config,
             std::uint64_t landmark_seed)
    : environment_(std::move(environment)), landmark_seed_(landmark_seed) {
  mesh_ = floorplan::extrude(environment_.plan, environment_.environment.world);
  scene_ = std::make_unique<render::Scene>(mesh_, config.scene);
  std::mt19937_64 rng(landmark_seed);
  landmarks_ = std::make_unique<LandmarkGrid>(sample_landmarks(mesh_, config.landmarks, rng),
                                              config.landmark_grid_cell_m);
  start_ = floorplan::start_pose(environment_.environment, environment_.plan);
  bounds_ = floorplan::flight_bounds(environment_.environment, environment_.plan);
}

}  // namespace fpx::explorer
