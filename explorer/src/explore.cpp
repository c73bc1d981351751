#include "fpx/explorer/explore.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "fpx/coverage/route.hpp"
#include "fpx/explorer/observed_area.hpp"
#include "fpx/explorer/pose_graph.hpp"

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

}  // namespace

ExploreResult explore(const World& world, const ExploreConfig& config, std::uint64_t seed,
                      const ExploreProgress& progress) {
  const floorplan::StartPose& s = world.start();
  FlightSimulator sim(world, config.simulation, seed, {s.position, s.yaw_rad});
  sim.clear_start({0.6, 0.6, 0.6});
  ObservedArea observed(world.plan(), config.observed_cell_m);
  sim.set_scan_observer(
      [&](const geometry::SE3& T_W_C, const render::DepthImage& image,
          const render::DepthCamera& camera) { observed.add_scan(T_W_C, image, camera); });
  ExploreResult result;
  std::shared_ptr<const ReferencePose> reference;
  std::shared_ptr<FloorPlanReference> floorplan_reference;
  std::optional<Waypoint> pending_fix;  // floor-plan-aided SLAM: applied after the tick
  std::optional<coverage::TourFollower> tour;
  if (config.planner.cost != CostKind::kTime) {
    if (config.planner.reference == ReferenceKind::kFloorPlan) {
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
          pending_fix = floorplan_reference->corrected(T_O_B, T_W_B_est.translation.z());
        // Evaluation bookkeeping: the reference next to the truth.
        result.floorplan_estimate.push_back(t,
                                            floorplan_reference->corrected_pose(T_O_B, T_W_B_est));
        result.floorplan_odometry.push_back(t, T_W_B_est);
        result.floorplan_truth.push_back(t, sim.true_pose());
      });
    } else {
      reference = std::make_shared<TruePose>(sim);
    }
  }
  if (config.planner.cost == CostKind::kTourDistance) {
    // The floor-plan tour (coverage issue): viewpoints that see every wall
    // with the 90 deg camera, in TSP order from the start.
    coverage::RouteConfig route_config;
    route_config.sensor.fov_rad = std::numbers::pi / 2.0;
    route_config.sensor.range_m = 5.0;
    route_config.coverage_step_m = 0.0;
    const coverage::RouteResult route =
        coverage::plan_visibility_route(world.plan(), s.position.head<2>(), route_config);
    std::vector<geometry::Point2> vertices;
    for (const auto& v : route.viewpoints)
      if (vertices.empty() || (vertices.back() - v.position).norm() > 1e-9)
        vertices.push_back(v.position);
    if (!vertices.empty()) tour.emplace(std::move(vertices));
  }
  // How far off the move the camera may point during a flight: the
  // look-ahead cone when yawing while flying, else none (face the move).
  const double planned_flight_cone =
      config.yaw_while_flying ? config.look_ahead_half_angle_rad : 0.0;
  // The planner's time cost models this executor (with enough landmarks).
  PlannerConfig planner_config = config.planner;
  planner_config.turn_free_half_angle_rad = planned_flight_cone;
  planner_config.straight_move_max_m =
      config.face_the_move ? config.turn_min_distance_m : std::numeric_limits<double>::infinity();
  Planner planner(planner_config, seed ^ 0x9E3779B97F4A7C15ULL, reference, std::move(tour),
                  &sim.obstacles());
  geometry::SE3 T_W_O = sim.odometry().correction();

  // The executor of the planner's moves (see ExploreConfig::face_the_move).
  enum class Phase { kPlan, kTurned, kLooking, kFlying };
  Phase phase = Phase::kPlan;
  Waypoint goal;
  double heading = 0.0, look_until = 0.0;
  const double dt = sim.config().dt;
  const auto per_second = static_cast<std::int64_t>(std::llround(1.0 / dt));
  const auto end = static_cast<std::int64_t>(std::llround(config.duration_s / dt));
  result.observed_fraction.push_back(observed.fraction());
  result.observed_wall_fraction.push_back(observed.wall_fraction());
  while (sim.ticks() < end) {
    if (sim.ticks() % per_second == 0) {
      // The planning budget of one simulated second.
      planner.expand(sim.map(), as_waypoint(sim.estimate()), config.planner.expansions_per_s);
    }
    // A diverged estimator (the agent knows: its tracking is lost) makes the
    // agent hold its position for the rest of the run, as a real MAV would
    // rather than fly on a pose it cannot trust.
    if (sim.idle() && !sim.odometry().divergence_detected()) {
      const Waypoint agent = as_waypoint(sim.estimate());
      switch (phase) {
        case Phase::kPlan: {
          if (floorplan_reference)
            floorplan_reference->set_pose(sim.odometry().odometry_pose(), sim.estimate());
          // A well-tracked move may be long, short and unfaced, and may yaw on the way.
          const bool well_tracked =
              sim.odometry().tracked_landmarks() >= config.well_tracked_min_landmarks;
          goal = planner.next(
              sim.map(), agent,
              well_tracked ? std::nullopt : std::optional(config.max_segment_few_landmarks_m));
          const Eigen::Vector2d move = (goal.position - agent.position).head<2>();
          const double unfaced_max_m =
              well_tracked ? config.turn_min_distance_m : config.turn_min_distance_few_landmarks_m;
          if (!config.face_the_move || move.norm() <= unfaced_max_m) {
            sim.command(goal);
            break;
          }
          const double move_heading = std::atan2(move.y(), move.x());
          // This move's flight cone: none while the VIO tracks few landmarks.
          const double flight_cone = well_tracked ? planned_flight_cone : 0.0;
          const double cone = config.look_ahead_half_angle_rad;
          const double off = std::remainder(agent.yaw - move_heading, 2.0 * std::numbers::pi);
          // Fly towards the node's view yaw as far as the flight cone allows:
          // yaw_fly = heading + clamp(wrap(yaw_goal - heading), -cone, cone).
          const double to_view = std::remainder(goal.yaw - move_heading, 2.0 * std::numbers::pi);
          heading = move_heading + std::clamp(to_view, -flight_cone, flight_cone);
          if (std::abs(off) <= cone) {
            // The camera already looks along the move: check it, then fly.
            phase = Phase::kLooking;
            look_until = sim.time();
            break;
          }
          // Turn until the move lies on the flight cone's near edge.
          sim.command({agent.position, move_heading + std::copysign(flight_cone, off)});
          phase = Phase::kTurned;
          break;
        }
        case Phase::kTurned: {
          // Hover until a depth image from the turned pose is in the map: the
          // one of this tick if images fall on it, else the next one.
          look_until = static_cast<double>(sim.next_scan_tick()) * dt;
          phase = Phase::kLooking;
          break;
        }
        case Phase::kLooking:
          if (sim.time() + 1e-9 < look_until) break;  // hover until a new depth image is in
          if (planner.segment_clear(sim.map(), agent.position, goal.position)) {
            sim.command({goal.position, heading});
            phase = Phase::kFlying;
          } else {
            phase = Phase::kPlan;  // what the camera sees now blocks it: plan again
          }
          break;
        case Phase::kFlying:
          if (config.turn_to_view_yaw)
            sim.command({agent.position, goal.yaw});  // the view the node was chosen for
          phase = Phase::kPlan;
          break;
      }
    }
    sim.tick();
    if (pending_fix) {
      sim.add_floorplan_fix(*pending_fix);
      pending_fix.reset();
    }
    if (const geometry::SE3& now = sim.odometry().correction();
        now.translation != T_W_O.translation || now.rotation.coeffs() != T_W_O.rotation.coeffs()) {
      planner.apply_correction(now * T_W_O.inverse());  // a loop closure moved the estimate
      T_W_O = now;
    }
    if (sim.ticks() % per_second == 0) {
      result.observed_fraction.push_back(observed.fraction());
      result.observed_wall_fraction.push_back(observed.wall_fraction());
      if (progress) progress(sim.time(), observed.fraction());
    }
  }
  result.planner = planner.stats();
  if (floorplan_reference) result.floorplan_stats = floorplan_reference->stats();
  result.simulation = sim.finish();
  return result;
}

}  // namespace fpx::explorer
