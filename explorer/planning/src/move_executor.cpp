#include "fpx/explorer/planning/move_executor.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "fpx/explorer/sim/simulation.hpp"

namespace fpx::explorer {

MoveExecutorConfig with_continuous_flight(MoveExecutorConfig config,
                                          const ContinuousFlightConfig& flight) {
  config.fly_through_corners = true;
  config.corners.corner_deviation_max_m = flight.corner_deviation_max_m;
  config.corners.blind_corner_speed_mps = flight.blind_corner_speed_mps;
  config.plan_ahead_m = flight.plan_ahead_m;
  config.tracking_dip_fly_on_m = flight.tracking_dip_fly_on_m;
  config.fly_through_min_landmarks = flight.fly_through_min_landmarks;
  config.single_legs_as_paths = flight.single_legs_as_paths;
  return config;
}

namespace {

// The distance to stand still from v_max at a_max: v_max^2 / (2 a_max) [m].
double braking_distance_m(const KinematicsConfig& k) { return k.v_max * k.v_max / (2.0 * k.a_max); }

// The unit direction a path flies on in at its end, its last leg's; zero
// without one (a path in flight has two waypoints or more: fly(), extensions).
Eigen::Vector3d last_leg_direction(const std::vector<Waypoint>& path) {
  if (path.size() < 2) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d leg = path.back().position - path[path.size() - 2].position;
  return leg.norm() > 1e-9 ? Eigen::Vector3d(leg.normalized()) : Eigen::Vector3d::Zero();
}

}  // namespace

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
        ++stats_.refused_after_turn;
        pending_.clear();
        phase_ = Phase::kPlan;  // what the camera sees now blocks it: plan again
      }
      break;
    case Phase::kFlying:
      count_arrival();
      path_.clear();
      if (config_.turn_to_view_yaw)
        sim.command({agent.position, goal_.yaw});  // the view the node was chosen for
      phase_ = Phase::kPlan;
      break;
  }
}

void MoveExecutor::monitor(FlightSimulator& sim, AgentView& view, ExplorationPlanner& planner) {
  if (path_.empty() || braking_) return;
  if (!tracking_allows_flying_on(sim, view)) {
    ++stats_.tracking_brakes;
    brake_and_replan(sim);  // go on with the careful moves of a poorly tracked agent
    return;
  }
  plan_ahead(sim, view, planner);  // may extend the path: its legs are counted anew
  const std::optional<std::size_t> leg = sim.path_leg();
  if (!leg) return;
  if (sim.next_scan_tick() == sim.ticks()) {
    // The leg in flight, the next, and every leg that starts within the
    // distance the MAV may cover before it stands still if the next image
    // blocks it: h = v_max / rate + v_max^2 / (2 a_max) along the path. Legs
    // of a few decimetres put that several legs ahead.
    const KinematicsConfig& k = sim.config().kinematics;
    const double horizon_m = k.v_max / sim.config().mapping.rate_hz + braking_distance_m(k);
    Eigen::Vector3d from = view.estimate().position;
    double ahead_m = 0.0;  // along the path to the start of leg j
    for (std::size_t j = *leg; j < path_.size(); ++j) {
      if (j >= *leg + 2 && ahead_m > horizon_m) break;
      if (!planner.segment_clear(view, from, path_[j].position)) {
        ++stats_.blocked_brakes;
        brake_and_replan(sim);  // at rest: plan again from there
        return;
      }
      ahead_m += (path_[j].position - from).norm();
      from = path_[j].position;
    }
  }
}

bool MoveExecutor::tracking_allows_flying_on(const FlightSimulator& sim, const AgentView& view) {
  if (view.tracked_landmarks() >= config_.fly_through_min_landmarks) {
    dip_.reset();
    return true;
  }
  // Nearly blind on the way: stop now, or a little further on within the
  // leg (the drift it adds grows with the distance).
  const std::optional<std::size_t> leg = sim.path_leg();
  const Eigen::Vector3d at = view.estimate().position;
  if (config_.tracking_dip_fly_on_m > 0.0 && leg && !dip_) dip_ = TrackingDip{*leg, at};
  return dip_ && leg == dip_->leg && (at - dip_->p_W_start).norm() <= config_.tracking_dip_fly_on_m;
}

void MoveExecutor::brake_and_replan(FlightSimulator& sim) {
  sim.brake();
  braking_ = true;
  pending_.clear();
  phase_ = Phase::kPlan;
}

