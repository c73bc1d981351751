#include "fpx/explorer/sim/world.hpp"

#include <random>
#include <stdexcept>

#include "fpx/floorplan/true_world.hpp"
#include "fpx/geometry/portable_random.hpp"

namespace fpx::explorer {

World::World(floorplan::EnvironmentPlan environment, const WorldConfig& config,
             std::uint64_t landmark_seed)
    : environment_(std::move(environment)), landmark_seed_(landmark_seed) {
  floorplan::TrueWorldModel truth = floorplan::build_true_world(
      environment_, landmark_seed, config.truth == TrueWorld::kEnvironment);
  mesh_ = std::move(truth.mesh);
  true_plan_ = std::move(truth.plan);
  world_is_plan_ = truth.is_plan;
  scene_ = std::make_unique<render::Scene>(mesh_, config.scene);
  std::mt19937_64 rng(landmark_seed);
  std::vector<Landmark> landmarks = sample_landmarks(mesh_, config.landmarks, rng);
  // Words from a stream of their own: the positions stay those of a world without.
  std::uint64_t words_seed = landmark_seed ^ 0xA5A5A5A55A5A5A5AULL;
  std::mt19937_64 words_rng(geometry::splitmix64(words_seed));
  assign_words(landmarks, config.appearance, words_rng);
  add_wallpaper(mesh_, config.appearance, landmarks);
  landmarks_ = std::make_unique<LandmarkGrid>(std::move(landmarks), config.landmark_grid_cell_m);
  // The start and the flight bounds are the plan's: they are what the
  // mission is given.
  start_ = floorplan::start_pose(environment_.environment, environment_.plan);
  bounds_ = floorplan::flight_bounds(environment_.environment, environment_.plan);
}

const floorplan::Plan& World::true_plan() const {
  if (!true_plan_) throw std::logic_error("World::true_plan: the true world is a mesh, not a plan");
  return *true_plan_;
}

}  // namespace fpx::explorer
