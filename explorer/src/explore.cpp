#include "fpx/explorer/explore.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>

#include "fpx/coverage/route.hpp"
#include "fpx/explorer/planning/fuel_planner.hpp"
#include "fpx/explorer/sim/observed_area.hpp"
#include "fpx/explorer/sim/ordered_worker.hpp"
#include "fpx/explorer/sim/pose_graph.hpp"

namespace fpx::explorer {

namespace {

Waypoint as_waypoint(const geometry::SE3& T) {
  return {T.translation, yaw_of(T.rotation_matrix())};
}

// The oracle reference of dap / dap-tsp: the true pose.
class TruePose final : public ReferencePose {
 public:
  explicit TruePose(const FlightSimulator& sim) : sim_(&sim) {}
  Waypoint now() const override { return as_waypoint(sim_->true_pose()); }
  bool is_oracle() const override { return true; }

 private:
  const FlightSimulator* sim_;
};

// The planner's model of its VIO: the white drift as the estimator believes
// it (the bias and the scale error it does not model).
DriftModel believed_drift(const OdometryConfig& odometry) {
  const DriftConfig& d = odometry.drift;
  const double share = d.believed_noise_share;
  DriftModel m;
  m.sigma_position_per_sqrt_m = share * d.sigma_position_per_sqrt_m;
  m.sigma_position_per_sqrt_rad = share * d.sigma_position_per_sqrt_rad;
  m.sigma_yaw_per_sqrt_m = share * d.sigma_yaw_per_sqrt_m;
  m.sigma_yaw_per_sqrt_rad = share * d.sigma_yaw_per_sqrt_rad;
  m.few_landmarks_gain = d.few_landmarks_gain;
  return m;
}

// The built-in tree planners behind the framework interface. With a
// floor-plan reference (dafp), the reference learns the agent's pose before
// every move it plans; with an uncertainty model (uap), the model learns the
// SLAM state.
class TreePlanner final : public ExplorationPlanner {
 public:
  TreePlanner(const PlannerConfig& config, std::uint64_t seed,
              std::shared_ptr<const ReferencePose> reference,
              std::optional<coverage::TourFollower> tour, const ObstacleMemory* obstacles,
              std::shared_ptr<FloorPlanReference> floorplan_reference)
      : uncertainty_(uses_uncertainty(config) ? std::make_unique<UncertaintyModel>(
                                                    config.uncertainty, config.drift_model)
                                              : nullptr),
        planner_(config, seed, std::move(reference), std::move(tour), obstacles,
                 uncertainty_.get()),
        floorplan_reference_(std::move(floorplan_reference)) {}

  void think(AgentView& view) override {
    // The drift cost compares the estimate with the reference at one instant.
    if (floorplan_reference_) floorplan_reference_->set_pose(view.T_O_B(), view.T_W_B());
    if (uncertainty_) {
      refresh_uncertainty(view);
      uncertainty_->observe_tracking(view.estimate().position, view.tracked_landmarks());
    }
    planner_.expand(view.map(), view.estimate(), planner_.config().tree.expansions_per_s);
  }
  Waypoint next(AgentView& view, std::optional<double> max_segment_m) override {
    if (floorplan_reference_) floorplan_reference_->set_pose(view.T_O_B(), view.T_W_B());
    if (uncertainty_) refresh_uncertainty(view);
    return planner_.next(view.map(), view.estimate(), max_segment_m);
  }
  bool segment_clear(AgentView& view, const Eigen::Vector3d& a, const Eigen::Vector3d& b) override {
    return planner_.segment_clear(view.map(), a, b);
  }
  void apply_correction(const geometry::SE3& C) override {
    planner_.apply_correction(C);
    corrected_ = true;
  }
  PlannerStats stats() const override { return planner_.stats(); }