void MoveExecutor::count_arrival() {
  if (path_.size() == 1 && pending_.empty())
    ++stats_.rest_to_rest_moves;  // a one-leg path never extended: a single leg, flown as one
  else if (!path_.empty())
    ++(pending_.empty() ? stats_.paths_ended : stats_.paths_ended_before_planned_move);
  else if ((goal_.position - move_start_).norm() > 1e-9)
    ++stats_.rest_to_rest_moves;
}

Eigen::Vector3d MoveExecutor::path_end_direction() const {
  if (path_.size() != 1) return last_leg_direction(path_);
  const Eigen::Vector3d leg = path_.back().position - move_start_;  // a single leg
  return leg.norm() > 1e-9 ? Eigen::Vector3d(leg.normalized()) : Eigen::Vector3d::Zero();
}

void MoveExecutor::apply_correction(const geometry::SE3& C) {
  if (path_.empty() && pending_.empty()) return;  // rest-to-rest moves are flown as commanded
  explorer::apply_correction(C, path_);
  explorer::apply_correction(C, pending_);
  goal_ = path_.empty() ? goal_ : path_.back();
}

void MoveExecutor::plan_ahead(FlightSimulator& sim, AgentView& view, ExplorationPlanner& planner) {
  if (config_.plan_ahead_m <= 0.0 || planned_ahead_ || path_.empty() || braking_ ||
      view.tracked_landmarks() < config_.well_tracked_min_landmarks)
    return;
  const std::optional<double> remaining = sim.last_leg_remaining_m();
  if (!remaining || *remaining > config_.plan_ahead_m + braking_distance_m(sim.config().kinematics))
    return;
  if (sim.next_scan_tick() != sim.ticks()) return;  // asked again with every depth image
  const Waypoint end = path_.back();
  AgentView from_end(sim, end, path_end_direction());
  const std::optional<Waypoint> ahead_move = planner.next_ahead(from_end);
  if (!ahead_move) return;  // not yet: the planner would stop there
  planned_ahead_ = true;
  const Waypoint next = *ahead_move;
  // A turn in place or a short step is taken at rest, after the view turn.
  if ((next.position - end.position).norm() <= config_.turn_min_distance_m) {
    pending_ = {next};
    return;
  }
  if (!planner.segment_clear(from_end, end.position, next.position)) return;  // plan at rest
  std::vector<Waypoint> legs{next};
  const std::vector<Waypoint> ahead =
      planner.legs_ahead(from_end, next, config_.fly_through_max_legs - 1);
  legs.insert(legs.end(), ahead.begin(), ahead.end());
  if (!sim.extend_path(legs, config_.corners, flight_cone_)) {
    pending_ = legs;  // flown from the end, after a stop
    return;
  }
  ++stats_.path_extensions;
  path_ = {end};
  path_.insert(path_.end(), legs.begin(), legs.end());
  goal_ = path_.back();
  planned_ahead_ = false;
}

void MoveExecutor::plan(FlightSimulator& sim, AgentView& view, ExplorationPlanner& planner) {
  path_.clear();
  braking_ = false;
  dip_.reset();
  planned_ahead_ = false;
  const Waypoint agent = view.estimate();
  // A well-tracked move may be long, short and unfaced, and may yaw on the way.
  const bool well_tracked = view.tracked_landmarks() >= config_.well_tracked_min_landmarks;
  well_tracked_ = well_tracked;
  if (!well_tracked) pending_.clear();  // planned for a well-tracked flight
  if (!pending_.empty()) {
    goal_ = pending_.front();  // planned ahead from here while flying in
    pending_.erase(pending_.begin());
  } else {
    goal_ = planner.next(
        view, well_tracked ? std::nullopt : std::optional(config_.max_segment_few_landmarks_m));
  }
  move_start_ = agent.position;
  if ((goal_.position - move_start_).norm() < 1e-9) ++stats_.moves_in_place;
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
  if (!(config_.fly_through_corners && well_tracked_)) pending_.clear();
  if (config_.fly_through_corners && well_tracked_ && config_.fly_through_max_legs >= 2) {
    std::vector<Waypoint> path{goal_};
    std::vector<Waypoint> ahead;
    ahead.swap(pending_);  // legs planned ahead with this move, if any
    if (ahead.empty()) ahead = planner.legs_ahead(view, goal_, config_.fly_through_max_legs - 1);
    // A single leg becomes a one-leg path only when it can be planned past.
    const bool single_leg_path =
        ahead.empty() && config_.single_legs_as_paths && config_.plan_ahead_m > 0.0 &&
        (goal_.position - move_start_).norm() > config_.turn_min_distance_m;
    if (!ahead.empty() || single_leg_path) {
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
