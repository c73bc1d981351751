#include "fpx/explorer/explore.hpp"

#include <cmath>

#include "fpx/explorer/observed_area.hpp"
#include "fpx/explorer/pose_graph.hpp"

namespace fpx::explorer {

namespace {

Waypoint as_waypoint(const geometry::SE3& T) { return {T.translation, yaw_of(T.rotation_matrix())}; }

// The oracle reference of dap / dap-tsp: the true pose.
class TruePose final : public ReferencePose {
 public:
  explicit TruePose(const FlightSimulator& sim) : sim_(&sim) {}
  Waypoint now() const override { return as_waypoint(sim_->true_pose()); }
  bool is_oracle() const override { return true; }

 private:
  const FlightSimulator* sim_;
};

}  // namespace

ExploreResult explore(const World& world, const ExploreConfig& config, std::uint64_t seed,
                      const ExploreProgress& progress) {
  const floorplan::StartPose& s = world.start();
  FlightSimulator sim(world, config.simulation, seed, {s.position, s.yaw_rad});
  sim.clear_start({0.6, 0.6, 0.6});
  ObservedArea observed(world.plan(), config.observed_cell_m);
  sim.set_scan_observer([&](const geometry::SE3& T_W_C, const render::DepthImage& image,
                            const render::DepthCamera& camera) {
    observed.add_scan(T_W_C, image, camera);
  });
  std::shared_ptr<const ReferencePose> reference;
  if (config.planner.cost == CostKind::kDrift) reference = std::make_shared<TruePose>(sim);
  Planner planner(config.planner, seed ^ 0x9E3779B97F4A7C15ULL, reference);

  ExploreResult result;
  const double dt = sim.config().dt;
  const auto per_second = static_cast<std::int64_t>(std::llround(1.0 / dt));
  const auto end = static_cast<std::int64_t>(std::llround(config.duration_s / dt));
  result.observed_fraction.push_back(observed.fraction());
  while (sim.ticks() < end) {
    if (sim.ticks() % per_second == 0) {
      // The planning budget of one simulated second.
      planner.expand(sim.map(), as_waypoint(sim.estimate()), config.planner.expansions_per_s);
    }
    if (sim.idle()) sim.command(planner.next(sim.map(), as_waypoint(sim.estimate())));
    sim.tick();
    if (sim.ticks() % per_second == 0) {
      result.observed_fraction.push_back(observed.fraction());
      if (progress) progress(sim.time(), observed.fraction());
    }
  }
  result.planner = planner.stats();
  result.simulation = sim.finish();
  return result;
}

}  // namespace fpx::explorer