 private:
  // The model is rebuilt every refresh_keyframes keyframes and after a correction.
  void refresh_uncertainty(AgentView& view) {
    const std::size_t keyframes = view.keyframe_count();
    const auto every = static_cast<std::size_t>(planner_.config().uncertainty.refresh_keyframes);
    if (!corrected_ && keyframes < uncertainty_->keyframes() + every) return;
    uncertainty_->update(view.slam_snapshot());
    corrected_ = false;
  }

  std::unique_ptr<UncertaintyModel> uncertainty_;  // before planner_, which keeps a pointer
  Planner planner_;
  std::shared_ptr<FloorPlanReference> floorplan_reference_;
  bool corrected_ = false;
};

// Times the planner it wraps (wall clock).
class TimedPlanner final : public ExplorationPlanner {
 public:
  explicit TimedPlanner(ExplorationPlanner& inner) : inner_(&inner) {}
  void think(AgentView& view) override {
    const auto start = Clock::now();
    inner_->think(view);
    timing_.think_wall_s += seconds_since(start);
  }
  Waypoint next(AgentView& view, std::optional<double> max_segment_m) override {
    const auto start = Clock::now();
    const Waypoint w = inner_->next(view, max_segment_m);
    timing_.next_wall_s += seconds_since(start);
    ++timing_.decisions;
    return w;
  }
  bool segment_clear(AgentView& view, const Eigen::Vector3d& a, const Eigen::Vector3d& b) override {
    return inner_->segment_clear(view, a, b);
  }
  std::optional<Waypoint> next_ahead(AgentView& view) override {
    const auto start = Clock::now();
    const std::optional<Waypoint> w = inner_->next_ahead(view);
    timing_.next_wall_s += seconds_since(start);
    if (w) ++timing_.decisions;
    return w;
  }
  std::vector<Waypoint> legs_ahead(AgentView& view, const Waypoint& from,
                                   std::size_t max_legs) override {
    const auto start = Clock::now();
    std::vector<Waypoint> legs = inner_->legs_ahead(view, from, max_legs);
    timing_.next_wall_s += seconds_since(start);
    return legs;
  }
  void apply_correction(const geometry::SE3& C) override { inner_->apply_correction(C); }
  PlannerStats stats() const override { return inner_->stats(); }
  const PlannerTiming& timing() const { return timing_; }

 private:
  using Clock = std::chrono::steady_clock;
  static double seconds_since(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
  }
  ExplorationPlanner* inner_;
  PlannerTiming timing_;
};

// The floor-plan tour of dap-tsp / dafp-tsp: viewpoints that see every wall
// with the 90 deg camera, in TSP order from the start.
std::optional<coverage::TourFollower> floorplan_tour(const World& world) {
  coverage::RouteConfig route_config;
  route_config.sensor.fov_rad = std::numbers::pi / 2.0;
  route_config.sensor.range_m = 5.0;
  route_config.coverage_step_m = 0.0;
  const coverage::RouteResult route =
      coverage::plan_visibility_route(world.plan(), world.start().position.head<2>(), route_config);
  std::vector<geometry::Point2> vertices;
  for (const auto& v : route.viewpoints)
    if (vertices.empty() || (vertices.back() - v.position).norm() > 1e-9)
      vertices.push_back(v.position);
  if (vertices.empty()) return std::nullopt;
  return coverage::TourFollower(std::move(vertices));
}

// One run: the simulator, the observed-area bookkeeping and the loop that
// lets `planner` think once per simulated second and the executor fly its moves.
class Run {
 public:
  Run(const World& world, const ExploreConfig& config, std::uint64_t seed)
      : config_(config),
        sim_(world, config.simulation, seed, {world.start().position, world.start().yaw_rad}),
        observed_(world.plan(), config.observed_cell_m),
        observing_(config.simulation.mapping.background_insertion) {
    sim_.clear_start({0.6, 0.6, 0.6});
    // The evaluation's raster of the true views, kept on a worker: nothing
    // but the once-per-second coverage sample reads it.
    sim_.set_scan_observer([this](const geometry::SE3& T_W_C, const render::DepthImage& image,
                                  const render::DepthCamera& camera) {
      observing_.submit(
          [this, T_W_C, image, &camera] { observed_.add_scan(T_W_C, image, camera); });
    });
  }

