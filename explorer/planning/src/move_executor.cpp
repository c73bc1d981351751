#include "fpx/explorer/planning/move_executor.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "fpx/explorer/sim/simulation.hpp"

namespace fpx::explorer {

void MoveExecutor::step(FlightSimulator& sim, AgentView& view, ExplorationPlanner& planner) {
  const Waypoint agent = view.estimate();
  switch (phase_) {
    case Phase::kPlan:
      plan(sim, view, planner);
      break;
    case Phase::kTurned:
      // Hover until a depth image from the turned pose is in the map: the
      // one of this tick if images fall on it, else the next one.
      look_until_ = static_cast<double>(sim.next_scan_tick()) * sim.config().dt;
      phase_ = Phase::kLooking;
      break;
    case Phase::kLooking:
      if (sim.time() + 1e-9 < look_until_) break;  // hover until a new depth image is in
      if (planner.segment_clear(view, agent.position, goal_.position)) {
        fly(sim, view, planner, heading_);
        phase_ = Phase::kFlying;
      } else {
        phase_ = Phase::kPlan;  // what the camera sees now blocks it: plan again
      }
      break;
    case Phase::kFlying:
      path_.clear();
      if (config_.turn_to_view_yaw)
        sim.command({agent.position, goal_.yaw});  // the view the node was chosen for
      phase_ = Phase::kPlan;
      break;
  }
}

void MoveExecutor::monitor(FlightSimulator& sim, AgentView& view, ExplorationPlanner& planner) {
  if (path_.empty() || braking_ || sim.next_scan_tick() != sim.ticks()) return;
  const std::optional<std::size_t> leg = sim.path_leg();
  if (!leg) return;
  Eigen::Vector3d from = view.estimate().position;
  for (std::size_t j = *leg; j < std::min(path_.size(), *leg + 2); ++j) {
    if (!planner.segment_clear(view, from, path_[j].position)) {
      sim.brake();
      braking_ = true;
      phase_ = Phase::kPlan;  // at rest: plan again from there
      return;
    }
    from = path_[j].position;
  }
}

void MoveExecutor::plan(FlightSimulator& sim, AgentView& view, ExplorationPlanner& planner) {
  path_.clear();
  braking_ = false;
  const Waypoint agent = view.estimate();
  // A well-tracked move may be long, short and unfaced, and may yaw on the way.
  const bool well_tracked = view.tracked_landmarks() >= config_.well_tracked_min_landmarks;
  well_tracked_ = well_tracked;
  goal_ = planner.next(
      view, well_tracked ? std::nullopt : std::optional(config_.max_segment_few_landmarks_m));
  const Eigen::Vector2d move = (goal_.position - agent.position).head<2>();
  const double unfaced_max_m =
      well_tracked ? config_.turn_min_distance_m : config_.turn_min_distance_few_landmarks_m;
  // This move's flight cone: none while the VIO tracks few landmarks.
  const double flight_cone = well_tracked ? config_.flight_cone_rad() : 0.0;
  flight_cone_ = flight_cone;
  if (!config_.face_the_move || move.norm() <= unfaced_max_m) {
    // Short moves fly unfaced; a path then turns to the view at its end.
    if (fly(sim, view, planner, goal_.yaw)) phase_ = Phase::kFlying;
    return;
  }
  const double move_heading = std::atan2(move.y(), move.x());
  const double cone = config_.look_ahead_half_angle_rad;
  const double off = std::remainder(agent.yaw - move_heading, 2.0 * std::numbers::pi);
  // Fly towards the node's view yaw as far as the flight cone allows:
  // yaw_fly = heading + clamp(wrap(yaw_goal - heading), -cone, cone).
  const double to_view = std::remainder(goal_.yaw - move_heading, 2.0 * std::numbers::pi);
  heading_ = move_heading + std::clamp(to_view, -flight_cone, flight_cone);
  if (std::abs(off) <= cone) {
    // The camera already looks along the move: check it, then fly.
    phase_ = Phase::kLooking;
    look_until_ = sim.time();
    return;
  }
  // Turn until the move lies on the flight cone's near edge.
  sim.command({agent.position, move_heading + std::copysign(flight_cone, off)});
  phase_ = Phase::kTurned;
}

bool MoveExecutor::fly(FlightSimulator& sim, AgentView& view, ExplorationPlanner& planner,
                       double yaw) {
  if (config_.fly_through_corners && well_tracked_ && config_.fly_through_max_legs >= 2) {
    std::vector<Waypoint> path{goal_};
    const std::vector<Waypoint> ahead =
        planner.legs_ahead(view, goal_, config_.fly_through_max_legs - 1);
    if (!ahead.empty()) {
      path.insert(path.end(), ahead.begin(), ahead.end());
      sim.command_path(path, config_.corners, flight_cone_);
      path_ = path;
      goal_ = path.back();  // its view yaw is turned to at the end
      return true;
    }
  }
  sim.command({goal_.position, yaw});
  return false;
}

}  // namespace fpx::explorer