  FlightSimulator& sim() { return sim_; }
  ExploreResult& result() { return result_; }
  // Floor-plan-aided SLAM: a fix to add to the pose graph after this tick.
  void set_pending_fix(const Waypoint& fix) { pending_fix_ = fix; }

  ExploreResult fly(ExplorationPlanner& planner, const ExploreProgress& progress);

 private:
  // The coverage of the true views so far, sampled on the raster's worker
  // after the views queued before it: the simulation never waits for it.
  void sample_coverage() {
    observing_.submit([this] {
      result_.observed_fraction.push_back(observed_.fraction());
      result_.observed_wall_fraction.push_back(observed_.wall_fraction());
      latest_fraction_.store(result_.observed_fraction.back());
    });
  }

  const ExploreConfig& config_;
  FlightSimulator sim_;
  ObservedArea observed_;
  ExploreResult result_;
  std::optional<Waypoint> pending_fix_;
  std::atomic<double> latest_fraction_ = 0.0;  // the newest sample, for progress displays
  OrderedWorker observing_;                    // last: its jobs stop before the members they use go
};

ExploreResult Run::fly(ExplorationPlanner& inner, const ExploreProgress& progress) {
  TimedPlanner planner(inner);
  AgentView view(sim_);
  MoveExecutor executor(config_.executor);
  geometry::SE3 T_W_O = sim_.odometry().correction();
  const auto per_second = static_cast<std::int64_t>(std::llround(1.0 / sim_.config().dt));
  const auto end = static_cast<std::int64_t>(std::llround(config_.duration_s / sim_.config().dt));
  bool holding = false;  // the agent detected its divergence and braked
  sample_coverage();
  while (sim_.ticks() < end) {
    if (sim_.ticks() % per_second == 0) planner.think(view);  // one simulated second's budget
    // A diverged estimator (the agent knows: its tracking is lost) makes the
    // agent brake and hold its position for the rest of the run, as a real
    // MAV would rather than fly on a pose it cannot trust.
    if (!sim_.odometry().divergence_detected()) {
      if (sim_.idle())
        executor.step(sim_, view, planner);
      else
        executor.monitor(sim_, view, planner);  // a fly-through path in flight
    } else if (!holding) {
      sim_.brake();  // a fly-through path in flight; a rest-to-rest move ends as planned
      holding = true;
    }
    sim_.tick();
    if (pending_fix_) {
      sim_.add_floorplan_fix(*pending_fix_);
      pending_fix_.reset();
    }
    if (const geometry::SE3& now = sim_.odometry().correction();
        now.translation != T_W_O.translation || now.rotation.coeffs() != T_W_O.rotation.coeffs()) {
      const geometry::SE3 C = now * T_W_O.inverse();  // a loop closure moved the estimate
      planner.apply_correction(C);
      executor.apply_correction(C);
      T_W_O = now;
    }
    if (sim_.ticks() % per_second == 0) {
      sample_coverage();
      // The newest sample the worker has taken (this second's or an earlier one).
      if (progress) progress(sim_.time(), latest_fraction_.load());
    }
  }
  observing_.drain();
  result_.planner = planner.stats();
  result_.timing = planner.timing();
  result_.executor = executor.stats();
  result_.simulation = sim_.finish();
  return std::move(result_);
}

// FUEL, its time model the simulator's limits.
ExploreResult explore_fuel(const World& world, const ExploreConfig& config, std::uint64_t seed,
                           const ExploreProgress& progress) {
  const FuelConfig& fuel = config.planner.fuel;
  FuelPlanner planner(fuel, config.simulation.kinematics);
  ExploreConfig flight = config;
  // Its recovery needs the kept scans; without --map-reintegration the map is
  // rebuilt only when it asks.
  MapReintegrationConfig& reintegration = flight.simulation.mapping.reintegration;
  if (fuel.rebuild_map_when_stuck && !reintegration.enabled) {
    reintegration.enabled = true;
    reintegration.automatic = false;
  }
  flight.simulation.mapping.voxels =
      with_map_fusion(flight.simulation.mapping.voxels, fuel.map_fusion);
  if (fuel.fly_through_corners)
    flight.executor = with_continuous_flight(
        config.executor,
        {fuel.corner_deviation_max_m, fuel.plan_ahead_m, fuel.blind_corner_speed_mps,
         fuel.tracking_dip_fly_on_m, static_cast<std::size_t>(fuel.fly_through_min_landmarks),
         fuel.single_legs_as_paths});
  Run run(world, flight, seed);
  return run.fly(planner, progress);
}

}  // namespace

ExploreResult explore(const World& world, const ExploreConfig& config, std::uint64_t seed,
                      ExplorationPlanner& planner, const ExploreProgress& progress) {
  Run run(world, config, seed);
  return run.fly(planner, progress);
}

ExploreResult explore(const World& world, const ExploreConfig& config, std::uint64_t seed,
                      const ExploreProgress& progress) {
  if (config.planner.kind == PlannerKind::kFuel) return explore_fuel(world, config, seed, progress);
  Run run(world, config, seed);
  FlightSimulator& sim = run.sim();
  std::shared_ptr<const ReferencePose> reference;
  std::shared_ptr<FloorPlanReference> floorplan_reference;
  // Only the seed's drift costs read a reference pose (uap reads none).
  if (reads_reference(config.planner)) {
    if (config.planner.cost.reference == ReferenceKind::kFloorPlan) {
      floorplan_reference = std::make_shared<FloorPlanReference>(world.plan());
      reference = floorplan_reference;
      sim.set_agent_scan_observer([&](double t, const geometry::SE3& T_W_C_est,
                                      const render::DepthImage& image,
                                      const render::DepthCamera& camera) {
        const geometry::SE3 T_W_B_est = sim.estimate();
        const geometry::SE3& T_O_B = sim.odometry().odometry_pose();
        if (floorplan_reference->add_scan(T_O_B, T_W_B_est, sim.config().mapping.camera.T_B_C,
                                          image, camera) &&
            config.simulation.odometry.floorplan_fix.enabled)
          run.set_pending_fix(floorplan_reference->corrected(T_O_B, T_W_B_est.translation.z()));
        // Evaluation bookkeeping: the reference next to the truth.
        ExploreResult& result = run.result();
        result.floorplan_estimate.push_back(t,
                                            floorplan_reference->corrected_pose(T_O_B, T_W_B_est));
        result.floorplan_odometry.push_back(t, T_W_B_est);
        result.floorplan_truth.push_back(t, sim.true_pose());
      });
    } else {
      reference = std::make_shared<TruePose>(sim);
    }
  }
  std::optional<coverage::TourFollower> tour;
  if (config.planner.cost.kind == CostKind::kTourDistance ||
      config.planner.cost.kind == CostKind::kTourUncertainty)
    tour = floorplan_tour(world);
  // The planner's time cost models this executor (with enough landmarks).
  PlannerConfig planner_config = config.planner;
  planner_config.executor_model.turn_free_half_angle_rad = config.executor.flight_cone_rad();
  planner_config.executor_model.straight_move_max_m = config.executor.face_the_move
                                                          ? config.executor.turn_min_distance_m
                                                          : std::numeric_limits<double>::infinity();
  planner_config.drift_model = believed_drift(config.simulation.odometry);
  TreePlanner planner(planner_config, seed ^ 0x9E3779B97F4A7C15ULL, reference, std::move(tour),
                      &sim.obstacles(), floorplan_reference);
  ExploreResult result = run.fly(planner, progress);
  if (floorplan_reference) result.floorplan_stats = floorplan_reference->stats();
  return result;
}

}  // namespace fpx::explorer
